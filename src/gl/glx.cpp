// The part of GLX (GLX 1.4 §3.3.12, GLX_ARB_get_proc_address) that extension loaders call
// before anything else: glXGetProcAddress(ARB) — every GL entry point Facet exports, as
// OSMesaGetProcAddress finds them — and the version and strings they read. Facet's contexts
// belong to OSMesa and to Facet's GLUT, not to an X display, so glXGetCurrentDisplay has none:
// GLEW's glewInit has loaded GL's functions by then, and reports GLEW_ERROR_NO_GLX_DISPLAY only
// for its GLX extensions.
#include <GL/glx.h>
#include <GL/osmesa.h>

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
  return nullptr;
}

}  // extern "C"
