// GLUT's windows on a display through SDL2 (sdl_backend.hpp).
#include "facet/glut/sdl_backend.hpp"

#include <GL/freeglut.h>
#include <SDL.h>
#include <SDL_syswm.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string_view>

namespace facet::glut {
namespace {

// The characters a US keyboard's keys give unshifted and shifted.
constexpr std::string_view kUnshifted = "`1234567890-=[]\\;',./";
constexpr std::string_view kShifted = "~!@#$%^&*()_+{}|:\"<>?";

// GLUT's special keys and SDL's for them.
struct SpecialKey {
  int glut;
  SDL_Keycode sdl;
};
constexpr std::array<SpecialKey, 32> kSpecialKeys = {{
    {GLUT_KEY_F1, SDLK_F1},          {GLUT_KEY_F2, SDLK_F2},
    {GLUT_KEY_F3, SDLK_F3},          {GLUT_KEY_F4, SDLK_F4},
    {GLUT_KEY_F5, SDLK_F5},          {GLUT_KEY_F6, SDLK_F6},
    {GLUT_KEY_F7, SDLK_F7},          {GLUT_KEY_F8, SDLK_F8},
    {GLUT_KEY_F9, SDLK_F9},          {GLUT_KEY_F10, SDLK_F10},
    {GLUT_KEY_F11, SDLK_F11},        {GLUT_KEY_F12, SDLK_F12},
    {GLUT_KEY_LEFT, SDLK_LEFT},      {GLUT_KEY_UP, SDLK_UP},
    {GLUT_KEY_RIGHT, SDLK_RIGHT},    {GLUT_KEY_DOWN, SDLK_DOWN},
    {GLUT_KEY_PAGE_UP, SDLK_PAGEUP}, {GLUT_KEY_PAGE_DOWN, SDLK_PAGEDOWN},
    {GLUT_KEY_HOME, SDLK_HOME},      {GLUT_KEY_END, SDLK_END},
    {GLUT_KEY_INSERT, SDLK_INSERT},  {GLUT_KEY_NUM_LOCK, SDLK_NUMLOCKCLEAR},
    {GLUT_KEY_BEGIN, SDLK_KP_5},     {GLUT_KEY_DELETE, SDLK_KP_PERIOD},
    {GLUT_KEY_SHIFT_L, SDLK_LSHIFT}, {GLUT_KEY_SHIFT_R, SDLK_RSHIFT},
    {GLUT_KEY_CTRL_L, SDLK_LCTRL},   {GLUT_KEY_CTRL_R, SDLK_RCTRL},
    {GLUT_KEY_ALT_L, SDLK_LALT},     {GLUT_KEY_ALT_R, SDLK_RALT},
    {GLUT_KEY_SUPER_L, SDLK_LGUI},   {GLUT_KEY_SUPER_R, SDLK_RGUI},
}};

int glut_modifiers(Uint16 mod) {
  return ((mod & KMOD_SHIFT) != 0 ? GLUT_ACTIVE_SHIFT : 0) |
         ((mod & KMOD_CTRL) != 0 ? GLUT_ACTIVE_CTRL : 0) |
         ((mod & KMOD_ALT) != 0 ? GLUT_ACTIVE_ALT : 0);
}

Uint16 sdl_modifiers(int glut) {
  return static_cast<Uint16>(((glut & GLUT_ACTIVE_SHIFT) != 0 ? KMOD_LSHIFT : 0) |
                             ((glut & GLUT_ACTIVE_CTRL) != 0 ? KMOD_LCTRL : 0) |
                             ((glut & GLUT_ACTIVE_ALT) != 0 ? KMOD_LALT : 0));
}

// The character a key gives with the modifiers held, as X's keyboard gives it to freeglut (a
// control character with Ctrl and a letter); −1 for a key that gives none.
int character(SDL_Keycode sym, Uint16 mod) {
  const bool shift = (mod & KMOD_SHIFT) != 0, ctrl = (mod & KMOD_CTRL) != 0;
  switch (sym) {
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
      return 13;
    case SDLK_ESCAPE:
      return 27;
    case SDLK_BACKSPACE:
      return 8;
    case SDLK_TAB:
      return 9;
    case SDLK_DELETE:
      return 127;
    default:
      break;
  }
  if (sym >= 'a' && sym <= 'z') {
    if (ctrl) return sym - 'a' + 1;
    return shift != ((mod & KMOD_CAPS) != 0) ? sym - 'a' + 'A' : sym;
  }
  if (sym >= SDLK_KP_1 && sym <= SDLK_KP_0 && (mod & KMOD_NUM) != 0)
    return sym == SDLK_KP_0 ? '0' : '1' + (sym - SDLK_KP_1);
  if (sym >= 32 && sym < 127) {
    if (shift) {
      if (const std::size_t at = kUnshifted.find(static_cast<char>(sym)); at != kUnshifted.npos)
        return kShifted[at];
    }
    return sym;
  }
  return -1;
}

// The key and modifiers that give the character `c` (the inverse of character()).
void key_for(int c, int glut_mods, SDL_Keycode& sym, Uint16& mod) {
  mod = sdl_modifiers(glut_mods);
  switch (c) {
    case 13:
      sym = SDLK_RETURN;
      return;
    case 27:
      sym = SDLK_ESCAPE;
      return;
    case 8:
      sym = SDLK_BACKSPACE;
      return;
    case 9:
      sym = SDLK_TAB;
      return;
    case 127:
      sym = SDLK_DELETE;
      return;
    default:
      break;
  }
  if (c >= 1 && c <= 26) {
    sym = 'a' + c - 1;
    mod |= KMOD_LCTRL;
  } else if (c >= 'A' && c <= 'Z') {
    sym = c - 'A' + 'a';
    mod |= KMOD_LSHIFT;
  } else if (const std::size_t at = kShifted.find(static_cast<char>(c)); at != kShifted.npos) {
    sym = kUnshifted[at];
    mod |= KMOD_LSHIFT;
  } else {
    sym = c;
  }
}

int glut_button(Uint8 sdl) {
  switch (sdl) {
    case SDL_BUTTON_LEFT:
      return GLUT_LEFT_BUTTON;
    case SDL_BUTTON_MIDDLE:
      return GLUT_MIDDLE_BUTTON;
    case SDL_BUTTON_RIGHT:
      return GLUT_RIGHT_BUTTON;
    default:
      return sdl + 2;  // X's back and forward buttons (8 and 9), which freeglut numbers 7, 8
  }
}

Uint8 sdl_button(int glut) {
  switch (glut) {
    case GLUT_LEFT_BUTTON:
      return SDL_BUTTON_LEFT;
    case GLUT_MIDDLE_BUTTON:
      return SDL_BUTTON_MIDDLE;
    case GLUT_RIGHT_BUTTON:
      return SDL_BUTTON_RIGHT;
    default:
      return static_cast<Uint8>(glut - 2);
  }
}

int glut_buttons(Uint32 state) {
  return ((state & SDL_BUTTON_LMASK) != 0 ? 1 << GLUT_LEFT_BUTTON : 0) |
         ((state & SDL_BUTTON_MMASK) != 0 ? 1 << GLUT_MIDDLE_BUTTON : 0) |
         ((state & SDL_BUTTON_RMASK) != 0 ? 1 << GLUT_RIGHT_BUTTON : 0);
}

Uint32 sdl_buttons(int glut) {
  return ((glut & (1 << GLUT_LEFT_BUTTON)) != 0 ? SDL_BUTTON_LMASK : 0) |
         ((glut & (1 << GLUT_MIDDLE_BUTTON)) != 0 ? SDL_BUTTON_MMASK : 0) |
         ((glut & (1 << GLUT_RIGHT_BUTTON)) != 0 ? SDL_BUTTON_RMASK : 0);
}

// Mouse events the script gives SDL carry this as their mouse, and their modifiers in order
// here (SDL's mouse events have none of their own; a user's come from the keyboard's state).
constexpr Uint32 kScriptMouse = 0xFACE;
// How much longer than its frames' time a script's wait lasts by the real clock.
constexpr double kPatienceMs = 2000;
std::deque<int> script_mouse_modifiers;

int mouse_modifiers(Uint32 which) {
  if (which == kScriptMouse && !script_mouse_modifiers.empty()) {
    const int m = script_mouse_modifiers.front();
    script_mouse_modifiers.pop_front();
    return m;
  }
  return glut_modifiers(static_cast<Uint16>(SDL_GetModState()));
}

// A channel of an X image's pixel, by its mask, as 0–255.
std::uint8_t channel(unsigned long pixel, unsigned long mask) {
  if (mask == 0) return 0;
  const int shift = std::countr_zero(mask);
  const unsigned long max = mask >> shift;
  return static_cast<std::uint8_t>(((pixel & mask) >> shift) * 255 / max);
}

}  // namespace

std::unique_ptr<SdlBackend> SdlBackend::open(RunOptions options) {
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) return nullptr;
  std::unique_ptr<SdlBackend> b(new SdlBackend(std::move(options)));
  b->script_event_ = SDL_RegisterEvents(1);
  SDL_Rect bounds{};
  if (SDL_GetDisplayBounds(0, &bounds) == 0) {
    b->screen_width_ = bounds.w;
    b->screen_height_ = bounds.h;
  }
  return b;
}

std::string SdlBackend::error() {
  return SDL_GetError();
}

SdlBackend::SdlBackend(RunOptions options)
    : options_(std::move(options)),
      script_(options_.events, 1000.0 / options_.fps, kPatienceMs),
      start_ticks_(SDL_GetTicks64()) {}

SdlBackend::~SdlBackend() {
  for (auto& [id, w] : windows_) SDL_DestroyWindow(w.window);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void SdlBackend::open_window(int id, const std::string& title, int x, int y, int width,
                             int height) {
  SDL_Window* window =
      SDL_CreateWindow(title.c_str(), x >= 0 ? x : static_cast<int>(SDL_WINDOWPOS_UNDEFINED),
                       y >= 0 ? y : static_cast<int>(SDL_WINDOWPOS_UNDEFINED), width, height,
                       SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE);
  if (window == nullptr) {
    std::fprintf(stderr, "facet glut: SDL cannot make a window: %s\n", SDL_GetError());
    std::exit(1);
  }
  windows_[id] = {window, width, height};
  if (display_ == nullptr) {
    SDL_SysWMinfo info;
    SDL_VERSION(&info.version);
    if (SDL_GetWindowWMInfo(window, &info) == SDL_TRUE && info.subsystem == SDL_SYSWM_X11)
      display_ = info.info.x11.display;
  }
}

void SdlBackend::close_window(int id) {
  if (const auto it = windows_.find(id); it != windows_.end()) {
    SDL_DestroyWindow(it->second.window);
    windows_.erase(it);
  }
}

void SdlBackend::set_title(int id, const std::string& title) {
  if (const auto it = windows_.find(id); it != windows_.end())
    SDL_SetWindowTitle(it->second.window, title.c_str());
}

void SdlBackend::resize_window(int id, int width, int height) {
  const auto it = windows_.find(id);
  if (it == windows_.end()) return;
  SDL_SetWindowSize(it->second.window, width, height);
  // GLUT has the new size at once (the window system's answer, the same size, is let pass).
  it->second.width = width;
  it->second.height = height;
  Event e;
  e.kind = Event::Kind::kReshape;
  e.window = id;
  e.width = width;
  e.height = height;
  pending_.push_back(e);
}

void SdlBackend::warp_pointer(int id, int x, int y) {
  if (const auto it = windows_.find(id); it != windows_.end())
    SDL_WarpMouseInWindow(it->second.window, x, y);
}

void SdlBackend::show(int id, const FacetWindowImage& image) {
  if (windows_.find(id) == windows_.end()) return;
  update(id, image);
  ++frames_;
  if (!options_.output.empty()) write_screenshot(id, frames_);
}

void SdlBackend::refresh(int id, const FacetWindowImage& image) {
  if (windows_.find(id) != windows_.end()) update(id, image);
}

void SdlBackend::update(int id, const FacetWindowImage& image) {
  const auto it = windows_.find(id);
  SDL_Surface* surface = SDL_GetWindowSurface(it->second.window);
  if (surface == nullptr) {
    std::fprintf(stderr, "facet glut: SDL has no surface for window %d: %s\n", id, SDL_GetError());
    std::exit(1);
  }
  // The picture top row first, at the window's top left (a larger window's rest black, as a
  // window grown before it is drawn again).
  const int w = surface->w, h = surface->h;
  std::vector<std::uint8_t> top_down(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4,
                                     0);
  for (int y = 0; y < std::min(h, image.height); ++y) {
    const std::uint8_t* from =
        image.pixels + static_cast<std::size_t>(image.height - 1 - y) * image.stride;
    std::copy(from, from + static_cast<std::size_t>(std::min(w, image.width)) * 4,
              top_down.begin() + static_cast<std::ptrdiff_t>(y) * w * 4);
  }
  SDL_ConvertPixels(w, h, SDL_PIXELFORMAT_RGBA32, top_down.data(), w * 4, surface->format->format,
                    surface->pixels, surface->pitch);
  SDL_UpdateWindowSurface(it->second.window);
}

void SdlBackend::write_screenshot(int id, int n) {
  SDL_Window* window = windows_.at(id).window;
  SDL_SysWMinfo info;
  SDL_VERSION(&info.version);
  int w = 0, h = 0;
  SDL_GetWindowSize(window, &w, &h);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4,
                                   255);
  if (SDL_GetWindowWMInfo(window, &info) != SDL_TRUE || info.subsystem != SDL_SYSWM_X11) {
    std::fprintf(stderr, "facet glut: FACET_GLUT_OUTPUT: the display is not an X server\n");
    std::exit(1);
  }
  Display* display = info.info.x11.display;
  XSync(display, False);
  XImage* shot = XGetImage(display, info.info.x11.window, 0, 0, static_cast<unsigned>(w),
                           static_cast<unsigned>(h), AllPlanes, ZPixmap);
  if (shot == nullptr) {
    std::fprintf(stderr, "facet glut: FACET_GLUT_OUTPUT: the X server gave no picture\n");
    std::exit(1);
  }
  // X's rows run from the top, the frame's from the bottom.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned long p = XGetPixel(shot, x, y);
      std::uint8_t* q = &pixels[(static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) +
                                 static_cast<std::size_t>(x)) *
                                4];
      q[0] = channel(p, shot->red_mask);
      q[1] = channel(p, shot->green_mask);
      q[2] = channel(p, shot->blue_mask);
    }
  }
  XDestroyImage(shot);
  const FacetWindowImage image{pixels.data(), w, h, static_cast<std::size_t>(w) * 4};
  write_frame_file(options_.output, n, image);
}

double SdlBackend::now_ms() {
  return static_cast<double>(SDL_GetTicks64() - start_ticks_);
}

int SdlBackend::id_of(std::uint32_t sdl_window) const {
  for (const auto& [id, w] : windows_)
    if (SDL_GetWindowID(w.window) == sdl_window) return id;
  return 0;
}

void SdlBackend::push(const Event& e, std::vector<Event>& out) {
  using K = Event::Kind;
  const auto it = windows_.find(e.window);
  // What SDL has no event for: a menu choice, and input to a sub-window (not SDL's window).
  if (it == windows_.end() || e.kind == K::kMenuChoice) {
    if (script_event_ == static_cast<Uint32>(-1)) {  // (SDL's event types all taken)
      out.push_back(e);
      return;
    }
    SDL_Event s{};
    s.type = script_event_;
    script_events_.push_back(e);
    SDL_PushEvent(&s);
    return;
  }
  const Uint32 window_id = SDL_GetWindowID(it->second.window);
  SDL_Event s{};
  switch (e.kind) {
    case K::kKeyDown:
    case K::kKeyUp:
    case K::kSpecialDown:
    case K::kSpecialUp: {
      const bool down = e.kind == K::kKeyDown || e.kind == K::kSpecialDown;
      s.type = down ? SDL_KEYDOWN : SDL_KEYUP;
      s.key.windowID = window_id;
      s.key.state = down ? SDL_PRESSED : SDL_RELEASED;
      if (e.kind == K::kKeyDown || e.kind == K::kKeyUp) {
        key_for(e.key, e.modifiers, s.key.keysym.sym, s.key.keysym.mod);
      } else {
        const auto k = std::find_if(kSpecialKeys.begin(), kSpecialKeys.end(),
                                    [&](const SpecialKey& sk) { return sk.glut == e.key; });
        s.key.keysym.sym = k != kSpecialKeys.end() ? k->sdl : SDLK_UNKNOWN;
        s.key.keysym.mod = sdl_modifiers(e.modifiers);
      }
      // (The pointer's place, which SDL's key events do not carry, as SDL has it.)
      SDL_WarpMouseInWindow(it->second.window, e.x, e.y);
      break;
    }
    case K::kButtonDown:
    case K::kButtonUp:
      s.type = e.kind == K::kButtonDown ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
      s.button.windowID = window_id;
      s.button.which = kScriptMouse;
      s.button.button = sdl_button(e.button);
      s.button.state = e.kind == K::kButtonDown ? SDL_PRESSED : SDL_RELEASED;
      s.button.clicks = 1;
      s.button.x = e.x;
      s.button.y = e.y;
      script_mouse_modifiers.push_back(e.modifiers);
      break;
    case K::kMotion:
      s.type = SDL_MOUSEMOTION;
      s.motion.windowID = window_id;
      s.motion.which = kScriptMouse;
      s.motion.state = sdl_buttons(e.buttons);
      s.motion.x = e.x;
      s.motion.y = e.y;
      script_mouse_modifiers.push_back(e.modifiers);
      break;
    case K::kWheel:
      s.type = SDL_MOUSEWHEEL;
      s.wheel.windowID = window_id;
      s.wheel.which = kScriptMouse;
      s.wheel.y = e.value;
      s.wheel.mouseX = e.x;
      s.wheel.mouseY = e.y;
      script_mouse_modifiers.push_back(e.modifiers);
      break;
    case K::kReshape:
      resize_window(e.window, e.width, e.height);
      return;
    case K::kClose:
      s.type = SDL_WINDOWEVENT;
      s.window.windowID = window_id;
      s.window.event = SDL_WINDOWEVENT_CLOSE;
      break;
    default:
      return;
  }
  SDL_PushEvent(&s);
}

void SdlBackend::play(std::vector<Event>& out) {
  std::vector<Event> due;
  script_.play(frames_, now_ms(), due);
  for (const Event& e : due) push(e, out);
}

void SdlBackend::translate(const SDL_Event& s, std::vector<Event>& out) {
  using K = Event::Kind;
  Event e;
  if (s.type == script_event_) {
    if (script_events_.empty()) return;
    out.push_back(script_events_.front());
    script_events_.pop_front();
    return;
  }
  switch (s.type) {
    case SDL_KEYDOWN:
    case SDL_KEYUP: {
      e.window = id_of(s.key.windowID);
      e.modifiers = glut_modifiers(s.key.keysym.mod);
      e.repeat = s.key.repeat != 0;
      SDL_GetMouseState(&e.x, &e.y);
      const bool down = s.type == SDL_KEYDOWN;
      if (const int c = character(s.key.keysym.sym, s.key.keysym.mod); c >= 0) {
        e.kind = down ? K::kKeyDown : K::kKeyUp;
        e.key = c;
      } else {
        const auto k =
            std::find_if(kSpecialKeys.begin(), kSpecialKeys.end(),
                         [&](const SpecialKey& sk) { return sk.sdl == s.key.keysym.sym; });
        if (k == kSpecialKeys.end()) return;
        e.kind = down ? K::kSpecialDown : K::kSpecialUp;
        e.key = k->glut;
      }
      break;
    }
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP:
      e.kind = s.type == SDL_MOUSEBUTTONDOWN ? K::kButtonDown : K::kButtonUp;
      e.window = id_of(s.button.windowID);
      e.button = glut_button(s.button.button);
      e.x = s.button.x;
      e.y = s.button.y;
      e.modifiers = mouse_modifiers(s.button.which);
      if (e.kind == K::kButtonDown) buttons_ |= 1 << e.button;
      if (e.kind == K::kButtonUp) buttons_ &= ~(1 << e.button);
      break;
    case SDL_MOUSEMOTION:
      e.kind = K::kMotion;
      e.window = id_of(s.motion.windowID);
      e.x = s.motion.x;
      e.y = s.motion.y;
      e.buttons = glut_buttons(s.motion.state);
      e.modifiers = mouse_modifiers(s.motion.which);
      break;
    case SDL_MOUSEWHEEL: {
      e.kind = K::kWheel;
      e.window = id_of(s.wheel.windowID);
      e.x = s.wheel.mouseX;
      e.y = s.wheel.mouseY;
      e.modifiers = mouse_modifiers(s.wheel.which);
      // A notch a step.
      const int notches = s.wheel.y;
      e.value = notches > 0 ? 1 : -1;
      for (int i = 0; i < std::abs(notches); ++i) out.push_back(e);
      return;
    }
    case SDL_WINDOWEVENT: {
      e.window = id_of(s.window.windowID);
      auto it = windows_.find(e.window);
      if (it == windows_.end()) return;
      switch (s.window.event) {
        case SDL_WINDOWEVENT_SIZE_CHANGED:
          if (s.window.data1 == it->second.width && s.window.data2 == it->second.height) return;
          it->second.width = s.window.data1;
          it->second.height = s.window.data2;
          e.kind = K::kReshape;
          e.width = s.window.data1;
          e.height = s.window.data2;
          break;
        case SDL_WINDOWEVENT_CLOSE:
          e.kind = K::kClose;
          break;
        case SDL_WINDOWEVENT_ENTER:
        case SDL_WINDOWEVENT_LEAVE:
          e.kind = K::kEntry;
          e.value = s.window.event == SDL_WINDOWEVENT_ENTER ? GLUT_ENTERED : GLUT_LEFT;
          break;
        case SDL_WINDOWEVENT_EXPOSED:
          e.kind = K::kExpose;
          break;
        case SDL_WINDOWEVENT_SHOWN:
        case SDL_WINDOWEVENT_RESTORED:
        case SDL_WINDOWEVENT_HIDDEN:
        case SDL_WINDOWEVENT_MINIMIZED:
          e.kind = K::kVisibility;
          e.value =
              s.window.event == SDL_WINDOWEVENT_SHOWN || s.window.event == SDL_WINDOWEVENT_RESTORED
                  ? GLUT_VISIBLE
                  : GLUT_NOT_VISIBLE;
          break;
        default:
          return;
      }
      break;
    }
    default:
      return;
  }
  if (e.window != 0) out.push_back(e);
}

bool SdlBackend::poll(std::vector<Event>& out, double wait_ms) {
  const std::size_t before = out.size();
  out.insert(out.end(), pending_.begin(), pending_.end());
  pending_.clear();
  // The script plays from the first frame on.
  const bool playing = frames_ > 0 && !script_.done();
  if (playing) play(out);
  SDL_Event s;
  while (SDL_PollEvent(&s) != 0) translate(s, out);
  if (out.size() > before || wait_ms <= 0) return true;
  // Nothing yet: wait for the next event, the end of the script's wait by the clock, or the
  // time asked.
  double wait = wait_ms;
  if (playing && script_.wait_end_ms() >= 0)
    wait = std::min(wait, script_.wait_end_ms() - now_ms());
  const int timeout = std::isinf(wait) ? -1 : std::max(0, static_cast<int>(std::ceil(wait)));
  if (SDL_WaitEventTimeout(&s, timeout) != 0) translate(s, out);
  while (SDL_PollEvent(&s) != 0) translate(s, out);
  if (playing) play(out);
  return true;
}

}  // namespace facet::glut
