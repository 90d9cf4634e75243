// glutGet's state queries and glutGetModifiers. A window's buffer sizes are its context's, as
// GL reports them (freeglut asks the window system the same of its visual).
#include <GL/freeglut.h>

#include "entry.hpp"
#include "facet/glut/display_mode.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

namespace {

// freeglut's version, 3.4.0, as glutGet(GLUT_VERSION) encodes it.
constexpr int kVersion = 30400;

int gl_integer(GLenum pname) {
  GLint v = 0;
  glGetIntegerv(pname, &v);
  return v;
}

}  // namespace

extern "C" {

int glutGet(GLenum what) {
  glut::Runtime& r = glut::runtime();
  // (These two answer before glutInit too.)
  if (what == GLUT_INIT_STATE) return r.initialized() ? 1 : 0;
  if (what == GLUT_VERSION) return kVersion;
  entry::initialized("glutGet");
  const glut::Window* w = r.current();
  switch (what) {
    case GLUT_ELAPSED_TIME:
      return r.elapsed_ms();
    case GLUT_SCREEN_WIDTH:
      return r.backend().screen_width();
    case GLUT_SCREEN_HEIGHT:
      return r.backend().screen_height();
    case GLUT_INIT_WINDOW_X:
      return r.init_x;
    case GLUT_INIT_WINDOW_Y:
      return r.init_y;
    case GLUT_INIT_WINDOW_WIDTH:
      return r.init_width;
    case GLUT_INIT_WINDOW_HEIGHT:
      return r.init_height;
    case GLUT_INIT_DISPLAY_MODE:
      return static_cast<int>(r.display_mode);
    case GLUT_DISPLAY_MODE_POSSIBLE:
      return glut::mode_possible(r.display_mode) ? 1 : 0;
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      return r.action_on_close;
    case GLUT_MENU_NUM_ITEMS:
      return 0;
    default:
      break;
  }
  // The rest are the current window's (0 without one, as freeglut answers).
  if (w == nullptr) return 0;
  switch (what) {
    case GLUT_WINDOW_X:
      return w->x;
    case GLUT_WINDOW_Y:
      return w->y;
    case GLUT_WINDOW_WIDTH:
      return w->width;
    case GLUT_WINDOW_HEIGHT:
      return w->height;
    case GLUT_WINDOW_BORDER_WIDTH:
    case GLUT_WINDOW_HEADER_HEIGHT:
    case GLUT_WINDOW_PARENT:
    case GLUT_WINDOW_NUM_CHILDREN:
    case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_NUM_SAMPLES:
    case GLUT_WINDOW_STEREO:
    case GLUT_FULL_SCREEN:
      return 0;
    case GLUT_WINDOW_RGBA:
      return 1;
    case GLUT_WINDOW_DOUBLEBUFFER:
      return (w->mode & GLUT_DOUBLE) != 0 ? 1 : 0;
    case GLUT_WINDOW_BUFFER_SIZE:
      return gl_integer(GL_RED_BITS) + gl_integer(GL_GREEN_BITS) + gl_integer(GL_BLUE_BITS) +
             gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_RED_SIZE:
      return gl_integer(GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE:
      return gl_integer(GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE:
      return gl_integer(GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE:
      return gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_DEPTH_SIZE:
      return gl_integer(GL_DEPTH_BITS);
    case GLUT_WINDOW_STENCIL_SIZE:
      return gl_integer(GL_STENCIL_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE:
      return gl_integer(GL_ACCUM_RED_BITS);
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
      return gl_integer(GL_ACCUM_GREEN_BITS);
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
      return gl_integer(GL_ACCUM_BLUE_BITS);
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE:
      return gl_integer(GL_ACCUM_ALPHA_BITS);
    default:
      glut::warning("glutGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

int glutGetModifiers() {
  const int m = entry::initialized("glutGetModifiers").modifiers();
  if (m >= 0) return m;
  glut::warning("glutGetModifiers() called outside an input callback");
  return 0;
}

}  // extern "C"
