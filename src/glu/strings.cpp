// gluErrorString, gluGetString and gluCheckExtension (GLU 1.3 §2, §3): the messages for GL's and
// GLU's errors (Mesa's wording, which programs print), GLU's version and extensions, and the
// word-by-word search of an extension string.
#include <GL/glu.h>

#include <cstring>
#include <string_view>

extern "C" {

const GLubyte* gluErrorString(GLenum error) {
  const char* s = nullptr;
  switch (error) {
    case GL_NO_ERROR:
      s = "no error";
      break;
    case GL_INVALID_ENUM:
    case GLU_INVALID_ENUM:
      s = "invalid enumerant";
      break;
    case GL_INVALID_VALUE:
    case GLU_INVALID_VALUE:
      s = "invalid value";
      break;
    case GL_INVALID_OPERATION:
    case GLU_INVALID_OPERATION:
      s = "invalid operation";
      break;
    case GL_STACK_OVERFLOW:
      s = "stack overflow";
      break;
    case GL_STACK_UNDERFLOW:
      s = "stack underflow";
      break;
    case GL_OUT_OF_MEMORY:
    case GLU_OUT_OF_MEMORY:
      s = "out of memory";
      break;
    case GL_TABLE_TOO_LARGE:
      s = "table too large";
      break;
    case GLU_INCOMPATIBLE_GL_VERSION:
      s = "incompatible gl version";
      break;
    case GLU_TESS_MISSING_BEGIN_POLYGON:
      s = "gluTessBeginPolygon() must precede a gluTessEndPolygon()";
      break;
    case GLU_TESS_MISSING_BEGIN_CONTOUR:
      s = "gluTessBeginContour() must precede a gluTessEndContour()";
      break;
    case GLU_TESS_MISSING_END_POLYGON:
      s = "gluTessEndPolygon() must follow a gluTessBeginPolygon()";
      break;
    case GLU_TESS_MISSING_END_CONTOUR:
      s = "gluTessEndContour() must follow a gluTessBeginContour()";
      break;
    case GLU_TESS_COORD_TOO_LARGE:
      s = "a coordinate is too large";
      break;
    case GLU_TESS_NEED_COMBINE_CALLBACK:
      s = "need combine callback";
      break;
    default:
      break;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

const GLubyte* gluGetString(GLenum name) {
  switch (name) {
    case GLU_VERSION:
      return reinterpret_cast<const GLubyte*>("1.3");
    case GLU_EXTENSIONS:
      return reinterpret_cast<const GLubyte*>("");
    default:
      return nullptr;
  }
}

GLboolean gluCheckExtension(const GLubyte* name, const GLubyte* extensions) {
  if (name == nullptr || extensions == nullptr) return GL_FALSE;
  const std::string_view want(reinterpret_cast<const char*>(name));
  std::string_view rest(reinterpret_cast<const char*>(extensions));
  if (want.empty() || want.find(' ') != std::string_view::npos) return GL_FALSE;
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == want) return GL_TRUE;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return GL_FALSE;
}

}  // extern "C"
