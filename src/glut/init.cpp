// glutInit and glutExit, and the settings of the windows to come: display mode (by bits or by
// glutInitDisplayString), size, position, the context version, flags and profile; glutSetOption;
// the program's own error and warning handlers.
#include <GL/freeglut.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <string_view>

#include "entry.hpp"

namespace glut = facet::glut;

namespace {

// glutInitDisplayString's words, in freeglut's order: a word (up to any comparison that follows
// it, as in "depth>=16") names the first of these it begins, and sets that one's mode bits —
// so "acc" names "acca", which sets none, and "d" names "depth". (freeglut reads no numbers.)
struct DisplayWord {
  std::string_view name;
  unsigned bits;
};
constexpr std::array<DisplayWord, 37> kDisplayWords = {{
    {"alpha", GLUT_ALPHA},
    {"acca", 0},
    {"acc", GLUT_ACCUM},
    {"blue", 0},
    {"buffer", 0},
    {"conformant", 0},
    {"depth", GLUT_DEPTH},
    {"double", GLUT_DOUBLE},
    {"green", 0},
    {"index", GLUT_INDEX},
    {"num", 0},
    {"red", 0},
    {"rgba", GLUT_RGBA},
    {"rgb", GLUT_RGB},
    {"luminance", GLUT_LUMINANCE},
    {"stencil", GLUT_STENCIL},
    {"single", GLUT_SINGLE},
    {"stereo", GLUT_STEREO},
    {"samples", GLUT_MULTISAMPLE},
    {"slow", 0},
    {"win32pdf", 0},
    {"win32pfd", 0},
    {"xvisual", 0},
    {"xstaticgray", 0},
    {"xgrayscale", 0},
    {"xstaticcolor", 0},
    {"xpseudocolor", 0},
    {"xtruecolor", 0},
    {"xdirectcolor", 0},
    {"xstaticgrey", 0},
    {"xgreyscale", 0},
    {"xstaticcolour", 0},
    {"xpseudocolour", 0},
    {"xtruecolour", 0},
    {"xdirectcolour", 0},
    {"borderless", GLUT_BORDERLESS},
    {"aux", GLUT_AUX},
}};

}  // namespace

extern "C" {

void glutInit(int* argc, char** argv) {
  glut::runtime().init(argc, argv);
}

void glutExit() {
  glut::runtime().deinitialize();
}

void glutInitDisplayMode(unsigned int mode) {
  glut::runtime().display_mode = mode;
}

// Words separated by spaces or tabs; an unknown one is freeglut's warning.
void glutInitDisplayString(const char* text) {
  unsigned mode = 0;
  const std::string_view all = text != nullptr ? text : "";
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t start = all.find_first_not_of(" \t", at);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(all.find_first_of(" \t", start), all.size());
    const std::string_view word = all.substr(start, end - start);
    const std::string_view name =
        word.substr(0, std::min(word.find_first_of("=<>~!"), word.size()));
    const auto known = std::find_if(kDisplayWords.begin(), kDisplayWords.end(),
                                    [&](const DisplayWord& w) { return w.name.starts_with(name); });
    if (known != kDisplayWords.end())
      mode |= known->bits;
    else
      glut::warning("WARNING - Display string token not recognized:  " + std::string(word));
    at = end;
  }
  glut::runtime().display_mode = mode;
}

void glutInitErrorFunc(void (*handler)(const char*, va_list)) {
  glut::runtime().error_handler = {handler, nullptr, nullptr};
}
void glutInitErrorFuncUcall(void (*handler)(const char*, va_list, void*), void* data) {
  glut::runtime().error_handler = {nullptr, handler, data};
}
void glutInitWarningFunc(void (*handler)(const char*, va_list)) {
  glut::runtime().warning_handler = {handler, nullptr, nullptr};
}
void glutInitWarningFuncUcall(void (*handler)(const char*, va_list, void*), void* data) {
  glut::runtime().warning_handler = {nullptr, handler, data};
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
    case GLUT_MULTISAMPLE:
      r.samples = value;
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
