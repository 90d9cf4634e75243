// The GLUT tests' reference runs: preloaded (LD_PRELOAD) into a program running on Debian's
// freeglut and Mesa under Xvfb, this does what Facet's headless GLUT does with the same
// variables, so that the two runs' frames can be compared:
//
//   - each frame the program presents is written where FACET_GLUT_OUTPUT says (a binary PPM;
//     a %d in the name numbers the frames from 1), read back with glReadPixels: a
//     double-buffered window's back buffer as glutSwapBuffers is called, and its front buffer
//     at glFlush or glFinish while glDrawBuffer names it, a single-buffered one's buffer at
//     glFlush or glFinish (freeglut's glutSwapBuffers is a glFlush there);
//   - the program ends (exit 0) after FACET_GLUT_FRAMES frames, or, once a script has been
//     played, when it presents no frame for two seconds (where Facet would find nothing left
//     to do);
//   - FACET_GLUT_EVENTS (parsed by Facet's own parser, event_script.hpp) is played after the
//     first frame: each event given to the callback the program set for it (recorded here as
//     the program sets them), a menu choice to the menu that holds the entry, a reshape through
//     glutReshapeWindow. A wait of N frames ends as the N-th frame after it is presented (as on
//     Facet's virtual clock, where each frame moves time on by one), or, in a program that
//     presents no frame meanwhile, N/60 s and two seconds later.
//
// A program with sub-windows presents each window's own picture; the frame written is its
// top-level window's with each sub-window's last picture over it at its place, as Facet puts
// them together (and as the X server shows them).
//
// A frame presented while a played reshape is on its way through the X server (drawn before the
// program's reshape callback has the new size) is left out: freeglut draws such frames in
// between, at its own pace, where Facet, which resizes at once, draws none.
//
// What it cannot give as freeglut would: glutGetModifiers inside an injected callback (freeglut
// knows only X's modifiers), and the close box.
#include <GL/freeglut.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "facet/glut/event_script.hpp"

namespace {

using facet::glut::Event;
using facet::glut::ScriptStep;

template <typename F>
F next(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (f == nullptr) {
    std::fprintf(stderr, "freeglut_capture: no %s to wrap\n", name);
    std::exit(3);
  }
  return reinterpret_cast<F>(f);
}

// What the program set, per window and menu.
struct Callbacks {
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*mouse_wheel)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  int menus[3] = {0, 0, 0};
  void (*reshape)(int, int) = nullptr;
  bool resizing = false;  // a reshape played, its callback not yet called
};
struct MenuRecord {
  void (*callback)(int) = nullptr;
  std::vector<int> values, submenus;
};
std::map<int, Callbacks> windows;
std::map<int, MenuRecord> menus;
Callbacks& current() {
  return windows[glutGetWindow()];
}

// Windows in a tree of sub-windows: each one's parent, place and last picture (RGB rows from
// the bottom).
struct Pane {
  int parent = 0, x = 0, y = 0;
  std::vector<int> children;
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
};
std::map<int, Pane> panes;

int frames = 0;
std::vector<ScriptStep> script;
std::size_t next_step = 0;
int wait_until_frame = 0;  // the frame that ends the wait begun (0: none)
// How much longer than its frames' time a wait lasts by the clock: long enough that a frame the
// program is still drawing (a resize going through the X server, a test machine under load)
// ends it first, as it would on Facet.
constexpr int kPatienceMs = 2000;

void write_frame(GLenum buffer);

// The menu of `id` or its sub-menus holding `value`, or 0.
int holder(int id, int value, int depth = 0) {
  const auto it = menus.find(id);
  if (it == menus.end() || depth > 16) return 0;
  if (std::find(it->second.values.begin(), it->second.values.end(), value) !=
      it->second.values.end())
    return id;
  for (int sub : it->second.submenus)
    if (int found = holder(sub, value, depth + 1)) return found;
  return 0;
}

void deliver(const Event& e) {
  using K = Event::Kind;
  glutSetWindow(e.window);
  Callbacks& c = windows[e.window];
  const auto key = static_cast<unsigned char>(e.key);
  switch (e.kind) {
    case K::kKeyDown:
      if (c.keyboard) c.keyboard(key, e.x, e.y);
      return;
    case K::kKeyUp:
      if (c.keyboard_up) c.keyboard_up(key, e.x, e.y);
      return;
    case K::kSpecialDown:
      if (c.special) c.special(e.key, e.x, e.y);
      return;
    case K::kSpecialUp:
      if (c.special_up) c.special_up(e.key, e.x, e.y);
      return;
    case K::kButtonDown:
    case K::kButtonUp:
      if (e.button >= 0 && e.button < 3 && c.menus[e.button] != 0) return;
      if (c.mouse) c.mouse(e.button, e.kind == K::kButtonDown ? GLUT_DOWN : GLUT_UP, e.x, e.y);
      return;
    case K::kWheel:
      if (c.mouse_wheel) {
        c.mouse_wheel(e.button, e.value, e.x, e.y);
      } else if (c.mouse) {
        c.mouse(e.value > 0 ? 3 : 4, GLUT_DOWN, e.x, e.y);
        c.mouse(e.value > 0 ? 3 : 4, GLUT_UP, e.x, e.y);
      }
      return;
    case K::kMotion:
      if (e.buttons != 0 ? c.motion : c.passive_motion)
        (e.buttons != 0 ? c.motion : c.passive_motion)(e.x, e.y);
      return;
    case K::kReshape:
      // (Until the reshape callback has the new size, frames are freeglut's transitional ones.)
      if (c.reshape != nullptr) c.resizing = true;
      glutReshapeWindow(e.width, e.height);
      return;
    case K::kMenuChoice:
      for (int m : c.menus) {
        if (int found = holder(m, e.value)) {
          glutSetMenu(found);
          menus[found].callback(e.value);
          return;
        }
      }
      std::fprintf(stderr, "freeglut_capture: no menu has the value %d\n", e.value);
      std::exit(3);
    case K::kClose:
      std::fprintf(stderr, "freeglut_capture: the close box cannot be played here\n");
      std::exit(3);
  }
}

void play(int);

// After the script's last step: a program that presents no frame for kPatienceMs has nothing
// left to do, and ends (exit 0), as Facet's headless GLUT ends it (freeglut would wait on).
void end_when_quiet(int frame_before) {
  if (frames == frame_before) std::exit(0);
  next<void (*)(unsigned, void (*)(int), int)>("glutTimerFunc")(kPatienceMs, end_when_quiet,
                                                                frames);
}

// A wait's end by the clock, in a program that has presented no frame since it began.
void wait_over(int frame_at_wait) {
  if (wait_until_frame == 0 || frames != frame_at_wait) return;
  wait_until_frame = 0;
  play(0);
}

// The script's steps up to the next wait.
void play(int) {
  static const auto timer = next<void (*)(unsigned, void (*)(int), int)>("glutTimerFunc");
  for (; next_step < script.size(); ++next_step) {
    const ScriptStep& s = script[next_step];
    if (s.wait) {
      ++next_step;
      if (s.frames == 0) continue;
      wait_until_frame = frames + s.frames;
      timer(static_cast<unsigned>(s.frames * 1000 / 60 + kPatienceMs), wait_over, frames);
      return;
    }
    deliver(s.event);
  }
  if (!script.empty()) end_when_quiet(-1);
}

// Pane `id`'s picture over `picture` (width × height, rows from the bottom) at (left, top),
// then its children's.
void compose(int id, int left, int top, std::vector<unsigned char>& picture, int width,
             int height) {
  const Pane& p = panes[id];
  for (int r = 0; r < p.height; ++r) {
    const int y = height - 1 - (top + p.height - 1 - r);
    if (y < 0 || y >= height) continue;
    for (int c = 0; c < p.width; ++c) {
      const int x = left + c;
      if (x < 0 || x >= width) continue;
      std::memcpy(&picture[(static_cast<std::size_t>(y) * width + x) * 3],
                  &p.pixels[(static_cast<std::size_t>(r) * p.width + c) * 3], 3);
    }
  }
  for (int child : p.children) {
    const Pane& q = panes[child];
    compose(child, left + q.x, top + q.y, picture, width, height);
  }
}

void write_frame(GLenum buffer) {
  const char* pattern = std::getenv("FACET_GLUT_OUTPUT");
  const char* limit = std::getenv("FACET_GLUT_FRAMES");
  // A frame drawn while a played reshape goes through the X server, before the program's
  // reshape callback has the new size: freeglut's own, in between, not one Facet draws.
  if (current().resizing) return;
  ++frames;
  if (pattern != nullptr) {
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                      3);
    std::string path = pattern;
    if (const auto at = path.find("%d"); at != std::string::npos)
      path.replace(at, 2, std::to_string(frames));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    if (const auto it = panes.find(glutGetWindow()); it != panes.end()) {
      it->second.width = w;
      it->second.height = h;
      it->second.pixels = pixels;
      int top = it->first;
      while (panes[top].parent != 0) top = panes[top].parent;
      w = panes[top].width;
      h = panes[top].height;
      pixels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0);
      compose(top, 0, 0, pixels, w, h);
    }
    FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
      std::fprintf(stderr, "freeglut_capture: cannot write %s\n", path.c_str());
      std::exit(3);
    }
    std::fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; --y)
      std::fwrite(pixels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3, 3,
                  static_cast<std::size_t>(w), f);
    std::fclose(f);
  }
  if (limit != nullptr && frames >= std::atoi(limit)) std::exit(0);
  if (wait_until_frame != 0 && frames >= wait_until_frame) {
    wait_until_frame = 0;
    play(0);
  }
  if (frames == 1) {
    if (const char* events = std::getenv("FACET_GLUT_EVENTS")) {
      auto parsed = facet::glut::parse_event_script(events);
      if (const auto* why = std::get_if<std::string>(&parsed)) {
        std::fprintf(stderr, "freeglut_capture: FACET_GLUT_EVENTS: %s\n", why->c_str());
        std::exit(3);
      }
      script = std::get<std::vector<ScriptStep>>(parsed);
      next<void (*)(unsigned, void (*)(int), int)>("glutTimerFunc")(0, play, 0);
    }
  }
}

bool double_buffered() {
  GLboolean db = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &db);
  return db == GL_TRUE;
}

// Whether glDrawBuffer names the front buffer (of a double-buffered window: shown at glFlush).
bool draws_front() {
  GLint buffer = GL_BACK;
  glGetIntegerv(GL_DRAW_BUFFER, &buffer);
  return buffer == GL_FRONT || buffer == GL_FRONT_LEFT || buffer == GL_LEFT ||
         buffer == GL_FRONT_AND_BACK;
}

}  // namespace

// (Each wrapper records what the program sets and passes it on to freeglut.)
#define FACET_RECORD(name, member, type)                  \
  extern "C" void name(type callback) {                   \
    static const auto real = next<void (*)(type)>(#name); \
    current().member = callback;                          \
    real(callback);                                       \
  }
using KeyCallback = void (*)(unsigned char, int, int);
using SpecialCallback = void (*)(int, int, int);
using ButtonCallback = void (*)(int, int, int, int);
using MotionCallback = void (*)(int, int);
FACET_RECORD(glutKeyboardFunc, keyboard, KeyCallback)
FACET_RECORD(glutKeyboardUpFunc, keyboard_up, KeyCallback)
FACET_RECORD(glutSpecialFunc, special, SpecialCallback)
FACET_RECORD(glutSpecialUpFunc, special_up, SpecialCallback)
FACET_RECORD(glutMouseFunc, mouse, ButtonCallback)
FACET_RECORD(glutMouseWheelFunc, mouse_wheel, ButtonCallback)
FACET_RECORD(glutMotionFunc, motion, MotionCallback)
FACET_RECORD(glutPassiveMotionFunc, passive_motion, MotionCallback)

// The program's reshape callback, called through one that notes a played resize has arrived.
void reshaped(int width, int height) {
  Callbacks& c = current();
  c.resizing = false;
  c.reshape(width, height);
}

extern "C" void glutReshapeFunc(void (*callback)(int, int)) {
  static const auto real = next<void (*)(void (*)(int, int))>("glutReshapeFunc");
  current().reshape = callback;
  real(callback != nullptr ? reshaped : nullptr);
}

extern "C" int glutCreateMenu(void (*callback)(int)) {
  static const auto real = next<int (*)(void (*)(int))>("glutCreateMenu");
  const int id = real(callback);
  menus[id].callback = callback;
  return id;
}

extern "C" void glutAddMenuEntry(const char* label, int value) {
  static const auto real = next<void (*)(const char*, int)>("glutAddMenuEntry");
  menus[glutGetMenu()].values.push_back(value);
  real(label, value);
}

extern "C" void glutAddSubMenu(const char* label, int submenu) {
  static const auto real = next<void (*)(const char*, int)>("glutAddSubMenu");
  menus[glutGetMenu()].submenus.push_back(submenu);
  real(label, submenu);
}

extern "C" void glutAttachMenu(int button) {
  static const auto real = next<void (*)(int)>("glutAttachMenu");
  if (button >= 0 && button < 3) current().menus[button] = glutGetMenu();
  real(button);
}

extern "C" int glutCreateSubWindow(int parent, int x, int y, int width, int height) {
  static const auto real = next<int (*)(int, int, int, int, int)>("glutCreateSubWindow");
  const int id = real(parent, x, y, width, height);
  if (id == 0) return id;
  Pane& p = panes[id];
  p.parent = parent;
  p.x = glutGet(GLUT_WINDOW_X);
  p.y = glutGet(GLUT_WINDOW_Y);
  panes[parent].children.push_back(id);
  return id;
}

extern "C" void glutSwapBuffers() {
  static const auto real = next<void (*)()>("glutSwapBuffers");
  if (double_buffered()) write_frame(GL_BACK);
  real();  // single-buffered: its glFlush, below, presents
}

extern "C" void glFlush() {
  static const auto real = next<void (*)()>("glFlush");
  real();
  if (glutGetWindow() != 0 && (!double_buffered() || draws_front())) write_frame(GL_FRONT);
}

extern "C" void glFinish() {
  static const auto real = next<void (*)()>("glFinish");
  real();
  if (glutGetWindow() != 0 && (!double_buffered() || draws_front())) write_frame(GL_FRONT);
}
