// The GLUT state of a process, and its main loop: what glutInit sets up, the windows and the
// current one, the idle function and timers, and the loop that turns a back end's events into
// callbacks (freeglut 3's order: each pass delivers the events, fires the due timers, then
// reshapes and redisplays the windows that need it; glutMainLoop calls the idle function
// between passes, or waits for the next event or timer).
//
// GLUT's API is a process-wide state machine, so there is one Runtime (runtime()), made at the
// first call and never destroyed: a program may call exit() from any callback, and its windows'
// contexts must outlive everything that might still draw.
#pragma once

#include <cstdarg>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "facet/glut/backend.hpp"
#include "facet/glut/menu.hpp"
#include "facet/glut/popup_menus.hpp"
#include "facet/glut/window.hpp"

namespace facet::glut {

// A program's handler of GLUT's messages, given a printf format and its arguments (Facet's are
// "%s" and the message).
struct MessageHandler {
  void (*plain)(const char* format, va_list args) = nullptr;
  void (*with_data)(const char* format, va_list args, void* data) = nullptr;
  void* data = nullptr;

  explicit operator bool() const noexcept { return plain != nullptr || with_data != nullptr; }
};

class Runtime {
 public:
  // --- glutInit and the initial window settings ---
  bool initialized() const noexcept { return backend_ != nullptr; }
  // glutInit: takes GLUT's X options out of argv (-display NAME, -geometry WxH+X+Y, -iconic,
  // -indirect, -direct, -gldebug, -sync), then chooses the back end (headless here: there is no
  // display). A bad FACET_GLUT_* variable is one error line and exit 2.
  void init(int* argc, char** argv);
  // For glutInit's tests: the back end GLUT uses instead of the environment's.
  void init_with(std::unique_ptr<Backend> backend, const std::string& program);
  // glutExit: every window and menu destroyed (their close and destroy callbacks called), the
  // timers and the idle function gone, the initial settings back to freeglut's; glutInit may
  // be called again.
  void deinitialize();
  // At the process's exit (exit() anywhere, the headless frame count reached), as freeglut's
  // exit handler does: each window's close callback and each menu's destroy callback, the
  // window or menu current. The windows' contexts are kept: something of GL's may still draw.
  void at_exit();
  // glutInitErrorFunc and glutInitWarningFunc: the program's own handling of GLUT's messages.
  MessageHandler error_handler, warning_handler;
  const std::string& program_name() const noexcept { return program_; }
  Backend& backend() noexcept { return *backend_; }

  unsigned display_mode = 16;  // GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH, as freeglut's
  int samples = 4;  // glutSetOption(GLUT_MULTISAMPLE): what a GLUT_MULTISAMPLE window asks for
  int init_x = -1, init_y = -1, init_width = 300, init_height = 300;
  int action_on_close = 0;  // GLUT_ACTION_EXIT
  // glutInitContextVersion, Flags and Profile: the context the windows to come ask for (Facet's
  // GL is 1.5 with the compatibility profile's state; a later version or the core profile is
  // refused at glutCreateWindow as freeglut refuses what its driver cannot make).
  int context_major = 1, context_minor = 0, context_flags = 0, context_profile = 0;
  int key_repeat = 1;             // glutSetKeyRepeat: GLUT_KEY_REPEAT_ON (freeglut's default)
  bool stroke_join_dots = false;  // glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS)

  // --- game mode (glutGameModeString; -1: the screen's) ---
  int game_width = -1, game_height = -1, game_depth = -1, game_refresh = -1;
  int game_window = 0;  // the game mode window (0: not in game mode)

  // --- windows ---
  // A window of the initial size, position and display mode (an impossible mode, or a context
  // that cannot be made: GLUT's error and exit 1), made current.
  int create_window(const std::string& title);
  // glutCreateSubWindow: a window inside `parent` at (x, y) of it (freeglut's negative places
  // and sizes), of the initial display mode, made current; 0 for no such parent. Its pictures
  // are shown over its parent's.
  int create_subwindow(int parent, int x, int y, int width, int height);
  void destroy_window(int id);
  Window* window(int id) noexcept;
  Window* current() noexcept { return current_; }
  // What a window's context presented: to the back end, a top-level window's own picture with
  // its sub-windows' last ones over it, and the pop-up menus open over it.
  void show(Window& w, const FacetWindowImage& image);
  // The top-level window of `window` shown again from the pictures kept (a menu opened, moved
  // over or closed).
  void present_again(int window);
  // The entry of value `value` of menu `menu` chosen over window `window`: the menu current,
  // its callback called, the window current again.
  void choose_from(int window, int menu, int value);
  // Makes the window current, and its context current on its surface (null: none).
  void set_current(Window* w);
  int window_count() const noexcept { return static_cast<int>(windows_.size()); }

  // --- menus ---
  int create_menu(Callback<int> callback);
  void destroy_menu(int id);
  Menu* menu(int id) noexcept;
  Menu* current_menu() noexcept { return menu(current_menu_); }
  void set_current_menu(int id) noexcept { current_menu_ = id; }
  Callback<int, int, int> menu_status;       // glutMenuStatusFunc: status, x, y
  void (*menu_state)(int status) = nullptr;  // glutMenuStateFunc

  // --- the loop ---
  void post_redisplay(Window& w) noexcept { w.needs_display = true; }
  void swap_buffers(Window& w);
  void main_loop();
  void main_loop_event();
  void leave_main_loop() noexcept { leave_ = true; }
  Callback<> idle;
  void add_timer(unsigned ms, Callback<int> callback, int value);
  int elapsed_ms();
  // glutGetModifiers: the modifiers of the input event being delivered, or −1 outside one.
  int modifiers() const noexcept { return modifiers_; }

 private:
  struct Timer {
    double due;
    std::uint64_t order;  // timers due at the same time fire in the order they were set
    Callback<int> callback;
    int value;
  };

  int make_window(const std::string& title, Window* parent, int x, int y, int width, int height);
  // The top-level window of `window` shown from the pictures kept: as a frame of the program's,
  // or (not `frame`) again with a menu's change.
  void present(int window, bool frame);
  void compose(const Window& w, int left, int top, std::vector<std::uint8_t>& picture, int width,
               int height);
  // The events the back end has now, each dispatched.
  void handle_events();
  void dispatch(const Event& e);
  // On a display, input comes to top-level windows: each pointer or key event goes to the
  // sub-window under the pointer (the last made of those shown there, deepest first), in its
  // coordinates, as X gives it to freeglut's child window; while a button is held, to the
  // window it was pressed in, and while a menu is open, to the menu's window. Events for a
  // sub-window, and headless ones, go where they say.
  Event routed(const Event& e);
  // The sub-window of `w` (or w) under (x, y) of w, and (x, y) in its coordinates.
  Window* window_at(Window& w, int& x, int& y);
  int grab_window_ = 0;  // the window a held button was pressed in (0: none)
  // The entry of value `value` in the menus attached to w's buttons, searched button by button
  // and depth first through sub-menus, chosen: its menu's callback called with the value.
  // Returns false where there is none.
  bool choose(Window& w, int value, int x, int y);
  void fire_timers();
  void display_windows();
  void reshape(Window& w);
  // Ends the program where the back end has finished (exit 0), or returns.
  void end_if_finished();
  bool work_pending() const noexcept;
  double next_timer_ms() const noexcept;

  std::unique_ptr<Backend> backend_;
  std::string program_;
  std::map<int, std::unique_ptr<Window>> windows_;
  Window* current_ = nullptr;
  int next_id_ = 1;
  std::map<int, Menu> menus_;
  PopupMenus popup_;
  int current_menu_ = 0;
  int next_menu_id_ = 1;
  std::vector<Timer> timers_;
  std::uint64_t timer_order_ = 0;
  bool leave_ = false;
  bool deinitializing_ = false;
  int modifiers_ = -1;
};

Runtime& runtime();

// GLUT's fatal error, as freeglut reports it: "freeglut (PROGRAM): MESSAGE" on stderr (or to the
// program's error handler), GLUT deinitialized, exit 1.
[[noreturn]] void fatal(const std::string& message);
// GLUT's warning, the same line (or to the program's warning handler) without the exit.
void warning(const std::string& message);

}  // namespace facet::glut
