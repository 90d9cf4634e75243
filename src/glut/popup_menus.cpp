// GLUT's pop-up menus as the user works them (popup_menus.hpp). The panels are laid out as
// freeglut lays them out: each item a line of the font's height plus a border of 2, the panel
// as wide as its widest label (and a sub-menu's arrow) plus twice the border each side.
#include "facet/glut/popup_menus.hpp"

#include <GL/freeglut.h>

#include <algorithm>
#include <array>

#include "bitmap_font_glyphs.hpp"
#include "bitmap_font_metrics.hpp"
#include "facet/glut/runtime.hpp"

namespace facet::glut {
namespace {

constexpr int kBorder = 2;
constexpr int kDefaultFont = 6;  // Helvetica 18, freeglut's menu font

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kBack = {217, 217, 217}, kFore = {0, 0, 0};
constexpr Rgb kHighlightBack = {38, 38, 115}, kHighlightFore = {255, 255, 255};
constexpr Rgb kLight = {250, 250, 250}, kDark = {128, 128, 128};

int font_of(const Menu& m) {
  const int i = bitmap_font_index(m.font);
  return i >= 0 ? i : kDefaultFont;
}

int text_width(int font, const std::string& text) {
  int w = 0;
  for (const char c : text)
    w += kBitmapFontMetrics[static_cast<std::size_t>(font)].widths[static_cast<unsigned char>(c)];
  return w;
}

int line_height(int font) {
  return kBitmapFontMetrics[static_cast<std::size_t>(font)].height + kBorder;
}

// Drawing into the picture (rows from the bottom) at window coordinates (y down).
class Canvas {
 public:
  Canvas(std::vector<std::uint8_t>& picture, int width, int height)
      : picture_(picture), width_(width), height_(height) {}

  void pixel(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::uint8_t* p =
        &picture_[(static_cast<std::size_t>(height_ - 1 - y) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(x)) *
                  4];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
    p[3] = 255;
  }
  void rect(int x, int y, int w, int h, const Rgb& c) {
    for (int j = y; j < y + h; ++j)
      for (int i = x; i < x + w; ++i) pixel(i, j, c);
  }
  // `text` with its baseline at y, from x.
  void text(int font, int x, int y, const std::string& s, const Rgb& c) {
    const BitmapFontMetrics& m = kBitmapFontMetrics[static_cast<std::size_t>(font)];
    for (const char ch : s) {
      const auto code = static_cast<unsigned char>(ch);
      const int w = m.widths[code], stride = (w + 7) / 8;
      const std::uint8_t* rows = bitmap_glyph_rows(font, code);
      for (int r = 0; r < m.height; ++r) {
        for (int i = 0; i < w; ++i) {
          if ((rows[r * stride + i / 8] & (0x80 >> (i % 8))) != 0)
            pixel(x + i, y + m.descent - r, c);
        }
      }
      x += w;
    }
  }

 private:
  std::vector<std::uint8_t>& picture_;
  int width_, height_;
};

}  // namespace

PopupMenus::Panel PopupMenus::layout(const Runtime& r, int menu, int x, int y, int window_width,
                                     int window_height) const {
  Panel p;
  p.menu = menu;
  const Menu* m = const_cast<Runtime&>(r).menu(menu);
  if (m == nullptr) return p;
  const int font = font_of(*m);
  int widest = 0;
  for (const MenuItem& item : m->items) {
    widest = std::max(
        widest, text_width(font, item.label) + (item.submenu != 0 ? text_width(font, "_") : 0));
  }
  p.line = line_height(font);
  p.items = static_cast<int>(m->items.size());
  p.width = widest + 4 * kBorder;
  p.height = p.items * p.line + 2 * kBorder;
  // Inside the window where it fits.
  p.x = std::max(0, std::min(x, window_width - p.width));
  p.y = std::max(0, std::min(y, window_height - p.height));
  return p;
}

void PopupMenus::press(Runtime& r, int window, int button, int menu, int x, int y) {
  const Window* w = r.window(window);
  if (w == nullptr || r.menu(menu) == nullptr) return;
  window_ = window;
  button_ = button;
  open_ = {layout(r, menu, x, y, w->width, w->height)};
  if (r.menu_status) r.menu_status(GLUT_MENU_IN_USE, x, y);
  if (r.menu_state != nullptr) r.menu_state(GLUT_MENU_IN_USE);
  r.present_again(window);
}

bool PopupMenus::hit(int x, int y, std::size_t& panel, int& item) const {
  for (std::size_t k = open_.size(); k-- > 0;) {
    const Panel& p = open_[k];
    if (x < p.x || x >= p.x + p.width || y < p.y || y >= p.y + p.height) continue;
    panel = k;
    item = y >= p.y + kBorder ? (y - p.y - kBorder) / p.line : -1;
    if (item >= p.items) item = -1;
    return true;
  }
  return false;
}

void PopupMenus::motion(Runtime& r, int x, int y) {
  std::size_t k = 0;
  int item = -1;
  const bool over = hit(x, y, k, item);
  bool changed = false;
  if (!over) {
    // Off the menus: the highlight of the innermost goes, the sub-menus stay.
    if (open_.back().highlighted != -1) {
      open_.back().highlighted = -1;
      changed = true;
    }
  } else if (open_[k].highlighted != item) {
    open_.resize(k + 1);  // the sub-menus of another item close
    open_[k].highlighted = item;
    changed = true;
    const Menu* m = r.menu(open_[k].menu);
    if (m != nullptr && item >= 0 && item < static_cast<int>(m->items.size()) &&
        m->items[static_cast<std::size_t>(item)].submenu != 0) {
      const Window* w = r.window(window_);
      const Panel& p = open_[k];
      open_.push_back(layout(r, m->items[static_cast<std::size_t>(item)].submenu,
                             p.x + p.width - kBorder,
                             p.y + kBorder + item * line_height(font_of(*m)), w->width, w->height));
    }
  }
  if (changed) r.present_again(window_);
}

void PopupMenus::release(Runtime& r, int button, int x, int y) {
  if (button != button_) return;
  finish(r, x, y);
}

void PopupMenus::finish(Runtime& r, int x, int y) {
  std::size_t k = 0;
  int item = -1;
  int chosen_menu = 0, value = 0;
  if (hit(x, y, k, item)) {
    const Menu* m = r.menu(open_[k].menu);
    if (m != nullptr && item >= 0 && item < static_cast<int>(m->items.size()) &&
        m->items[static_cast<std::size_t>(item)].submenu == 0) {
      chosen_menu = m->id;
      value = m->items[static_cast<std::size_t>(item)].value;
    }
  }
  const int window = window_;
  open_.clear();
  window_ = 0;
  button_ = -1;
  r.present_again(window);
  if (chosen_menu != 0) r.choose_from(window, chosen_menu, value);
  if (r.menu_status) r.menu_status(GLUT_MENU_NOT_IN_USE, x, y);
  if (r.menu_state != nullptr) r.menu_state(GLUT_MENU_NOT_IN_USE);
}

void PopupMenus::dismiss(Runtime& r) {
  const int window = window_;
  open_.clear();
  window_ = 0;
  button_ = -1;
  r.present_again(window);
}

void PopupMenus::close(Runtime& r) {
  if (!open()) return;
  finish(r, -1, -1);
}

void PopupMenus::draw(const Runtime& r, std::vector<std::uint8_t>& picture, int width,
                      int height) const {
  Canvas canvas(picture, width, height);
  // (A sub-window's menus: at its place in the top-level window's picture.)
  int left = 0, top_edge = 0;
  Runtime& runtime = const_cast<Runtime&>(r);
  for (const Window* w = runtime.window(window_); w != nullptr && w->parent != 0;
       w = runtime.window(w->parent)) {
    left += w->x;
    top_edge += w->y;
  }
  for (const Panel& at : open_) {
    Panel p = at;
    p.x += left;
    p.y += top_edge;
    const Menu* m = runtime.menu(p.menu);
    if (m == nullptr) continue;
    const int font = font_of(*m), line = line_height(font);
    canvas.rect(p.x, p.y, p.width, p.height, kBack);
    canvas.rect(p.x, p.y, p.width, 1, kLight);
    canvas.rect(p.x, p.y, 1, p.height, kLight);
    canvas.rect(p.x, p.y + p.height - 1, p.width, 1, kDark);
    canvas.rect(p.x + p.width - 1, p.y, 1, p.height, kDark);
    for (std::size_t i = 0; i < m->items.size(); ++i) {
      const MenuItem& item = m->items[i];
      const int top = p.y + kBorder + static_cast<int>(i) * line;
      const bool lit = static_cast<int>(i) == p.highlighted;
      if (lit) canvas.rect(p.x + kBorder, top, p.width - 2 * kBorder, line, kHighlightBack);
      const int baseline =
          top + line - kBorder / 2 - kBitmapFontMetrics[static_cast<std::size_t>(font)].descent;
      const Rgb& ink = lit ? kHighlightFore : kFore;
      canvas.text(font, p.x + 2 * kBorder, baseline, item.label, ink);
      if (item.submenu != 0)
        canvas.text(font, p.x + p.width - 2 * kBorder - text_width(font, ">"), baseline, ">", ink);
    }
  }
}

}  // namespace facet::glut
