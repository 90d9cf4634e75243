// What freeglut's GLUT has not: overlays, colour maps and video resizing. freeglut's own
// functions for them do nothing (or, for a colour map, have none to give: Facet's windows, like
// freeglut's RGBA ones, have no colour index map), and these do the same, so that a program
// that checks (glutLayerGet(GLUT_OVERLAY_POSSIBLE), glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE))
// or calls them anyway runs as it does on freeglut.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

extern "C" {

void glutEstablishOverlay() {}
void glutRemoveOverlay() {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay() {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay() {}
void glutHideOverlay() {}

void glutSetColor(int, GLfloat, GLfloat, GLfloat) {
  entry::initialized("glutSetColor");
}
GLfloat glutGetColor(int, int) {
  entry::initialized("glutGetColor");
  return -1.0f;
}
void glutCopyColormap(int) {
  entry::initialized("glutCopyColormap");
  glut::warning("glutCopyColormap not implemented yet on X11");
}

int glutVideoResizeGet(GLenum) {
  return 0;
}
void glutSetupVideoResizing() {}
void glutStopVideoResizing() {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

}  // extern "C"
