// The main loop's entry points: glutMainLoop, freeglut's glutMainLoopEvent and
// glutLeaveMainLoop, the idle function and timers (runtime.hpp runs them).
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

extern "C" {

void glutMainLoop() {
  entry::initialized("glutMainLoop").main_loop();
}

void glutMainLoopEvent() {
  entry::initialized("glutMainLoopEvent").main_loop_event();
}

void glutLeaveMainLoop() {
  entry::initialized("glutLeaveMainLoop").leave_main_loop();
}

void glutIdleFunc(void (*callback)()) {
  entry::initialized("glutIdleFunc").idle = callback;
}
void glutIdleFuncUcall(void (*callback)(void*), void* data) {
  entry::initialized("glutIdleFuncUcall").idle = {callback, data};
}

void glutTimerFunc(unsigned int ms, void (*callback)(int), int value) {
  glut::Runtime& r = entry::initialized("glutTimerFunc");
  if (callback != nullptr) r.add_timer(ms, callback, value);
}
void glutTimerFuncUcall(unsigned int ms, void (*callback)(int, void*), int value, void* data) {
  glut::Runtime& r = entry::initialized("glutTimerFuncUcall");
  if (callback != nullptr) r.add_timer(ms, {callback, data}, value);
}

}  // extern "C"
