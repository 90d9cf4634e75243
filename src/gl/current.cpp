// The current vertex attributes (GL 1.5 §2.7): glColor, glSecondaryColor, glNormal,
// glTexCoord, glMultiTexCoord, glFogCoord and glEdgeFlag, each allowed between glBegin and glEnd.
// Integer colours and normals are normalized by table 2.9: an unsigned c of b bits is
// c / (2ᵇ − 1), a signed one (2c + 1) / (2ᵇ − 1); texture coordinates are taken as they are.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

using facet::gl::Context;
namespace gl = facet::gl;
namespace entry = facet::gl::entry;

namespace {

// c / 255 for every unsigned byte, as normalized() computes it (the common colour type: a
// table instead of a division in doubles for each component of every glColor4ub).
constexpr std::array<float, 256> kUnsignedBytes = [] {
  std::array<float, 256> t{};
  for (int c = 0; c < 256; ++c) t[static_cast<std::size_t>(c)] = static_cast<float>(c / 255.0);
  return t;
}();

template <typename T>
float normalized(T c) {
  if constexpr (std::is_same_v<T, GLubyte>) {
    return kUnsignedBytes[c];
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<float>(c);
  } else {
    constexpr double kMax =
        static_cast<double>(std::numeric_limits<std::make_unsigned_t<T>>::max());
    if constexpr (std::is_signed_v<T>)
      return static_cast<float>((2.0 * c + 1.0) / kMax);
    else
      return static_cast<float>(c / kMax);
  }
}

void color(glm::vec4 rgba) {
  entry::command(
      "glColor",
      [=](Context& c) {
        c.attribute_changes(gl::kColor);
        c.current.color = rgba;
        c.track_color_material();
      },
      entry::kInside);
}
template <typename T>
void color3(T r, T g, T b) {
  color({normalized(r), normalized(g), normalized(b), 1});
}
template <typename T>
void color4(T r, T g, T b, T a) {
  color({normalized(r), normalized(g), normalized(b), normalized(a)});
}

template <typename T>
void secondary_color3(T r, T g, T b) {
  const glm::vec4 rgba(normalized(r), normalized(g), normalized(b), 1);
  entry::command(
      "glSecondaryColor",
      [=](Context& c) {
        c.attribute_changes(gl::kSecondaryColor);
        c.current.secondary_color = rgba;
      },
      entry::kInside);
}

template <typename T>
void normal3(T x, T y, T z) {
  const glm::vec3 n(normalized(x), normalized(y), normalized(z));
  entry::command(
      "glNormal",
      [=](Context& c) {
        c.attribute_changes(gl::kNormal);
        c.current.normal = n;
      },
      entry::kInside);
}

void tex_coord(GLenum unit, double s, double t, double r, double q) {
  const glm::vec4 st(static_cast<float>(s), static_cast<float>(t), static_cast<float>(r),
                     static_cast<float>(q));
  entry::command(
      "glMultiTexCoord",
      [=](Context& c) {
        if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + facet::gl::kMaxTextureUnits)
          return c.invalid_enum("texture unit", unit);
        c.attribute_changes(gl::kTexCoord + static_cast<int>(unit - GL_TEXTURE0));
        c.current.tex_coords[unit - GL_TEXTURE0] = st;
      },
      entry::kInside);
}

void fog_coord(double f) {
  const auto v = static_cast<float>(f);
  entry::command(
      "glFogCoord",
      [=](Context& c) {
        c.attribute_changes(gl::kFogCoord);
        c.current.fog_coord = v;
      },
      entry::kInside);
}

}  // namespace

extern "C" {

void glColor3b(GLbyte r, GLbyte g, GLbyte b) {
  color3(r, g, b);
}
void glColor3d(GLdouble r, GLdouble g, GLdouble b) {
  color3(r, g, b);
}
void glColor3f(GLfloat r, GLfloat g, GLfloat b) {
  color3(r, g, b);
}
void glColor3i(GLint r, GLint g, GLint b) {
  color3(r, g, b);
}
void glColor3s(GLshort r, GLshort g, GLshort b) {
  color3(r, g, b);
}
void glColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  color3(r, g, b);
}
void glColor3ui(GLuint r, GLuint g, GLuint b) {
  color3(r, g, b);
}
void glColor3us(GLushort r, GLushort g, GLushort b) {
  color3(r, g, b);
}
void glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  color4(r, g, b, a);
}
void glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  color4(r, g, b, a);
}
void glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  color4(r, g, b, a);
}
void glColor4i(GLint r, GLint g, GLint b, GLint a) {
  color4(r, g, b, a);
}
void glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  color4(r, g, b, a);
}
void glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  color4(r, g, b, a);
}
void glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  color4(r, g, b, a);
}
void glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  color4(r, g, b, a);
}
void glColor3bv(const GLbyte* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3dv(const GLdouble* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3fv(const GLfloat* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3iv(const GLint* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3sv(const GLshort* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3ubv(const GLubyte* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3uiv(const GLuint* v) {
  color3(v[0], v[1], v[2]);
}
void glColor3usv(const GLushort* v) {
  color3(v[0], v[1], v[2]);
}
void glColor4bv(const GLbyte* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4dv(const GLdouble* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4fv(const GLfloat* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4iv(const GLint* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4sv(const GLshort* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4ubv(const GLubyte* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4uiv(const GLuint* v) {
  color4(v[0], v[1], v[2], v[3]);
}
void glColor4usv(const GLushort* v) {
  color4(v[0], v[1], v[2], v[3]);
}

void glSecondaryColor3b(GLbyte r, GLbyte g, GLbyte b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3d(GLdouble r, GLdouble g, GLdouble b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3i(GLint r, GLint g, GLint b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3s(GLshort r, GLshort g, GLshort b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3ui(GLuint r, GLuint g, GLuint b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3us(GLushort r, GLushort g, GLushort b) {
  secondary_color3(r, g, b);
}
void glSecondaryColor3bv(const GLbyte* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3dv(const GLdouble* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3fv(const GLfloat* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3iv(const GLint* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3sv(const GLshort* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3ubv(const GLubyte* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3uiv(const GLuint* v) {
  secondary_color3(v[0], v[1], v[2]);
}
void glSecondaryColor3usv(const GLushort* v) {
  secondary_color3(v[0], v[1], v[2]);
}

void glNormal3b(GLbyte x, GLbyte y, GLbyte z) {
  normal3(x, y, z);
}
void glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  normal3(x, y, z);
}
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  normal3(x, y, z);
}
void glNormal3i(GLint x, GLint y, GLint z) {
  normal3(x, y, z);
}
void glNormal3s(GLshort x, GLshort y, GLshort z) {
  normal3(x, y, z);
}
void glNormal3bv(const GLbyte* v) {
  normal3(v[0], v[1], v[2]);
}
void glNormal3dv(const GLdouble* v) {
  normal3(v[0], v[1], v[2]);
}
void glNormal3fv(const GLfloat* v) {
  normal3(v[0], v[1], v[2]);
}
void glNormal3iv(const GLint* v) {
  normal3(v[0], v[1], v[2]);
}
void glNormal3sv(const GLshort* v) {
  normal3(v[0], v[1], v[2]);
}

void glTexCoord1d(GLdouble s) {
  tex_coord(GL_TEXTURE0, s, 0, 0, 1);
}
void glTexCoord1f(GLfloat s) {
  tex_coord(GL_TEXTURE0, s, 0, 0, 1);
}
void glTexCoord1i(GLint s) {
  tex_coord(GL_TEXTURE0, s, 0, 0, 1);
}
void glTexCoord1s(GLshort s) {
  tex_coord(GL_TEXTURE0, s, 0, 0, 1);
}
void glTexCoord2d(GLdouble s, GLdouble t) {
  tex_coord(GL_TEXTURE0, s, t, 0, 1);
}
void glTexCoord2f(GLfloat s, GLfloat t) {
  tex_coord(GL_TEXTURE0, s, t, 0, 1);
}
void glTexCoord2i(GLint s, GLint t) {
  tex_coord(GL_TEXTURE0, s, t, 0, 1);
}
void glTexCoord2s(GLshort s, GLshort t) {
  tex_coord(GL_TEXTURE0, s, t, 0, 1);
}
void glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
  tex_coord(GL_TEXTURE0, s, t, r, 1);
}
void glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  tex_coord(GL_TEXTURE0, s, t, r, 1);
}
void glTexCoord3i(GLint s, GLint t, GLint r) {
  tex_coord(GL_TEXTURE0, s, t, r, 1);
}
void glTexCoord3s(GLshort s, GLshort t, GLshort r) {
  tex_coord(GL_TEXTURE0, s, t, r, 1);
}
void glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  tex_coord(GL_TEXTURE0, s, t, r, q);
}
void glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  tex_coord(GL_TEXTURE0, s, t, r, q);
}
void glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  tex_coord(GL_TEXTURE0, s, t, r, q);
}
void glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
  tex_coord(GL_TEXTURE0, s, t, r, q);
}
void glTexCoord1dv(const GLdouble* v) {
  tex_coord(GL_TEXTURE0, v[0], 0, 0, 1);
}
void glTexCoord1fv(const GLfloat* v) {
  tex_coord(GL_TEXTURE0, v[0], 0, 0, 1);
}
void glTexCoord1iv(const GLint* v) {
  tex_coord(GL_TEXTURE0, v[0], 0, 0, 1);
}
void glTexCoord1sv(const GLshort* v) {
  tex_coord(GL_TEXTURE0, v[0], 0, 0, 1);
}
void glTexCoord2dv(const GLdouble* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], 0, 1);
}
void glTexCoord2fv(const GLfloat* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], 0, 1);
}
void glTexCoord2iv(const GLint* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], 0, 1);
}
void glTexCoord2sv(const GLshort* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], 0, 1);
}
void glTexCoord3dv(const GLdouble* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
void glTexCoord3fv(const GLfloat* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
void glTexCoord3iv(const GLint* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
void glTexCoord3sv(const GLshort* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
void glTexCoord4dv(const GLdouble* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
void glTexCoord4fv(const GLfloat* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
void glTexCoord4iv(const GLint* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
void glTexCoord4sv(const GLshort* v) {
  tex_coord(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}

void glMultiTexCoord1d(GLenum u, GLdouble s) {
  tex_coord(u, s, 0, 0, 1);
}
void glMultiTexCoord1f(GLenum u, GLfloat s) {
  tex_coord(u, s, 0, 0, 1);
}
void glMultiTexCoord1i(GLenum u, GLint s) {
  tex_coord(u, s, 0, 0, 1);
}
void glMultiTexCoord1s(GLenum u, GLshort s) {
  tex_coord(u, s, 0, 0, 1);
}
void glMultiTexCoord2d(GLenum u, GLdouble s, GLdouble t) {
  tex_coord(u, s, t, 0, 1);
}
void glMultiTexCoord2f(GLenum u, GLfloat s, GLfloat t) {
  tex_coord(u, s, t, 0, 1);
}
void glMultiTexCoord2i(GLenum u, GLint s, GLint t) {
  tex_coord(u, s, t, 0, 1);
}
void glMultiTexCoord2s(GLenum u, GLshort s, GLshort t) {
  tex_coord(u, s, t, 0, 1);
}
void glMultiTexCoord3d(GLenum u, GLdouble s, GLdouble t, GLdouble r) {
  tex_coord(u, s, t, r, 1);
}
void glMultiTexCoord3f(GLenum u, GLfloat s, GLfloat t, GLfloat r) {
  tex_coord(u, s, t, r, 1);
}
void glMultiTexCoord3i(GLenum u, GLint s, GLint t, GLint r) {
  tex_coord(u, s, t, r, 1);
}
void glMultiTexCoord3s(GLenum u, GLshort s, GLshort t, GLshort r) {
  tex_coord(u, s, t, r, 1);
}
void glMultiTexCoord4d(GLenum u, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  tex_coord(u, s, t, r, q);
}
void glMultiTexCoord4f(GLenum u, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  tex_coord(u, s, t, r, q);
}
void glMultiTexCoord4i(GLenum u, GLint s, GLint t, GLint r, GLint q) {
  tex_coord(u, s, t, r, q);
}
void glMultiTexCoord4s(GLenum u, GLshort s, GLshort t, GLshort r, GLshort q) {
  tex_coord(u, s, t, r, q);
}
void glMultiTexCoord1dv(GLenum u, const GLdouble* v) {
  tex_coord(u, v[0], 0, 0, 1);
}
void glMultiTexCoord1fv(GLenum u, const GLfloat* v) {
  tex_coord(u, v[0], 0, 0, 1);
}
void glMultiTexCoord1iv(GLenum u, const GLint* v) {
  tex_coord(u, v[0], 0, 0, 1);
}
void glMultiTexCoord1sv(GLenum u, const GLshort* v) {
  tex_coord(u, v[0], 0, 0, 1);
}
void glMultiTexCoord2dv(GLenum u, const GLdouble* v) {
  tex_coord(u, v[0], v[1], 0, 1);
}
void glMultiTexCoord2fv(GLenum u, const GLfloat* v) {
  tex_coord(u, v[0], v[1], 0, 1);
}
void glMultiTexCoord2iv(GLenum u, const GLint* v) {
  tex_coord(u, v[0], v[1], 0, 1);
}
void glMultiTexCoord2sv(GLenum u, const GLshort* v) {
  tex_coord(u, v[0], v[1], 0, 1);
}
void glMultiTexCoord3dv(GLenum u, const GLdouble* v) {
  tex_coord(u, v[0], v[1], v[2], 1);
}
void glMultiTexCoord3fv(GLenum u, const GLfloat* v) {
  tex_coord(u, v[0], v[1], v[2], 1);
}
void glMultiTexCoord3iv(GLenum u, const GLint* v) {
  tex_coord(u, v[0], v[1], v[2], 1);
}
void glMultiTexCoord3sv(GLenum u, const GLshort* v) {
  tex_coord(u, v[0], v[1], v[2], 1);
}
void glMultiTexCoord4dv(GLenum u, const GLdouble* v) {
  tex_coord(u, v[0], v[1], v[2], v[3]);
}
void glMultiTexCoord4fv(GLenum u, const GLfloat* v) {
  tex_coord(u, v[0], v[1], v[2], v[3]);
}
void glMultiTexCoord4iv(GLenum u, const GLint* v) {
  tex_coord(u, v[0], v[1], v[2], v[3]);
}
void glMultiTexCoord4sv(GLenum u, const GLshort* v) {
  tex_coord(u, v[0], v[1], v[2], v[3]);
}

void glFogCoordd(GLdouble f) {
  fog_coord(f);
}
void glFogCoordf(GLfloat f) {
  fog_coord(f);
}
void glFogCoorddv(const GLdouble* f) {
  fog_coord(*f);
}
void glFogCoordfv(const GLfloat* f) {
  fog_coord(*f);
}

void glEdgeFlag(GLboolean flag) {
  entry::command(
      "glEdgeFlag",
      [=](Context& c) {
        c.attribute_changes(gl::kEdgeFlag);
        c.current.edge_flag = flag != GL_FALSE;
      },
      entry::kInside);
}
void glEdgeFlagv(const GLboolean* flag) {
  glEdgeFlag(*flag);
}

}  // extern "C"
