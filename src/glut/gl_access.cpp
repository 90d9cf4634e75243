// What GLUT gives a program of its GL: entry points by name (glutGetProcAddress: GLUT's own,
// then GL's, as OSMesaGetProcAddress finds them — null for a name Facet's GL has not, where
// GLX would return a stub), the GL errors pending reported (glutReportErrors, each as freeglut
// words it), and the buffer configurations a window could have (glutGetModeValues).
#include <GL/freeglut.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "entry.hpp"
#include "facet/glut/display_mode.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

namespace {

const char* error_words(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "invalid enumerant";
    case GL_INVALID_VALUE:
      return "invalid value";
    case GL_INVALID_OPERATION:
      return "invalid operation";
    case GL_STACK_OVERFLOW:
      return "stack overflow";
    case GL_STACK_UNDERFLOW:
      return "stack underflow";
    case GL_OUT_OF_MEMORY:
      return "out of memory";
    case 0x8031:  // GL_TABLE_TOO_LARGE
      return "table too large";
    case 0x0506:  // GL_INVALID_FRAMEBUFFER_OPERATION
      return "invalid framebuffer operation";
    case 0x8065:  // GL_TEXTURE_TOO_LARGE
      return "texture too large";
    default:
      return "unknown GL error";
  }
}

}  // namespace

extern "C" {

GLUTproc glutGetProcAddress(const char* name) {
  entry::initialized("glutGetProcAddress");
  if (name == nullptr) return nullptr;
  if (std::strncmp(name, "glut", 4) == 0)
    return reinterpret_cast<GLUTproc>(dlsym(RTLD_DEFAULT, name));
  return reinterpret_cast<GLUTproc>(OSMesaGetProcAddress(name));
}

void glutReportErrors() {
  entry::initialized("glutReportErrors");
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    glut::warning(std::string("GL error: ") + error_words(e));
}

// None: Facet's windows have one sample a pixel and no auxiliary buffers.
// The caller frees the array (as freeglut's). Facet's windows have no auxiliary buffers.
int* glutGetModeValues(GLenum mode, int* size) {
  entry::initialized("glutGetModeValues");
  if (size != nullptr) *size = 0;
  if (mode != GLUT_MULTISAMPLE || size == nullptr) return nullptr;
  constexpr int kCount = static_cast<int>(std::size(glut::kSampleCounts));
  auto* values = static_cast<int*>(std::malloc(sizeof(int) * kCount));
  if (values == nullptr) return nullptr;
  std::copy_n(glut::kSampleCounts, kCount, values);
  *size = kCount;
  return values;
}

}  // extern "C"
