// The current window's callbacks (glut*Func, and freeglut's glut*FuncUcall, whose callbacks
// get a pointer of the program's back), set as freeglut sets them: ignored without a current
// window, a null display callback fatal.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;
using facet::glut::Callbacks;

namespace {

template <typename C>
void set(const char* function, C Callbacks::*slot, C callback) {
  entry::set_callback(function, slot, callback);
}

void check_display(bool null) {
  if (null && glut::runtime().initialized())
    glut::fatal(
        "Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut "
        "2.0.1+");
}

}  // namespace

extern "C" {

void glutDisplayFunc(void (*f)()) {
  check_display(f == nullptr);
  set("glutDisplayFunc", &Callbacks::display, {f});
}
void glutDisplayFuncUcall(void (*f)(void*), void* data) {
  check_display(f == nullptr);
  set("glutDisplayFuncUcall", &Callbacks::display, {f, data});
}
void glutReshapeFunc(void (*f)(int, int)) {
  set("glutReshapeFunc", &Callbacks::reshape, {f});
}
void glutReshapeFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutReshapeFuncUcall", &Callbacks::reshape, {f, data});
}
void glutPositionFunc(void (*f)(int, int)) {
  set("glutPositionFunc", &Callbacks::position, {f});
}
void glutPositionFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutPositionFuncUcall", &Callbacks::position, {f, data});
}
void glutKeyboardFunc(void (*f)(unsigned char, int, int)) {
  set("glutKeyboardFunc", &Callbacks::keyboard, {f});
}
void glutKeyboardFuncUcall(void (*f)(unsigned char, int, int, void*), void* data) {
  set("glutKeyboardFuncUcall", &Callbacks::keyboard, {f, data});
}
void glutKeyboardUpFunc(void (*f)(unsigned char, int, int)) {
  set("glutKeyboardUpFunc", &Callbacks::keyboard_up, {f});
}
void glutKeyboardUpFuncUcall(void (*f)(unsigned char, int, int, void*), void* data) {
  set("glutKeyboardUpFuncUcall", &Callbacks::keyboard_up, {f, data});
}
void glutSpecialFunc(void (*f)(int, int, int)) {
  set("glutSpecialFunc", &Callbacks::special, {f});
}
void glutSpecialFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutSpecialFuncUcall", &Callbacks::special, {f, data});
}
void glutSpecialUpFunc(void (*f)(int, int, int)) {
  set("glutSpecialUpFunc", &Callbacks::special_up, {f});
}
void glutSpecialUpFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutSpecialUpFuncUcall", &Callbacks::special_up, {f, data});
}
void glutMouseFunc(void (*f)(int, int, int, int)) {
  set("glutMouseFunc", &Callbacks::mouse, {f});
}
void glutMouseFuncUcall(void (*f)(int, int, int, int, void*), void* data) {
  set("glutMouseFuncUcall", &Callbacks::mouse, {f, data});
}
void glutMouseWheelFunc(void (*f)(int, int, int, int)) {
  set("glutMouseWheelFunc", &Callbacks::mouse_wheel, {f});
}
void glutMouseWheelFuncUcall(void (*f)(int, int, int, int, void*), void* data) {
  set("glutMouseWheelFuncUcall", &Callbacks::mouse_wheel, {f, data});
}
void glutMotionFunc(void (*f)(int, int)) {
  set("glutMotionFunc", &Callbacks::motion, {f});
}
void glutMotionFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutMotionFuncUcall", &Callbacks::motion, {f, data});
}
void glutPassiveMotionFunc(void (*f)(int, int)) {
  set("glutPassiveMotionFunc", &Callbacks::passive_motion, {f});
}
void glutPassiveMotionFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutPassiveMotionFuncUcall", &Callbacks::passive_motion, {f, data});
}
void glutEntryFunc(void (*f)(int)) {
  set("glutEntryFunc", &Callbacks::entry, {f});
}
void glutEntryFuncUcall(void (*f)(int, void*), void* data) {
  set("glutEntryFuncUcall", &Callbacks::entry, {f, data});
}
void glutVisibilityFunc(void (*f)(int)) {
  set("glutVisibilityFunc", &Callbacks::visibility, {f});
}
void glutVisibilityFuncUcall(void (*f)(int, void*), void* data) {
  set("glutVisibilityFuncUcall", &Callbacks::visibility, {f, data});
}
void glutWindowStatusFunc(void (*f)(int)) {
  set("glutWindowStatusFunc", &Callbacks::window_status, {f});
}
void glutWindowStatusFuncUcall(void (*f)(int, void*), void* data) {
  set("glutWindowStatusFuncUcall", &Callbacks::window_status, {f, data});
}
void glutCloseFunc(void (*f)()) {
  set("glutCloseFunc", &Callbacks::close, {f});
}
void glutCloseFuncUcall(void (*f)(void*), void* data) {
  set("glutCloseFuncUcall", &Callbacks::close, {f, data});
}
void glutWMCloseFunc(void (*f)()) {
  set("glutWMCloseFunc", &Callbacks::close, {f});
}
void glutWMCloseFuncUcall(void (*f)(void*), void* data) {
  set("glutWMCloseFuncUcall", &Callbacks::close, {f, data});
}

// Callbacks of what never happens to Facet's windows: kept, as freeglut keeps them.
void glutOverlayDisplayFunc(void (*f)()) {
  set("glutOverlayDisplayFunc", &Callbacks::overlay_display, {f});
}
void glutOverlayDisplayFuncUcall(void (*f)(void*), void* data) {
  set("glutOverlayDisplayFuncUcall", &Callbacks::overlay_display, {f, data});
}
void glutInitContextFunc(void (*f)()) {
  set("glutInitContextFunc", &Callbacks::init_context, {f});
}
void glutInitContextFuncUcall(void (*f)(void*), void* data) {
  set("glutInitContextFuncUcall", &Callbacks::init_context, {f, data});
}
void glutAppStatusFunc(void (*f)(int)) {
  set("glutAppStatusFunc", &Callbacks::app_status, {f});
}
void glutAppStatusFuncUcall(void (*f)(int, void*), void* data) {
  set("glutAppStatusFuncUcall", &Callbacks::app_status, {f, data});
}

// Devices Facet's GLUT has none of (glutDeviceGet reports none): kept, never called.
void glutSpaceballMotionFunc(void (*f)(int, int, int)) {
  set("glutSpaceballMotionFunc", &Callbacks::spaceball_motion, {f});
}
void glutSpaceballMotionFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutSpaceballMotionFuncUcall", &Callbacks::spaceball_motion, {f, data});
}
void glutSpaceballRotateFunc(void (*f)(int, int, int)) {
  set("glutSpaceballRotateFunc", &Callbacks::spaceball_rotate, {f});
}
void glutSpaceballRotateFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutSpaceballRotateFuncUcall", &Callbacks::spaceball_rotate, {f, data});
}
void glutSpaceballButtonFunc(void (*f)(int, int)) {
  set("glutSpaceballButtonFunc", &Callbacks::spaceball_button, {f});
}
void glutSpaceballButtonFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutSpaceballButtonFuncUcall", &Callbacks::spaceball_button, {f, data});
}
void glutButtonBoxFunc(void (*f)(int, int)) {
  set("glutButtonBoxFunc", &Callbacks::button_box, {f});
}
void glutButtonBoxFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutButtonBoxFuncUcall", &Callbacks::button_box, {f, data});
}
void glutDialsFunc(void (*f)(int, int)) {
  set("glutDialsFunc", &Callbacks::dials, {f});
}
void glutDialsFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutDialsFuncUcall", &Callbacks::dials, {f, data});
}
void glutTabletMotionFunc(void (*f)(int, int)) {
  set("glutTabletMotionFunc", &Callbacks::tablet_motion, {f});
}
void glutTabletMotionFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutTabletMotionFuncUcall", &Callbacks::tablet_motion, {f, data});
}
void glutTabletButtonFunc(void (*f)(int, int, int, int)) {
  set("glutTabletButtonFunc", &Callbacks::tablet_button, {f});
}
void glutTabletButtonFuncUcall(void (*f)(int, int, int, int, void*), void* data) {
  set("glutTabletButtonFuncUcall", &Callbacks::tablet_button, {f, data});
}
void glutJoystickFunc(void (*f)(unsigned int, int, int, int), int poll_ms) {
  set("glutJoystickFunc", &Callbacks::joystick, {f});
  if (glut::Window* w = glut::runtime().current()) w->callbacks.joystick_poll_ms = poll_ms;
}
void glutJoystickFuncUcall(void (*f)(unsigned int, int, int, int, void*), int poll_ms, void* data) {
  set("glutJoystickFuncUcall", &Callbacks::joystick, {f, data});
  if (glut::Window* w = glut::runtime().current()) w->callbacks.joystick_poll_ms = poll_ms;
}
// Polls the joystick now: there is none to poll.
void glutForceJoystickFunc() {
  entry::initialized("glutForceJoystickFunc");
}
void glutMultiEntryFunc(void (*f)(int, int)) {
  set("glutMultiEntryFunc", &Callbacks::multi_entry, {f});
}
void glutMultiEntryFuncUcall(void (*f)(int, int, void*), void* data) {
  set("glutMultiEntryFuncUcall", &Callbacks::multi_entry, {f, data});
}
void glutMultiButtonFunc(void (*f)(int, int, int, int, int)) {
  set("glutMultiButtonFunc", &Callbacks::multi_button, {f});
}
void glutMultiButtonFuncUcall(void (*f)(int, int, int, int, int, void*), void* data) {
  set("glutMultiButtonFuncUcall", &Callbacks::multi_button, {f, data});
}
void glutMultiMotionFunc(void (*f)(int, int, int)) {
  set("glutMultiMotionFunc", &Callbacks::multi_motion, {f});
}
void glutMultiMotionFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutMultiMotionFuncUcall", &Callbacks::multi_motion, {f, data});
}
void glutMultiPassiveFunc(void (*f)(int, int, int)) {
  set("glutMultiPassiveFunc", &Callbacks::multi_passive, {f});
}
void glutMultiPassiveFuncUcall(void (*f)(int, int, int, void*), void* data) {
  set("glutMultiPassiveFuncUcall", &Callbacks::multi_passive, {f, data});
}

}  // extern "C"
