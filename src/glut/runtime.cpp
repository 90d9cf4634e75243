// GLUT's state and main loop (runtime.hpp).
#include "facet/glut/runtime.hpp"

#include <GL/freeglut.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "facet/glut/display_mode.hpp"
#include "facet/glut/headless_backend.hpp"
#include "facet/glut/sdl_backend.hpp"

namespace facet::glut {

namespace {

// The window a context presents for, given to the window system as its user pointer.
void presented(void* user, const FacetWindowImage* image) {
  runtime().show(*static_cast<Window*>(user), *image);
}

// -geometry's WxH+X+Y (each part optional, X's and Y's signs either way), into the initial
// window settings.
void parse_geometry(const char* text, Runtime& r) {
  int w = 0, h = 0, x = 0, y = 0;
  char sx = '+', sy = '+';
  if (std::sscanf(text, "%dx%d%c%d%c%d", &w, &h, &sx, &x, &sy, &y) >= 2 && w > 0 && h > 0) {
    r.init_width = w;
    r.init_height = h;
  }
  const char* at = std::strpbrk(text, "+-");
  if (at != nullptr && std::sscanf(at, "%c%d%c%d", &sx, &x, &sy, &y) == 4) {
    r.init_x = sx == '-' ? -x : x;
    r.init_y = sy == '-' ? -y : y;
  }
}

}  // namespace

Runtime& runtime() {
  static Runtime* r = new Runtime;  // never destroyed (runtime.hpp)
  return *r;
}

namespace {

void call(const MessageHandler& handler, const char* format, ...) {
  va_list args;
  va_start(args, format);
  if (handler.with_data != nullptr)
    handler.with_data(format, args, handler.data);
  else
    handler.plain(format, args);
  va_end(args);
}

void print(const std::string& message) {
  const std::string& program = runtime().program_name();
  if (program.empty())
    std::fprintf(stderr, "freeglut %s\n", message.c_str());
  else
    std::fprintf(stderr, "freeglut (%s): %s\n", program.c_str(), message.c_str());
}

}  // namespace

void warning(const std::string& message) {
  if (const MessageHandler& h = runtime().warning_handler)
    call(h, "%s", message.c_str());
  else
    print(message);
}

void fatal(const std::string& message) {
  Runtime& r = runtime();
  if (r.error_handler)
    call(r.error_handler, "%s", message.c_str());
  else
    print(message);
  r.deinitialize();
  std::exit(1);
}

void Runtime::init(int* argc, char** argv) {
  if (initialized()) fatal(" ERROR:  Function <glutInit> called twice: illegal reinitialization");
  std::string program = argc != nullptr && *argc > 0 && argv[0] != nullptr ? argv[0] : "";
  // GLUT's X options, taken out of argv; the others keep their order.
  if (argc != nullptr && argv != nullptr) {
    int kept = *argc > 0 ? 1 : 0;
    for (int i = kept; i < *argc; ++i) {
      const char* a = argv[i];
      const bool with_value = std::strcmp(a, "-display") == 0 || std::strcmp(a, "-geometry") == 0;
      if (with_value && i + 1 < *argc) {
        if (std::strcmp(a, "-geometry") == 0) parse_geometry(argv[i + 1], *this);
        ++i;
        continue;
      }
      if (std::strcmp(a, "-iconic") == 0 || std::strcmp(a, "-indirect") == 0 ||
          std::strcmp(a, "-direct") == 0 || std::strcmp(a, "-gldebug") == 0 ||
          std::strcmp(a, "-sync") == 0)
        continue;
      argv[kept++] = argv[i];
    }
    for (int i = kept; i < *argc; ++i) argv[i] = nullptr;
    *argc = kept;
  }
  std::string error;
  const std::optional<RunOptions> options = run_options_from_environment(error);
  if (!options) {
    std::fprintf(stderr, "facet glut: %s\n", error.c_str());
    std::exit(2);
  }
  // Windows where there is a display to show them on, unless asked for none.
  std::unique_ptr<Backend> backend;
  if (!options->headless &&
      (std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr)) {
    backend = SdlBackend::open(*options);
    if (backend == nullptr)
      std::fprintf(stderr, "facet glut: no display to open (%s): running headless\n",
                   SdlBackend::error().c_str());
  }
  if (backend == nullptr) backend = std::make_unique<HeadlessBackend>(*options);
  init_with(std::move(backend), program);
  static const bool registered = std::atexit([] { runtime().at_exit(); }) == 0;
  (void)registered;
}

void Runtime::at_exit() {
  if (!initialized() || deinitializing_) return;
  deinitializing_ = true;
  for (const auto& [id, w] : windows_) {
    if (!w->callbacks.close) continue;
    set_current(w.get());
    w->callbacks.close();
  }
  for (const auto& [id, m] : menus_) {
    if (!m.destroyed) continue;
    current_menu_ = id;
    m.destroyed();
  }
}

void Runtime::init_with(std::unique_ptr<Backend> backend, const std::string& program) {
  backend_ = std::move(backend);
  program_ = program;
}

void Runtime::deinitialize() {
  if (!initialized() || deinitializing_) return;
  deinitializing_ = true;
  while (!windows_.empty()) destroy_window(windows_.begin()->first);
  while (!menus_.empty()) destroy_menu(menus_.begin()->first);
  timers_.clear();
  idle = {};
  menu_status = {};
  menu_state = nullptr;
  init_x = init_y = -1;
  init_width = init_height = 300;
  display_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH;
  action_on_close = GLUT_ACTION_EXIT;
  context_major = 1;
  context_minor = context_flags = context_profile = 0;
  key_repeat = GLUT_KEY_REPEAT_ON;
  game_width = game_height = game_depth = game_refresh = -1;
  game_window = 0;
  program_.clear();
  leave_ = true;
  backend_.reset();
  deinitializing_ = false;
}

int Runtime::create_window(const std::string& title) {
  return make_window(title, nullptr, std::max(init_x, 0), std::max(init_y, 0), init_width,
                     init_height);
}

int Runtime::create_subwindow(int parent_id, int x, int y, int width, int height) {
  Window* parent = window(parent_id);
  if (parent == nullptr) return 0;
  // As freeglut: a negative place counts from the parent's right or bottom edge (less the
  // window's size), a negative size is what is left of the parent's less that much.
  if (x < 0) x = parent->width + x - std::max(width, 0);
  if (y < 0) y = parent->height + y - std::max(height, 0);
  if (width < 0) width = parent->width - x + width;
  if (height < 0) height = parent->height - y + height;
  return make_window("", parent, x, y, width, height);
}

int Runtime::make_window(const std::string& title, Window* parent, int x, int y, int width,
                         int height) {
  // Facet's GL is 2.0, in the compatibility profile (as a GLX context of at least the version
  // asked for would be).
  if (context_major > 2 || (context_major == 2 && context_minor > 0) ||
      context_profile == GLUT_CORE_PROFILE) {
    char flags[64];
    std::snprintf(flags, sizeof flags, " (flags %x, profile %x)",
                  static_cast<unsigned>(context_flags), static_cast<unsigned>(context_profile));
    fatal("Unable to create OpenGL " + std::to_string(context_major) + "." +
          std::to_string(context_minor) + " context" + flags);
  }
  if (!mode_possible(display_mode))
    fatal(
        " ERROR:  Internal error <Visual with necessary capabilities not found> in function "
        "fgOpenWindow");
  const FacetWindowConfig config = window_config(display_mode, samples);
  FacetWindowContext* context = facet_window_context_create(&config);
  if (context == nullptr) fatal(" ERROR:  Internal error <Could not create a context>");
  auto w = std::make_unique<Window>();
  w->id = next_id_++;
  w->title = title;
  w->x = x;
  w->y = y;
  w->width = width;
  w->height = height;
  w->mode = display_mode;
  w->context = context;
  w->parent = parent != nullptr ? parent->id : 0;
  facet_window_set_present(context, &presented, w.get());
  Window& made = *w;
  windows_[made.id] = std::move(w);
  if (parent != nullptr) {
    parent->children.push_back(made.id);
    parent->needs_display = true;  // (its picture, kept from now on, is the frame's ground)
  } else {
    backend_->open_window(made.id, made.title, made.x, made.y, made.width, made.height);
  }
  facet_window_context_set_display(context, backend_->display());
  set_current(&made);
  return made.id;
}

void Runtime::destroy_window(int id) {
  Window* w = window(id);
  if (w == nullptr) return;
  if (popup_.window() == id) popup_.close(*this);
  // Its sub-windows first, as freeglut.
  for (const int child : std::vector<int>(w->children)) destroy_window(child);
  if (w->callbacks.close) {
    Window* was = current_;
    set_current(w);
    w->callbacks.close();
    if (window(id) == nullptr) return;  // the callback destroyed it
    set_current(window(was != nullptr ? was->id : 0) != nullptr ? was : nullptr);
  }
  if (current_ == w) set_current(nullptr);
  if (Window* parent = window(w->parent)) {
    std::erase(parent->children, id);
    parent->needs_display = true;  // (its picture shows the sub-window no more)
  } else {
    backend_->close_window(id);
  }
  facet_window_context_destroy(w->context);
  windows_.erase(id);
}

void Runtime::show(Window& w, const FacetWindowImage& image) {
  // A window alone, headless: its frame as it came (nothing is ever drawn over it).
  if (w.parent == 0 && w.children.empty() && !backend_->shows_menus()) {
    backend_->show(w.id, image);
    return;
  }
  // Else what it presented is kept: a top-level window's picture is put together from its own
  // and its sub-windows', and shown again with a menu over it.
  w.shown.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                 4);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&w.shown[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4],
                image.pixels + static_cast<std::size_t>(y) * image.stride,
                static_cast<std::size_t>(image.width) * 4);
  w.shown_width = image.width;
  w.shown_height = image.height;
  present(w.id, true);
}

void Runtime::present_again(int id) {
  // (Headless, only what the program presents is a frame.)
  if (backend_->shows_menus()) present(id, false);
}

void Runtime::present(int id, bool frame) {
  Window* top = window(id);
  if (top == nullptr) return;
  while (Window* parent = window(top->parent)) top = parent;
  const bool menus = backend_->shows_menus() && popup_.open() && [&] {
    const Window* m = window(popup_.window());
    while (m != nullptr && m->parent != 0) m = window(m->parent);
    return m == top;
  }();
  if (top->children.empty() && !menus) {
    if (top->shown.empty()) return;
    const FacetWindowImage own{top->shown.data(), top->shown_width, top->shown_height,
                               static_cast<std::size_t>(top->shown_width) * 4};
    frame ? backend_->show(top->id, own) : backend_->refresh(top->id, own);
    return;
  }
  std::vector<std::uint8_t> picture(
      static_cast<std::size_t>(top->width) * static_cast<std::size_t>(top->height) * 4, 0);
  compose(*top, 0, 0, picture, top->width, top->height);
  if (menus) popup_.draw(*this, picture, top->width, top->height);
  const FacetWindowImage composed{picture.data(), top->width, top->height,
                                  static_cast<std::size_t>(top->width) * 4};
  frame ? backend_->show(top->id, composed) : backend_->refresh(top->id, composed);
}

void Runtime::compose(const Window& w, int left, int top, std::vector<std::uint8_t>& picture,
                      int width, int height) {
  // `w`'s kept picture at (left, top) of the whole (y down), clipped to it; then its children.
  for (int r = 0; r < w.shown_height; ++r) {
    const int y = top + w.shown_height - 1 - r;  // row r of the picture, from its bottom
    if (y < 0 || y >= height) continue;
    for (int c = 0; c < w.shown_width; ++c) {
      const int x = left + c;
      if (x < 0 || x >= width) continue;
      std::memcpy(
          &picture[(static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                   4],
          &w.shown[(static_cast<std::size_t>(r) * static_cast<std::size_t>(w.shown_width) +
                    static_cast<std::size_t>(c)) *
                   4],
          4);
    }
  }
  for (const int id : w.children) {
    const auto it = windows_.find(id);
    if (it != windows_.end() && it->second->visible)
      compose(*it->second, left + it->second->x, top + it->second->y, picture, width, height);
  }
}

int Runtime::create_menu(Callback<int> callback) {
  const int id = next_menu_id_++;
  menus_[id] = Menu{id, callback, {}, {}, nullptr, nullptr};
  current_menu_ = id;
  return id;
}

void Runtime::destroy_menu(int id) {
  popup_.close(*this);  // (menus are not destroyed while they are in use)
  if (Menu* m = menu(id); m != nullptr && m->destroyed) {
    const Callback<> destroyed = m->destroyed;
    m->destroyed = {};  // (once, should it destroy the menu itself)
    const int was = current_menu_;
    current_menu_ = id;
    destroyed();
    current_menu_ = was;
  }
  menus_.erase(id);
  if (current_menu_ == id) current_menu_ = 0;
  // (Attached to no button any more, and a sub-menu of no menu.)
  for (auto& [wid, w] : windows_)
    for (int& m : w->menus)
      if (m == id) m = 0;
  for (auto& [mid, m] : menus_)
    std::erase_if(m.items, [id](const MenuItem& item) { return item.submenu == id; });
}

Menu* Runtime::menu(int id) noexcept {
  const auto it = menus_.find(id);
  return it == menus_.end() ? nullptr : &it->second;
}

bool Runtime::choose(Window& w, int value, int x, int y) {
  // The menu holding the entry, depth first (a sub-menu reached twice is searched once).
  std::vector<int> seen;
  const auto holder = [&](auto&& self, int id) -> Menu* {
    Menu* m = menu(id);
    if (m == nullptr || std::find(seen.begin(), seen.end(), id) != seen.end()) return nullptr;
    seen.push_back(id);
    for (const MenuItem& item : m->items) {
      if (item.submenu == 0 && item.value == value) return m;
      if (item.submenu != 0)
        if (Menu* found = self(self, item.submenu)) return found;
    }
    return nullptr;
  };
  Menu* chosen = nullptr;
  for (int id : w.menus)
    if (chosen == nullptr && id != 0) chosen = holder(holder, id);
  if (chosen == nullptr) return false;
  // As freeglut: the status callbacks around it, the window and the chosen entry's menu current
  // (the menus a press opened are in use already, and close).
  if (popup_.open()) {
    popup_.dismiss(*this);
  } else {
    if (menu_status) menu_status(GLUT_MENU_IN_USE, x, y);
    if (menu_state != nullptr) menu_state(GLUT_MENU_IN_USE);
  }
  choose_from(w.id, chosen->id, value);
  if (menu_status) menu_status(GLUT_MENU_NOT_IN_USE, x, y);
  if (menu_state != nullptr) menu_state(GLUT_MENU_NOT_IN_USE);
  return true;
}

void Runtime::choose_from(int window_id, int menu_id, int value) {
  Menu* m = menu(menu_id);
  if (m == nullptr) return;
  if (Window* w = window(window_id)) set_current(w);
  set_current_menu(menu_id);
  m->callback(value);
  if (Window* still = window(window_id); still != nullptr) set_current(still);
}

Window* Runtime::window(int id) noexcept {
  const auto it = windows_.find(id);
  return it == windows_.end() ? nullptr : it->second.get();
}

void Runtime::set_current(Window* w) {
  current_ = w;
  if (w == nullptr) {
    facet_window_make_current(nullptr, 0, 0);
    return;
  }
  if (facet_window_make_current(w->context, w->width, w->height) == 0)
    fatal(" ERROR:  Window size " + std::to_string(w->width) + "x" + std::to_string(w->height) +
          " outside 1 to 16384");
}

void Runtime::swap_buffers(Window& w) {
  facet_window_swap_buffers(w.context);
}

void Runtime::add_timer(unsigned ms, Callback<int> callback, int value) {
  timers_.push_back({backend_->now_ms() + ms, timer_order_++, callback, value});
}

int Runtime::elapsed_ms() {
  return static_cast<int>(backend_->now_ms());
}

void Runtime::main_loop() {
  for (const auto& [id, w] : windows_) {
    if (!w->callbacks.display)
      fatal(" ERROR:  No display callback registered for window " + std::to_string(id));
  }
  leave_ = false;
  while (!leave_ && !windows_.empty()) {
    main_loop_event();
    if (leave_ || windows_.empty()) break;
    if (idle) {
      // Input that came while the frame was shown is handled before the idle function runs
      // again (as freeglut's loop meets it, after the display callback and before the idle
      // one): a click that stops an animation stops it at the frame it was given on.
      handle_events();
      if (leave_ || windows_.empty() || !initialized()) break;
      if (!idle) continue;
      idle();
      if (!initialized()) break;  // (the idle function called glutExit)
      end_if_finished();
      continue;
    }
    if (work_pending()) continue;
    // Nothing to do until the next event or timer.
    std::vector<Event> events;
    if (!backend_->poll(events, next_timer_ms())) break;  // nothing ever will be
    for (const Event& e : events) dispatch(e);
  }
  // As freeglut: GLUT is done once its loop ends (another glutInit may begin it again).
  const int action = action_on_close;
  deinitialize();
  if (action == GLUT_ACTION_EXIT) std::exit(0);
}

// (A callback may call glutExit: each step stops where GLUT is no longer initialized.)
void Runtime::handle_events() {
  std::vector<Event> events;
  backend_->poll(events, 0);
  for (const Event& e : events) {
    if (!initialized()) return;
    dispatch(e);
  }
}

void Runtime::main_loop_event() {
  handle_events();
  if (!initialized()) return;
  fire_timers();
  if (!initialized()) return;
  display_windows();
  if (!initialized()) return;
  end_if_finished();
}

Window* Runtime::window_at(Window& w, int& x, int& y) {
  // (Later sub-windows lie over earlier ones.)
  for (auto it = w.children.rbegin(); it != w.children.rend(); ++it) {
    Window* child = window(*it);
    if (child == nullptr || !child->visible) continue;
    const int cx = x - child->x, cy = y - child->y;
    if (cx < 0 || cy < 0 || cx >= child->width || cy >= child->height) continue;
    x = cx;
    y = cy;
    return window_at(*child, x, y);
  }
  return &w;
}

Event Runtime::routed(const Event& e) {
  using K = Event::Kind;
  const bool pointer = e.kind == K::kButtonDown || e.kind == K::kButtonUp || e.kind == K::kMotion ||
                       e.kind == K::kWheel;
  const bool key = e.kind == K::kKeyDown || e.kind == K::kKeyUp || e.kind == K::kSpecialDown ||
                   e.kind == K::kSpecialUp;
  Window* top = window(e.window);
  if (!backend_->shows_menus() || (!pointer && !key) || top == nullptr || top->parent != 0)
    return e;
  Event out = e;
  // (An open menu takes the pointer, as a held button's window does.)
  const int held = popup_.open() ? popup_.window() : grab_window_;
  Window* to = nullptr;
  if (pointer && held != 0 && (to = window(held)) != nullptr) {
    // (The grabbing window's place in the top-level one, summed up its parents.)
    for (const Window* p = to; p != nullptr && p->parent != 0; p = window(p->parent)) {
      out.x -= p->x;
      out.y -= p->y;
    }
  } else {
    to = window_at(*top, out.x, out.y);
  }
  out.window = to->id;
  if (e.kind == K::kButtonDown) grab_window_ = to->id;
  if (e.kind == K::kButtonUp) grab_window_ = 0;
  return out;
}

void Runtime::dispatch(const Event& given) {
  const Event e = routed(given);
  Window* w = window(e.window);
  if (w == nullptr) return;
  set_current(w);
  const Callbacks& c = w->callbacks;
  using K = Event::Kind;
  modifiers_ = e.modifiers;
  switch (e.kind) {
    case K::kKeyDown:
    case K::kKeyUp: {
      if (e.repeat && (w->ignore_key_repeat || key_repeat == GLUT_KEY_REPEAT_OFF)) break;
      const auto key = static_cast<unsigned char>(e.key);
      (e.kind == K::kKeyDown ? c.keyboard : c.keyboard_up)(key, e.x, e.y);
      break;
    }
    case K::kSpecialDown:
    case K::kSpecialUp: {
      if (e.repeat && (w->ignore_key_repeat || key_repeat == GLUT_KEY_REPEAT_OFF)) break;
      (e.kind == K::kSpecialDown ? c.special : c.special_up)(e.key, e.x, e.y);
      break;
    }
    case K::kButtonDown:
    case K::kButtonUp:
      // The pop-up menus open take the pointer; a button with a menu opens it.
      if (popup_.open()) {
        if (e.kind == K::kButtonUp && e.window == popup_.window())
          popup_.release(*this, e.button, e.x, e.y);
        break;
      }
      if (e.button >= 0 && e.button < 3 && w->menus[static_cast<std::size_t>(e.button)] != 0) {
        if (e.kind == K::kButtonDown)
          popup_.press(*this, e.window, e.button, w->menus[static_cast<std::size_t>(e.button)], e.x,
                       e.y);
        break;
      }
      c.mouse(e.button, e.kind == K::kButtonDown ? GLUT_DOWN : GLUT_UP, e.x, e.y);
      break;
    case K::kWheel:
      // Without a wheel callback, as freeglut: a press and release of button 3 (up) or 4.
      if (c.mouse_wheel) {
        c.mouse_wheel(e.button, e.value, e.x, e.y);
      } else if (c.mouse) {
        const int button = e.value > 0 ? 3 : 4;
        c.mouse(button, GLUT_DOWN, e.x, e.y);
        if (window(e.window) != nullptr) w->callbacks.mouse(button, GLUT_UP, e.x, e.y);
      }
      break;
    case K::kMotion: {
      if (popup_.open()) {
        if (e.window == popup_.window()) popup_.motion(*this, e.x, e.y);
        break;
      }
      (e.buttons != 0 ? c.motion : c.passive_motion)(e.x, e.y);
      break;
    }
    case K::kReshape:
      w->width = e.width;
      w->height = e.height;
      w->needs_reshape = true;
      w->needs_display = true;
      break;
    case K::kMenuChoice:
      if (!choose(*w, e.value, e.x, e.y)) {
        std::fprintf(stderr,
                     "facet glut: FACET_GLUT_EVENTS: no menu of window %d has an entry of "
                     "value %d\n",
                     e.window, e.value);
        std::exit(2);
      }
      break;
    case K::kEntry:
      c.entry(e.value);
      break;
    case K::kExpose:
      w->needs_display = true;
      break;
    case K::kVisibility:
      w->visible = e.value == GLUT_VISIBLE;
      if (w->visible) w->needs_display = true;
      c.visibility(e.value);
      c.window_status(w->visible ? GLUT_FULLY_RETAINED : GLUT_HIDDEN);
      break;
    case K::kClose:
      modifiers_ = -1;
      destroy_window(e.window);
      if (action_on_close == GLUT_ACTION_EXIT) std::exit(0);
      if (action_on_close == GLUT_ACTION_GLUTMAINLOOP_RETURNS) leave_ = true;
      break;
  }
  modifiers_ = -1;
}

void Runtime::fire_timers() {
  const double now = backend_->now_ms();
  std::vector<Timer> due;
  for (auto it = timers_.begin(); it != timers_.end();) {
    if (it->due <= now) {
      due.push_back(*it);
      it = timers_.erase(it);
    } else {
      ++it;
    }
  }
  std::sort(due.begin(), due.end(), [](const Timer& a, const Timer& b) {
    return a.due != b.due ? a.due < b.due : a.order < b.order;
  });
  for (const Timer& t : due) {
    if (!initialized()) return;  // (a timer called glutExit)
    t.callback(t.value);
  }
}

void Runtime::reshape(Window& w) {
  w.needs_reshape = false;
  set_current(&w);
  if (w.callbacks.reshape)
    w.callbacks.reshape(w.width, w.height);
  else
    glViewport(0, 0, w.width, w.height);
}

void Runtime::display_windows() {
  // (By id, looked up again each time: a callback may make or destroy windows.)
  std::vector<int> ids;
  for (const auto& [id, w] : windows_) ids.push_back(id);
  for (int id : ids) {
    Window* w = window(id);
    if (w != nullptr && w->needs_position) {
      w->needs_position = false;
      set_current(w);
      w->callbacks.position(w->x, w->y);
      w = window(id);
    }
    if (w != nullptr && w->needs_reshape) reshape(*w);
    w = window(id);
    if (w == nullptr || !w->needs_display || !w->visible) continue;
    w->needs_display = false;
    set_current(w);
    w->callbacks.display();
  }
}

void Runtime::end_if_finished() {
  if (backend_->finished()) std::exit(0);
}

bool Runtime::work_pending() const noexcept {
  return std::any_of(windows_.begin(), windows_.end(), [](const auto& entry) {
    const Window& w = *entry.second;
    return w.needs_reshape || w.needs_position || (w.needs_display && w.visible);
  });
}

double Runtime::next_timer_ms() const noexcept {
  if (timers_.empty()) return std::numeric_limits<double>::infinity();
  const auto first = std::min_element(timers_.begin(), timers_.end(),
                                      [](const Timer& a, const Timer& b) { return a.due < b.due; });
  return std::max(0.0, first->due - backend_->now_ms());
}

}  // namespace facet::glut
