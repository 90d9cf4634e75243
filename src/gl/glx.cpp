// The part of GLX (GLX 1.4 §3.3.12, GLX_ARB_get_proc_address) that extension loaders call
// before anything else: glXGetProcAddress(ARB) — every GL entry point Facet exports, as
// OSMesaGetProcAddress finds them — and the version and strings they read. Facet's contexts
// belong to OSMesa and to Facet's GLUT: glXGetCurrentDisplay gives the display GLUT's window is
// on (window_system.hpp), which GLEW's glewInit passes to the queries here; an OSMesa context
// has none, and glewInit then reports GLEW_ERROR_NO_GLX_DISPLAY, as on Mesa's OSMesa.
#include <GL/glx.h>
#include <GL/osmesa.h>

#include "facet/gl/context.hpp"

extern "C" {

__GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
  return reinterpret_cast<__GLXextFuncPtr>(
      OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}

__GLXextFuncPtr glXGetProcAddress(const GLubyte* name) {
  return glXGetProcAddressARB(name);
}

Bool glXQueryVersion(Display*, int* major, int* minor) {
  if (major != nullptr) *major = 1;
  if (minor != nullptr) *minor = 4;
  return True;
}

const char* glXGetClientString(Display*, int name) {
  switch (name) {
    case GLX_VENDOR:
      return "Facet";
    case GLX_VERSION:
      return "1.4";
    case GLX_EXTENSIONS:
      return "GLX_ARB_get_proc_address";
    default:
      return nullptr;
  }
}

const char* glXQueryExtensionsString(Display*, int) {
  return "GLX_ARB_get_proc_address";
}

Display* glXGetCurrentDisplay() {
  const facet::gl::Context* c = facet::gl::current_context();
  return c != nullptr ? static_cast<Display*>(c->display()) : nullptr;
}

}  // extern "C"
