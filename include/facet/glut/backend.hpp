// What GLUT needs from a window system: windows that show the frames their contexts present,
// the input events, and the time. Two implement it: the headless back end
// (headless_backend.hpp), and SDL2 windows where there is a display.
#pragma once

#include <string>
#include <vector>

#include "facet/gl/window_system.hpp"
#include "facet/glut/event.hpp"

namespace facet::glut {

class Backend {
 public:
  virtual ~Backend() = default;

  virtual void open_window(int id, const std::string& title, int x, int y, int width,
                           int height) = 0;
  virtual void close_window(int id) = 0;
  virtual void set_title(int id, const std::string& title) = 0;
  // A window asks for a new size; the back end answers with a kReshape event when it has it.
  virtual void resize_window(int id, int width, int height) = 0;
  // The pointer moved by the program to (x, y) in the window (y from the top): the window gets
  // the kMotion event a move there gives.
  virtual void warp_pointer(int id, int x, int y) = 0;
  // A frame the window's context presented (window_system.hpp's image, row 0 at the bottom).
  virtual void show(int id, const FacetWindowImage& image) = 0;
  // The window's picture again with something of GLUT's over it (a menu), not a frame of the
  // program's: on a display only.
  virtual void refresh(int id, const FacetWindowImage& image) = 0;

  // The events that have arrived, appended to `out`, after waiting up to `wait_ms` for the
  // first one where none has (0: not waiting; infinite: until one comes). Returns false where
  // the wait is endless and no event will ever come: the program has nothing left to do.
  virtual bool poll(std::vector<Event>& out, double wait_ms) = 0;
  // Milliseconds since the back end began (glutGet(GLUT_ELAPSED_TIME)).
  virtual double now_ms() = 0;
  // Whether the program should end now, its work done (the headless frame count reached).
  virtual bool finished() const = 0;
  // Whether the windows are on a display, where GLUT's pop-up menus are drawn over them (not
  // headless: the frames are the program's, as freeglut's menus are windows of their own).
  virtual bool shows_menus() const = 0;
  // The screen's size in pixels (glutGet(GLUT_SCREEN_WIDTH), ...).
  virtual int screen_width() const = 0;
  virtual int screen_height() const = 0;
  // The display the windows are on, as glXGetCurrentDisplay gives it to the program (GLEW's
  // glewInit asks for one, and hands it to GLX's queries alone): an X Display* for SDL's
  // windows on X, null where it has none; headless, a handle of the back end's own, which
  // Facet's GLX functions take and no X call can.
  virtual void* display() const = 0;
};

}  // namespace facet::glut
