// GLUT's game mode: a window covering the screen at the video mode glutGameModeString asks for
// ("WxH:BPP@HZ", each part optional). Headless, the screen has one mode — 1920 × 1080, 24 bits,
// 60 Hz — and a request another size, depth or rate cannot be had: glutEnterGameMode says so
// as freeglut does when the display refuses a mode, and makes no window.
#include <GL/freeglut.h>

#include <cstdio>
#include <string>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

namespace {

constexpr int kDepth = 24, kRefresh = 60;

bool possible(glut::Runtime& r) {
  const glut::Backend& b = r.backend();
  return (r.game_width < 0 || r.game_width == b.screen_width()) &&
         (r.game_height < 0 || r.game_height == b.screen_height()) &&
         (r.game_depth < 0 || r.game_depth == kDepth || r.game_depth == 32) &&
         (r.game_refresh < 0 || r.game_refresh == kRefresh);
}

}  // namespace

extern "C" {

void glutGameModeString(const char* text) {
  glut::Runtime& r = entry::initialized("glutGameModeString");
  int w = -1, h = -1, depth = -1, refresh = -1;
  const char* s = text != nullptr ? text : "";
  // The forms in freeglut's order, the first that reads whole winning.
  if (std::sscanf(s, "%ix%i:%i@%i", &w, &h, &depth, &refresh) != 4 &&
      std::sscanf(s, "%ix%i:%i", &w, &h, &depth) != 3 &&
      std::sscanf(s, "%ix%i@%i", &w, &h, &refresh) != 3 && std::sscanf(s, "%ix%i", &w, &h) != 2 &&
      std::sscanf(s, ":%i@%i", &depth, &refresh) != 2 && std::sscanf(s, ":%i", &depth) != 1 &&
      std::sscanf(s, "@%i", &refresh) != 1)
    glut::warning(std::string("unable to parse game mode string `") + s + "'");
  r.game_width = w;
  r.game_height = h;
  r.game_depth = depth;
  r.game_refresh = refresh;
}

int glutEnterGameMode() {
  glut::Runtime& r = entry::initialized("glutEnterGameMode");
  if (r.game_window != 0) r.destroy_window(r.game_window);
  r.game_window = 0;
  if (!possible(r)) {
    glut::warning("failed to change screen settings");
    return 0;
  }
  const int x = r.init_x, y = r.init_y, w = r.init_width, h = r.init_height;
  r.init_x = r.init_y = 0;
  r.init_width = r.backend().screen_width();
  r.init_height = r.backend().screen_height();
  r.game_window = r.create_window("FREEGLUT");
  r.init_x = x;
  r.init_y = y;
  r.init_width = w;
  r.init_height = h;
  return r.game_window;
}

void glutLeaveGameMode() {
  glut::Runtime& r = entry::initialized("glutLeaveGameMode");
  if (r.game_window == 0) return;
  const int id = r.game_window;
  r.game_window = 0;
  r.destroy_window(id);
}

int glutGameModeGet(GLenum what) {
  glut::Runtime& r = entry::initialized("glutGameModeGet");
  switch (what) {
    case GLUT_GAME_MODE_ACTIVE:
    case GLUT_GAME_MODE_DISPLAY_CHANGED:
      return r.game_window != 0 ? 1 : 0;
    case GLUT_GAME_MODE_POSSIBLE:
      return possible(r) ? 1 : 0;
    case GLUT_GAME_MODE_WIDTH:
      return r.game_width;
    case GLUT_GAME_MODE_HEIGHT:
      return r.game_height;
    case GLUT_GAME_MODE_PIXEL_DEPTH:
      return r.game_depth;
    case GLUT_GAME_MODE_REFRESH_RATE:
      return r.game_refresh;
    default:
      glut::warning("Unknown gamemode get: " + std::to_string(what));
      return -1;
  }
}

}  // extern "C"
