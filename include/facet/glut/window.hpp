// A GLUT window: its place and size, the callbacks GLUT calls for it, the work pending for it
// (a reshape to report, a redisplay), and the GL context that draws it (window_system.hpp).
#pragma once

#include <array>
#include <string>

#include "facet/gl/window_system.hpp"

namespace facet::glut {

// Every per-window callback, with GLUT's signatures (null: not set).
struct Callbacks {
  void (*display)() = nullptr;
  void (*reshape)(int width, int height) = nullptr;
  void (*keyboard)(unsigned char key, int x, int y) = nullptr;
  void (*keyboard_up)(unsigned char key, int x, int y) = nullptr;
  void (*special)(int key, int x, int y) = nullptr;
  void (*special_up)(int key, int x, int y) = nullptr;
  void (*mouse)(int button, int state, int x, int y) = nullptr;
  void (*mouse_wheel)(int wheel, int direction, int x, int y) = nullptr;
  void (*motion)(int x, int y) = nullptr;
  void (*passive_motion)(int x, int y) = nullptr;
  void (*entry)(int state) = nullptr;
  void (*visibility)(int state) = nullptr;
  void (*window_status)(int state) = nullptr;
  void (*close)() = nullptr;
};

struct Window {
  int id = 0;
  std::string title;
  int x = 0, y = 0, width = 0, height = 0;
  unsigned mode = 0;  // the display mode it was made with
  bool visible = true;
  bool needs_reshape = true;       // its size not yet reported to the reshape callback
  bool needs_display = true;       // glutPostRedisplay, or shown for the first time
  bool ignore_key_repeat = false;  // glutIgnoreKeyRepeat
  int cursor = 0x0064;             // glutSetCursor: GLUT_CURSOR_INHERIT
  bool visualize_normals = false;  // glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS)
  std::array<int, 3> menus{};      // the menu attached to each button (0: none)
  // Full screen (glutFullScreen): the place and size to go back to (width 0: not full screen).
  int windowed_x = 0, windowed_y = 0, windowed_width = 0, windowed_height = 0;
  Callbacks callbacks;
  FacetWindowContext* context = nullptr;  // owned
};

}  // namespace facet::glut
