// GLUT's windows: making and destroying them, the current one, title, size, position and
// visibility, redisplay requests and the buffer swap.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

extern "C" {

int glutCreateWindow(const char* title) {
  return entry::initialized("glutCreateWindow").create_window(title != nullptr ? title : "");
}

void glutDestroyWindow(int window) {
  glut::Runtime& r = entry::initialized("glutDestroyWindow");
  if (r.window(window) == nullptr) return;  // (freeglut: a warning, nothing done)
  r.destroy_window(window);
}

int glutGetWindow() {
  glut::Runtime& r = entry::initialized("glutGetWindow");
  return r.current() != nullptr ? r.current()->id : 0;
}

void glutSetWindow(int window) {
  glut::Runtime& r = entry::initialized("glutSetWindow");
  if (glut::Window* w = r.window(window); w != nullptr) r.set_current(w);
}

void glutSetWindowTitle(const char* title) {
  glut::Window& w = entry::current_window("glutSetWindowTitle");
  w.title = title != nullptr ? title : "";
  glut::runtime().backend().set_title(w.id, w.title);
}

void glutSetIconTitle(const char*) {
  entry::current_window("glutSetIconTitle");  // (no icons: nothing to show it on)
}

void glutReshapeWindow(int width, int height) {
  glut::Window& w = entry::current_window("glutReshapeWindow");
  if (width <= 0 || height <= 0) return;
  glut::runtime().backend().resize_window(w.id, width, height);
}

void glutPositionWindow(int x, int y) {
  glut::Window& w = entry::current_window("glutPositionWindow");
  w.x = x;
  w.y = y;
}

void glutShowWindow() {
  glut::Window& w = entry::current_window("glutShowWindow");
  w.visible = true;
  w.needs_display = true;
}

void glutHideWindow() {
  entry::current_window("glutHideWindow").visible = false;
}

void glutIconifyWindow() {
  entry::current_window("glutIconifyWindow").visible = false;
}

void glutPostRedisplay() {
  glut::runtime().post_redisplay(entry::current_window("glutPostRedisplay"));
}

void glutPostWindowRedisplay(int window) {
  glut::Runtime& r = entry::initialized("glutPostWindowRedisplay");
  if (glut::Window* w = r.window(window); w != nullptr) r.post_redisplay(*w);
}

void glutSwapBuffers() {
  glut::Window& w = entry::current_window("glutSwapBuffers");
  glut::runtime().swap_buffers(w);
}

}  // extern "C"
