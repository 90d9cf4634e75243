// glutInit and the settings of the windows to come: display mode, size, position, the context
// version, flags and profile; glutSetOption.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;

extern "C" {

void glutInit(int* argc, char** argv) {
  glut::runtime().init(argc, argv);
}

void glutInitDisplayMode(unsigned int mode) {
  glut::runtime().display_mode = mode;
}

void glutInitWindowSize(int width, int height) {
  glut::Runtime& r = glut::runtime();
  // (freeglut keeps its size where either side is not positive.)
  if (width > 0 && height > 0) {
    r.init_width = width;
    r.init_height = height;
  }
}

void glutInitWindowPosition(int x, int y) {
  glut::Runtime& r = glut::runtime();
  r.init_x = x;
  r.init_y = y;
}

void glutInitContextVersion(int major, int minor) {
  glut::Runtime& r = glut::runtime();
  r.context_major = major;
  r.context_minor = minor;
}

void glutInitContextFlags(int flags) {
  glut::runtime().context_flags = flags;
}

void glutInitContextProfile(int profile) {
  glut::runtime().context_profile = profile;
}

void glutSetOption(GLenum option, int value) {
  glut::Runtime& r = glut::entry::initialized("glutSetOption");
  switch (option) {
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      r.action_on_close = value;
      break;
    case GLUT_INIT_WINDOW_X:
      r.init_x = value;
      break;
    case GLUT_INIT_WINDOW_Y:
      r.init_y = value;
      break;
    case GLUT_INIT_WINDOW_WIDTH:
      if (value > 0) r.init_width = value;
      break;
    case GLUT_INIT_WINDOW_HEIGHT:
      if (value > 0) r.init_height = value;
      break;
    case GLUT_INIT_DISPLAY_MODE:
      r.display_mode = static_cast<unsigned>(value);
      break;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
      r.stroke_join_dots = value != 0;
      break;
    case GLUT_GEOMETRY_VISUALIZE_NORMALS:
      if (r.current() != nullptr) r.current()->visualize_normals = value != 0;
      break;
    default:
      break;  // (freeglut warns of an unknown option and changes nothing)
  }
}

}  // extern "C"
