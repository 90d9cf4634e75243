// GLUT's windows: making and destroying them, the current one, title, size, position,
// visibility, stacking, full screen, cursor and pointer, redisplay requests and the buffer swap,
// and what a program keeps with a window (glutSetWindowData, glutSetVertexAttribCoord3 & co.).
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

extern "C" {

int glutCreateWindow(const char* title) {
  return entry::initialized("glutCreateWindow").create_window(title != nullptr ? title : "");
}

int glutCreateSubWindow(int parent, int x, int y, int width, int height) {
  return entry::initialized("glutCreateSubWindow").create_subwindow(parent, x, y, width, height);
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

// The window moves (its position callback told at the next pass); a sub-window's parent and
// the sub-window are drawn again, as the X server exposes both.
void glutPositionWindow(int x, int y) {
  glut::Window& w = entry::current_window("glutPositionWindow");
  if (w.x == x && w.y == y) return;
  w.x = x;
  w.y = y;
  w.needs_position = true;
  glut::Runtime& r = glut::runtime();
  if (glut::Window* parent = r.window(w.parent)) {
    r.post_redisplay(*parent);
    r.post_redisplay(w);
  }
}

void glutShowWindow() {
  glut::Window& w = entry::current_window("glutShowWindow");
  w.visible = true;
  w.needs_display = true;
}

// (A sub-window hidden uncovers its parent, which is drawn again.)
void glutHideWindow() {
  glut::Window& w = entry::current_window("glutHideWindow");
  w.visible = false;
  glut::Runtime& r = glut::runtime();
  if (glut::Window* parent = r.window(w.parent)) r.post_redisplay(*parent);
}

void glutIconifyWindow() {
  entry::current_window("glutIconifyWindow").visible = false;
}

// Full screen: the screen's size at its origin, the windowed place and size kept to go back to.
void glutFullScreen() {
  glut::Window& w = entry::current_window("glutFullScreen");
  glut::Runtime& r = glut::runtime();
  if (w.parent != 0) {
    glut::warning("glutFullScreen called on a child window, ignoring");
    return;
  }
  if (w.windowed_width == 0) {
    w.windowed_x = w.x;
    w.windowed_y = w.y;
    w.windowed_width = w.width;
    w.windowed_height = w.height;
  }
  w.x = 0;
  w.y = 0;
  r.backend().resize_window(w.id, r.backend().screen_width(), r.backend().screen_height());
}

void glutLeaveFullScreen() {
  glut::Window& w = entry::current_window("glutLeaveFullScreen");
  if (w.windowed_width == 0) return;
  w.x = w.windowed_x;
  w.y = w.windowed_y;
  glut::runtime().backend().resize_window(w.id, w.windowed_width, w.windowed_height);
  w.windowed_width = 0;
}

void glutFullScreenToggle() {
  if (entry::current_window("glutFullScreenToggle").windowed_width == 0)
    glutFullScreen();
  else
    glutLeaveFullScreen();
}

// Raised above or lowered below the other windows: headless windows are never stacked, so
// there is nothing to change.
void glutPopWindow() {
  entry::current_window("glutPopWindow");
}
void glutPushWindow() {
  entry::current_window("glutPushWindow");
}

// The pointer moved to (x, y) in the current window: the window gets the motion event, as X
// gives one for a warp.
void glutWarpPointer(int x, int y) {
  glut::Window& w = entry::current_window("glutWarpPointer");
  glut::runtime().backend().warp_pointer(w.id, x, y);
}

void glutSetWindowData(void* data) {
  entry::current_window("glutSetWindowData").data = data;
}
void* glutGetWindowData() {
  return entry::current_window("glutGetWindowData").data;
}

void glutSetVertexAttribCoord3(GLint attribute) {
  entry::current_window("glutSetVertexAttribCoord3").vertex_attribute = attribute;
}
void glutSetVertexAttribNormal(GLint attribute) {
  entry::current_window("glutSetVertexAttribNormal").normal_attribute = attribute;
}
void glutSetVertexAttribTexCoord2(GLint attribute) {
  entry::current_window("glutSetVertexAttribTexCoord2").texcoord_attribute = attribute;
}

void glutSetCursor(int cursor) {
  entry::current_window("glutSetCursor").cursor = cursor;  // (no pointer to draw it on)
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
