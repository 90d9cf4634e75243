// GLUT's state queries — glutGet, glutDeviceGet, glutLayerGet, glutExtensionSupported — the key
// repeat settings and glutGetModifiers. A window's buffer sizes are its context's, as GL reports
// them (freeglut asks the window system the same of its visual). Headless there is no
// auto-repeat to ignore: the settings are kept and reported.
#include <GL/freeglut.h>

#include <cstring>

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
    case GLUT_MULTISAMPLE:
      return r.samples;
    case GLUT_DISPLAY_MODE_POSSIBLE:
      return glut::mode_possible(r.display_mode) ? 1 : 0;
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      return r.action_on_close;
    case GLUT_MENU_NUM_ITEMS:
      return r.current_menu() != nullptr ? static_cast<int>(r.current_menu()->items.size()) : 0;
    case GLUT_INIT_MAJOR_VERSION:
      return r.context_major;
    case GLUT_INIT_MINOR_VERSION:
      return r.context_minor;
    case GLUT_INIT_FLAGS:
      return r.context_flags;
    case GLUT_INIT_PROFILE:
      return r.context_profile;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
      return r.stroke_join_dots ? 1 : 0;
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
    case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_STEREO:
      return 0;
    case GLUT_WINDOW_NUM_SAMPLES:
      return gl_integer(GL_SAMPLES);
    case GLUT_FULL_SCREEN:
      return w->windowed_width != 0 ? 1 : 0;
    case GLUT_WINDOW_CURSOR:
      return w->cursor;
    case GLUT_WINDOW_PARENT:
      return w->parent;
    case GLUT_WINDOW_NUM_CHILDREN:
      return static_cast<int>(w->children.size());
    case GLUT_GEOMETRY_VISUALIZE_NORMALS:
      return w->visualize_normals ? 1 : 0;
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

int glutDeviceGet(GLenum what) {
  glut::Runtime& r = entry::initialized("glutDeviceGet");
  switch (what) {
    case GLUT_HAS_KEYBOARD:
    case GLUT_HAS_MOUSE:
      return 1;
    case GLUT_NUM_MOUSE_BUTTONS:
      return 3;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT:
      return r.current() != nullptr && r.current()->ignore_key_repeat ? 1 : 0;
    case GLUT_DEVICE_KEY_REPEAT:
      return r.key_repeat;
    case GLUT_HAS_SPACEBALL:
    case GLUT_HAS_DIAL_AND_BUTTON_BOX:
    case GLUT_HAS_TABLET:
    case GLUT_NUM_SPACEBALL_BUTTONS:
    case GLUT_NUM_BUTTON_BOX_BUTTONS:
    case GLUT_NUM_DIALS:
    case GLUT_NUM_TABLET_BUTTONS:
    case GLUT_HAS_JOYSTICK:
    case GLUT_OWNS_JOYSTICK:
    case GLUT_JOYSTICK_BUTTONS:
    case GLUT_JOYSTICK_AXES:
    case GLUT_JOYSTICK_POLL_RATE:
      return 0;  // no spaceball, dials, tablet or joystick
    default:
      glut::warning("glutDeviceGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

// Overlays: none (freeglut has none either).
int glutLayerGet(GLenum what) {
  entry::initialized("glutLayerGet");
  switch (what) {
    case GLUT_OVERLAY_POSSIBLE:
    case GLUT_HAS_OVERLAY:
    case GLUT_NORMAL_DAMAGED:
      return 0;
    case GLUT_LAYER_IN_USE:
      return GLUT_NORMAL;
    case GLUT_TRANSPARENT_INDEX:
    case GLUT_OVERLAY_DAMAGED:
      return -1;
    default:
      glut::warning("glutLayerGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

// Whether the current window's GL names `name` among its extensions, as a whole word.
int glutExtensionSupported(const char* name) {
  entry::initialized("glutExtensionSupported");
  if (glut::runtime().current() == nullptr || name == nullptr || *name == '\0' ||
      std::strchr(name, ' ') != nullptr)
    return 0;
  const auto* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (list == nullptr) return 0;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  }
  return 0;
}

void glutIgnoreKeyRepeat(int ignore) {
  entry::current_window("glutIgnoreKeyRepeat").ignore_key_repeat = ignore != 0;
}

void glutSetKeyRepeat(int mode) {
  glut::Runtime& r = entry::initialized("glutSetKeyRepeat");
  if (mode == GLUT_KEY_REPEAT_OFF)
    r.key_repeat = GLUT_KEY_REPEAT_OFF;
  else if (mode == GLUT_KEY_REPEAT_ON || mode == GLUT_KEY_REPEAT_DEFAULT)
    r.key_repeat = GLUT_KEY_REPEAT_ON;  // (the default is on, as in freeglut)
  else
    glut::fatal("Invalid glutSetKeyRepeat mode: " + std::to_string(mode));
}

int glutGetModifiers() {
  const int m = entry::initialized("glutGetModifiers").modifiers();
  if (m >= 0) return m;
  glut::warning("glutGetModifiers() called outside an input callback");
  return 0;
}

}  // extern "C"
