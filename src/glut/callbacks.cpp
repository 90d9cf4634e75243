// The current window's callbacks (glut*Func), set as freeglut sets them: ignored without a
// current window, a null display callback fatal.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;
using facet::glut::Callbacks;

extern "C" {

void glutDisplayFunc(void (*callback)()) {
  if (callback == nullptr && glut::runtime().initialized())
    glut::fatal(
        "Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut "
        "2.0.1+");
  entry::set_callback("glutDisplayFunc", &Callbacks::display, callback);
}
void glutReshapeFunc(void (*callback)(int, int)) {
  entry::set_callback("glutReshapeFunc", &Callbacks::reshape, callback);
}
void glutKeyboardFunc(void (*callback)(unsigned char, int, int)) {
  entry::set_callback("glutKeyboardFunc", &Callbacks::keyboard, callback);
}
void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int)) {
  entry::set_callback("glutKeyboardUpFunc", &Callbacks::keyboard_up, callback);
}
void glutSpecialFunc(void (*callback)(int, int, int)) {
  entry::set_callback("glutSpecialFunc", &Callbacks::special, callback);
}
void glutSpecialUpFunc(void (*callback)(int, int, int)) {
  entry::set_callback("glutSpecialUpFunc", &Callbacks::special_up, callback);
}
void glutMouseFunc(void (*callback)(int, int, int, int)) {
  entry::set_callback("glutMouseFunc", &Callbacks::mouse, callback);
}
void glutMouseWheelFunc(void (*callback)(int, int, int, int)) {
  entry::set_callback("glutMouseWheelFunc", &Callbacks::mouse_wheel, callback);
}
void glutMotionFunc(void (*callback)(int, int)) {
  entry::set_callback("glutMotionFunc", &Callbacks::motion, callback);
}
void glutPassiveMotionFunc(void (*callback)(int, int)) {
  entry::set_callback("glutPassiveMotionFunc", &Callbacks::passive_motion, callback);
}
void glutEntryFunc(void (*callback)(int)) {
  entry::set_callback("glutEntryFunc", &Callbacks::entry, callback);
}
void glutVisibilityFunc(void (*callback)(int)) {
  entry::set_callback("glutVisibilityFunc", &Callbacks::visibility, callback);
}
void glutWindowStatusFunc(void (*callback)(int)) {
  entry::set_callback("glutWindowStatusFunc", &Callbacks::window_status, callback);
}
void glutCloseFunc(void (*callback)()) {
  entry::set_callback("glutCloseFunc", &Callbacks::close, callback);
}
void glutWMCloseFunc(void (*callback)()) {
  entry::set_callback("glutWMCloseFunc", &Callbacks::close, callback);
}

}  // extern "C"
