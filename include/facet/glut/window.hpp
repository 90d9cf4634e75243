// A GLUT window: its place and size, the callbacks GLUT calls for it, the work pending for it
// (a reshape to report, a redisplay), and the GL context that draws it (window_system.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "facet/gl/window_system.hpp"
#include "facet/glut/callback.hpp"

namespace facet::glut {

// Every per-window callback, with GLUT's signatures (empty: not set). Those of devices Facet's
// GLUT has none of (spaceball, dial and button box, tablet, joystick, multiple pointers) and of
// events its windows never get (overlays, application status, a context made anew) are kept
// as freeglut keeps them, and never called.
struct Callbacks {
  Callback<> display;
  Callback<int, int> reshape;                               // width, height
  Callback<int, int> position;                              // x, y: the window moved
  Callback<unsigned char, int, int> keyboard, keyboard_up;  // key, x, y
  Callback<int, int, int> special, special_up;              // key, x, y
  Callback<int, int, int, int> mouse;                       // button, state, x, y
  Callback<int, int, int, int> mouse_wheel;                 // wheel, direction, x, y
  Callback<int, int> motion, passive_motion;                // x, y
  Callback<int> entry, visibility, window_status;           // state
  Callback<> close;
  Callback<> overlay_display, init_context;
  Callback<int> app_status;
  Callback<int, int, int> spaceball_motion, spaceball_rotate;
  Callback<int, int> spaceball_button, button_box, dials, tablet_motion;
  Callback<int, int, int, int> tablet_button;
  Callback<unsigned int, int, int, int> joystick;  // buttons, x, y, z
  int joystick_poll_ms = 0;
  Callback<int, int> multi_entry;                       // device, state
  Callback<int, int, int, int, int> multi_button;       // device, x, y, button, state
  Callback<int, int, int> multi_motion, multi_passive;  // device, x, y
};

struct Window {
  int id = 0;
  std::string title;
  int x = 0, y = 0, width = 0, height = 0;
  unsigned mode = 0;  // the display mode it was made with
  bool visible = true;
  bool needs_reshape = true;       // its size not yet reported to the reshape callback
  bool needs_display = true;       // glutPostRedisplay, or shown for the first time
  bool needs_position = false;     // moved, its position callback not yet told
  bool ignore_key_repeat = false;  // glutIgnoreKeyRepeat
  int cursor = 0x0064;             // glutSetCursor: GLUT_CURSOR_INHERIT
  bool visualize_normals = false;  // glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS)
  std::array<int, 3> menus{};      // the menu attached to each button (0: none)
  // Full screen (glutFullScreen): the place and size to go back to (width 0: not full screen).
  int windowed_x = 0, windowed_y = 0, windowed_width = 0, windowed_height = 0;
  int parent = 0;             // a sub-window's (0: a top-level window)
  std::vector<int> children;  // its sub-windows, in the order they were made
  // A window in a tree of sub-windows: the last picture it presented (RGBA8, row 0 at the
  // bottom), for its top-level window's.
  std::vector<std::uint8_t> shown;
  int shown_width = 0, shown_height = 0;
  Callbacks callbacks;
  void* data = nullptr;  // glutSetWindowData
  // glutSetVertexAttribCoord3 & co.: the generic attributes GLUT's shapes feed (−1: none),
  // GL 2.0's way, where the coordinates' or the normals' is set (geometry.cpp).
  int vertex_attribute = -1, normal_attribute = -1, texcoord_attribute = -1;
  FacetWindowContext* context = nullptr;  // owned
};

}  // namespace facet::glut
