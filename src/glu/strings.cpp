// gluErrorString, gluGetString and gluCheckExtension (GLU 1.3 §2, §3): the messages for GL's and
// GLU's errors, the tessellator's and NURBS' included (Mesa's wording, which programs print),
// GLU's version and extensions, and the word-by-word search of an extension string.
#include <GL/glu.h>

#include <cstring>
#include <string_view>

namespace {

// The NURBS errors' messages, GLU_NURBS_ERROR1 to GLU_NURBS_ERROR37, word for word (the sample
// implementation's, typing errors included: programs print them).
constexpr const char* kNurbsErrors[37] = {
    "spline order un-supported",
    "too few knots",
    "valid knot range is empty",
    "decreasing knot sequence knot",
    "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()",
    "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data",
    "can't draw piecewise linear trimming curves",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()",
    "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve",
    "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()",
    "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve",
    "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type",
    "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice",
    "invalid property",
    "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves",
    "intersecting trim curves",
    "UNUSED",
    "unconnected trim curves",
    "unknown knot error",
    "negative vertex count encountered",
    "negative byte-stride encounteed",
    "unknown type descriptor",
    "null control point reference",
    "duplicate point on piecewise linear trimming curve",
};

}  // namespace

extern "C" {

const GLubyte* gluErrorString(GLenum error) {
  if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
    return reinterpret_cast<const GLubyte*>(kNurbsErrors[error - GLU_NURBS_ERROR1]);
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
