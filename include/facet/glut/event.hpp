// An input event as a window system reports it to GLUT, in GLUT's terms: window coordinates
// with y from the top, GLUT's key and button codes and modifier bits.
#pragma once

namespace facet::glut {

struct Event {
  enum class Kind {
    kKeyDown,  // key: an ASCII character
    kKeyUp,
    kSpecialDown,  // key: a GLUT_KEY_* code
    kSpecialUp,
    kButtonDown,  // button: GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON
    kButtonUp,
    kMotion,      // the pointer moved (with a button held, or not: `buttons`)
    kWheel,       // button: the wheel (0); value: +1 up, −1 down
    kReshape,     // width, height: the window's new size
    kClose,       // the window's close box
    kMenuChoice,  // value: the entry chosen from the window's menus (by its value)
    kEntry,       // value: GLUT_ENTERED or GLUT_LEFT, the pointer came in or went out
    kExpose,      // the window's picture was lost and must be drawn again
    kVisibility,  // value: GLUT_VISIBLE or GLUT_NOT_VISIBLE
  };
  Kind kind = Kind::kMotion;
  int window = 0;  // GLUT's window id
  int key = 0, button = 0, value = 0;
  int x = 0, y = 0;  // the pointer, y from the window's top
  int width = 0, height = 0;
  int modifiers = 0;    // GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL | GLUT_ACTIVE_ALT
  int buttons = 0;      // bit b: button b is held
  bool repeat = false;  // a key held down repeating
};

}  // namespace facet::glut
