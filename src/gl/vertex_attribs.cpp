// Generic vertex attributes (GL 2.0 §2.7–2.8, GL 3.0's integer ones, GL 3.3's divisors) and
// vertex array objects (GL 3.0 §2.10): the arrays a GLSL program's inputs read, their current
// values where an array is off, and the objects that hold a set of arrays. The bound object's
// arrays are Context::arrays; binding another stores them with their object and loads its.
#include <algorithm>
#include <bit>
#include <cstring>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

namespace {

bool index_ok(Context& c, GLuint index) {
  if (index < static_cast<GLuint>(kMaxVertexAttribs)) return true;
  c.error(GL_INVALID_VALUE, "index is not below GL_MAX_VERTEX_ATTRIBS");
  return false;
}

bool float_type(GLenum t) {
  switch (t) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
    case GL_DOUBLE:
      return true;
    default:
      return false;
  }
}

bool integer_type(GLenum t) {
  return float_type(t) && t != GL_FLOAT && t != GL_DOUBLE;
}

void attrib_pointer(const char* name, GLuint index, GLint size, GLenum type, bool normalized,
                    bool integer, GLsizei stride, const void* pointer) {
  entry::immediate(name, [=](Context& c) {
    if (!index_ok(c, index)) return;
    if (size < 1 || size > 4) return c.error(GL_INVALID_VALUE, "size is not 1, 2, 3 or 4");
    if (!(integer ? integer_type(type) : float_type(type))) return c.invalid_enum("type", type);
    if (stride < 0) return c.error(GL_INVALID_VALUE, "stride is negative");
    ArrayPointer& a = c.arrays.generic[index];
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = pointer;
    a.normalized = normalized;
    a.integer = integer;
    a.buffer_name = c.arrays.array_buffer;
    a.buffer = a.buffer_name != 0 ? c.buffers.find(a.buffer_name) : nullptr;
  });
}

// glVertexAttrib*: the current value of attribute index (compiled into display lists, and
// allowed between glBegin and glEnd, as the other current attributes are).
void attrib(const char* name, GLuint index, std::array<std::uint32_t, 4> value) {
  entry::command(
      name,
      [=](Context& c) {
        if (index_ok(c, index)) c.generic_attribs[index] = value;
      },
      entry::kInside);
}

std::array<std::uint32_t, 4> floats(float x, float y = 0, float z = 0, float w = 1) {
  return {std::bit_cast<std::uint32_t>(x), std::bit_cast<std::uint32_t>(y),
          std::bit_cast<std::uint32_t>(z), std::bit_cast<std::uint32_t>(w)};
}

std::array<std::uint32_t, 4> ints(std::int64_t x, std::int64_t y = 0, std::int64_t z = 0,
                                  std::int64_t w = 1) {
  return {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
          static_cast<std::uint32_t>(z), static_cast<std::uint32_t>(w)};
}

template <typename T>
std::array<std::uint32_t, 4> floats_of(const T* v, int n, float scale = 1) {
  float f[4] = {0, 0, 0, 1};
  for (int k = 0; k < n; ++k) f[k] = static_cast<float>(v[k]) * scale;
  return floats(f[0], f[1], f[2], f[3]);
}

// glVertexAttrib4N*: normalized integers, by GL 2.0's table 2.9.
template <typename T>
std::array<std::uint32_t, 4> normalized_of(const T* v) {
  float f[4];
  for (int k = 0; k < 4; ++k) {
    const double x = static_cast<double>(v[k]);
    constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
    f[k] = static_cast<float>(std::is_signed_v<T> ? (2 * x + 1) / (2 * kMax + 1) : x / kMax);
  }
  return floats(f[0], f[1], f[2], f[3]);
}

// GL_VERTEX_ATTRIB_ARRAY_*'s state of attribute index as integers.
std::optional<GLint> array_state(const ArrayPointer& a, GLenum pname) {
  switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED:
      return a.enabled ? GL_TRUE : GL_FALSE;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE:
      return a.size;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE:
      return a.stride;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE:
      return static_cast<GLint>(a.type);
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED:
      return a.normalized ? GL_TRUE : GL_FALSE;
    case GL_VERTEX_ATTRIB_ARRAY_INTEGER:
      return a.integer ? GL_TRUE : GL_FALSE;
    case GL_VERTEX_ATTRIB_ARRAY_DIVISOR:
      return static_cast<GLint>(a.divisor);
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING:
      return static_cast<GLint>(a.buffer_name);
    default:
      return std::nullopt;
  }
}

template <typename T>
void get_attrib(const char* name, GLuint index, GLenum pname, T* params) {
  entry::immediate(name, [=](Context& c) {
    if (!index_ok(c, index)) return;
    if (pname == GL_CURRENT_VERTEX_ATTRIB) {
      const auto& v = c.generic_attribs[index];
      for (int k = 0; k < 4; ++k) {
        if constexpr (std::is_same_v<T, GLfloat> || std::is_same_v<T, GLdouble>)
          params[k] = static_cast<T>(std::bit_cast<float>(v[static_cast<std::size_t>(k)]));
        else
          params[k] = static_cast<T>(static_cast<std::int32_t>(v[static_cast<std::size_t>(k)]));
      }
      return;
    }
    const auto s = array_state(c.arrays.generic[index], pname);
    if (!s) return c.invalid_enum("pname", pname);
    *params = static_cast<T>(*s);
  });
}

void bind_vertex_array(Context& c, GLuint name) {
  if (name == c.vertex_array_binding) return;
  // GL_ARRAY_BUFFER's binding and the client's active unit are the context's, not an object's.
  const GLuint array_buffer = c.arrays.array_buffer;
  const GLenum active = c.arrays.client_active_texture;
  c.vertex_array_objects[c.vertex_array_binding] = c.arrays;
  c.arrays = c.vertex_array_objects[name];
  c.arrays.array_buffer = array_buffer;
  c.arrays.client_active_texture = active;
  c.vertex_array_binding = name;
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized,
                           GLsizei stride, const void* pointer) {
  gl::attrib_pointer("glVertexAttribPointer", index, size, type, normalized != GL_FALSE, false,
                     stride, pointer);
}

void glVertexAttribIPointer(GLuint index, GLint size, GLenum type, GLsizei stride,
                            const void* pointer) {
  gl::attrib_pointer("glVertexAttribIPointer", index, size, type, false, true, stride, pointer);
}

void glEnableVertexAttribArray(GLuint index) {
  entry::immediate("glEnableVertexAttribArray", [=](Context& c) {
    if (gl::index_ok(c, index)) c.arrays.generic[index].enabled = true;
  });
}

void glDisableVertexAttribArray(GLuint index) {
  entry::immediate("glDisableVertexAttribArray", [=](Context& c) {
    if (gl::index_ok(c, index)) c.arrays.generic[index].enabled = false;
  });
}

void glVertexAttribDivisor(GLuint index, GLuint divisor) {
  entry::immediate("glVertexAttribDivisor", [=](Context& c) {
    if (gl::index_ok(c, index)) c.arrays.generic[index].divisor = divisor;
  });
}

void glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat* params) {
  gl::get_attrib("glGetVertexAttribfv", index, pname, params);
}
void glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble* params) {
  gl::get_attrib("glGetVertexAttribdv", index, pname, params);
}
void glGetVertexAttribiv(GLuint index, GLenum pname, GLint* params) {
  gl::get_attrib("glGetVertexAttribiv", index, pname, params);
}

void glGetVertexAttribPointerv(GLuint index, GLenum pname, void** pointer) {
  entry::immediate("glGetVertexAttribPointerv", [=](Context& c) {
    if (!gl::index_ok(c, index)) return;
    if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) return c.invalid_enum("pname", pname);
    *pointer = const_cast<void*>(c.arrays.generic[index].pointer);
  });
}

// clang-format off
void glVertexAttrib1f(GLuint i, GLfloat x) { gl::attrib("glVertexAttrib1f", i, gl::floats(x)); }
void glVertexAttrib2f(GLuint i, GLfloat x, GLfloat y) { gl::attrib("glVertexAttrib2f", i, gl::floats(x, y)); }
void glVertexAttrib3f(GLuint i, GLfloat x, GLfloat y, GLfloat z) { gl::attrib("glVertexAttrib3f", i, gl::floats(x, y, z)); }
void glVertexAttrib4f(GLuint i, GLfloat x, GLfloat y, GLfloat z, GLfloat w) { gl::attrib("glVertexAttrib4f", i, gl::floats(x, y, z, w)); }
void glVertexAttrib1fv(GLuint i, const GLfloat* v) { gl::attrib("glVertexAttrib1fv", i, gl::floats_of(v, 1)); }
void glVertexAttrib2fv(GLuint i, const GLfloat* v) { gl::attrib("glVertexAttrib2fv", i, gl::floats_of(v, 2)); }
void glVertexAttrib3fv(GLuint i, const GLfloat* v) { gl::attrib("glVertexAttrib3fv", i, gl::floats_of(v, 3)); }
void glVertexAttrib4fv(GLuint i, const GLfloat* v) { gl::attrib("glVertexAttrib4fv", i, gl::floats_of(v, 4)); }
void glVertexAttrib1d(GLuint i, GLdouble x) { gl::attrib("glVertexAttrib1d", i, gl::floats(static_cast<float>(x))); }
void glVertexAttrib2d(GLuint i, GLdouble x, GLdouble y) { gl::attrib("glVertexAttrib2d", i, gl::floats(static_cast<float>(x), static_cast<float>(y))); }
void glVertexAttrib3d(GLuint i, GLdouble x, GLdouble y, GLdouble z) { gl::attrib("glVertexAttrib3d", i, gl::floats(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z))); }
void glVertexAttrib4d(GLuint i, GLdouble x, GLdouble y, GLdouble z, GLdouble w) { gl::attrib("glVertexAttrib4d", i, gl::floats(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w))); }
void glVertexAttrib1dv(GLuint i, const GLdouble* v) { gl::attrib("glVertexAttrib1dv", i, gl::floats_of(v, 1)); }
void glVertexAttrib2dv(GLuint i, const GLdouble* v) { gl::attrib("glVertexAttrib2dv", i, gl::floats_of(v, 2)); }
void glVertexAttrib3dv(GLuint i, const GLdouble* v) { gl::attrib("glVertexAttrib3dv", i, gl::floats_of(v, 3)); }
void glVertexAttrib4dv(GLuint i, const GLdouble* v) { gl::attrib("glVertexAttrib4dv", i, gl::floats_of(v, 4)); }
void glVertexAttrib1s(GLuint i, GLshort x) { gl::attrib("glVertexAttrib1s", i, gl::floats(x)); }
void glVertexAttrib2s(GLuint i, GLshort x, GLshort y) { gl::attrib("glVertexAttrib2s", i, gl::floats(x, y)); }
void glVertexAttrib3s(GLuint i, GLshort x, GLshort y, GLshort z) { gl::attrib("glVertexAttrib3s", i, gl::floats(x, y, z)); }
void glVertexAttrib4s(GLuint i, GLshort x, GLshort y, GLshort z, GLshort w) { gl::attrib("glVertexAttrib4s", i, gl::floats(x, y, z, w)); }
void glVertexAttrib1sv(GLuint i, const GLshort* v) { gl::attrib("glVertexAttrib1sv", i, gl::floats_of(v, 1)); }
void glVertexAttrib2sv(GLuint i, const GLshort* v) { gl::attrib("glVertexAttrib2sv", i, gl::floats_of(v, 2)); }
void glVertexAttrib3sv(GLuint i, const GLshort* v) { gl::attrib("glVertexAttrib3sv", i, gl::floats_of(v, 3)); }
void glVertexAttrib4sv(GLuint i, const GLshort* v) { gl::attrib("glVertexAttrib4sv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4bv(GLuint i, const GLbyte* v) { gl::attrib("glVertexAttrib4bv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4iv(GLuint i, const GLint* v) { gl::attrib("glVertexAttrib4iv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4ubv(GLuint i, const GLubyte* v) { gl::attrib("glVertexAttrib4ubv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4usv(GLuint i, const GLushort* v) { gl::attrib("glVertexAttrib4usv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4uiv(GLuint i, const GLuint* v) { gl::attrib("glVertexAttrib4uiv", i, gl::floats_of(v, 4)); }
void glVertexAttrib4Nbv(GLuint i, const GLbyte* v) { gl::attrib("glVertexAttrib4Nbv", i, gl::normalized_of(v)); }
void glVertexAttrib4Nsv(GLuint i, const GLshort* v) { gl::attrib("glVertexAttrib4Nsv", i, gl::normalized_of(v)); }
void glVertexAttrib4Niv(GLuint i, const GLint* v) { gl::attrib("glVertexAttrib4Niv", i, gl::normalized_of(v)); }
void glVertexAttrib4Nubv(GLuint i, const GLubyte* v) { gl::attrib("glVertexAttrib4Nubv", i, gl::normalized_of(v)); }
void glVertexAttrib4Nusv(GLuint i, const GLushort* v) { gl::attrib("glVertexAttrib4Nusv", i, gl::normalized_of(v)); }
void glVertexAttrib4Nuiv(GLuint i, const GLuint* v) { gl::attrib("glVertexAttrib4Nuiv", i, gl::normalized_of(v)); }
void glVertexAttrib4Nub(GLuint i, GLubyte x, GLubyte y, GLubyte z, GLubyte w) { const GLubyte v[4] = {x, y, z, w}; gl::attrib("glVertexAttrib4Nub", i, gl::normalized_of(v)); }
void glVertexAttribI1i(GLuint i, GLint x) { gl::attrib("glVertexAttribI1i", i, gl::ints(x, 0, 0, 1)); }
void glVertexAttribI2i(GLuint i, GLint x, GLint y) { gl::attrib("glVertexAttribI2i", i, gl::ints(x, y, 0, 1)); }
void glVertexAttribI3i(GLuint i, GLint x, GLint y, GLint z) { gl::attrib("glVertexAttribI3i", i, gl::ints(x, y, z, 1)); }
void glVertexAttribI4i(GLuint i, GLint x, GLint y, GLint z, GLint w) { gl::attrib("glVertexAttribI4i", i, gl::ints(x, y, z, w)); }
void glVertexAttribI1ui(GLuint i, GLuint x) { gl::attrib("glVertexAttribI1ui", i, gl::ints(x, 0, 0, 1)); }
void glVertexAttribI2ui(GLuint i, GLuint x, GLuint y) { gl::attrib("glVertexAttribI2ui", i, gl::ints(x, y, 0, 1)); }
void glVertexAttribI3ui(GLuint i, GLuint x, GLuint y, GLuint z) { gl::attrib("glVertexAttribI3ui", i, gl::ints(x, y, z, 1)); }
void glVertexAttribI4ui(GLuint i, GLuint x, GLuint y, GLuint z, GLuint w) { gl::attrib("glVertexAttribI4ui", i, gl::ints(x, y, z, w)); }
void glVertexAttribI4iv(GLuint i, const GLint* v) { gl::attrib("glVertexAttribI4iv", i, gl::ints(v[0], v[1], v[2], v[3])); }
void glVertexAttribI4uiv(GLuint i, const GLuint* v) { gl::attrib("glVertexAttribI4uiv", i, gl::ints(v[0], v[1], v[2], v[3])); }
// clang-format on

void glGenVertexArrays(GLsizei n, GLuint* arrays) {
  entry::immediate("glGenVertexArrays", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    auto& used = c.vertex_array_names;
    GLuint next = 1;
    for (GLsizei i = 0; i < n; ++i) {
      while (used.count(next) != 0) ++next;
      used[next] = false;
      arrays[i] = next;
    }
  });
}

void glDeleteVertexArrays(GLsizei n, const GLuint* arrays) {
  entry::immediate("glDeleteVertexArrays", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    auto& used = c.vertex_array_names;
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = arrays[i];
      if (name == 0 || used.count(name) == 0) continue;
      if (c.vertex_array_binding == name)
        gl::bind_vertex_array(c, 0);  // deleting the bound one binds 0
      used.erase(name);
      c.vertex_array_objects.erase(name);
    }
  });
}

void glBindVertexArray(GLuint array) {
  entry::immediate("glBindVertexArray", [=](Context& c) {
    auto& used = c.vertex_array_names;
    if (array != 0 && used.count(array) == 0)
      return c.error(GL_INVALID_OPERATION, "not a name glGenVertexArrays gave");
    if (array != 0) used[array] = true;
    gl::bind_vertex_array(c, array);
  });
}

GLboolean glIsVertexArray(GLuint array) {
  return entry::query<GLboolean>("glIsVertexArray", GL_FALSE, [=](Context& c) -> GLboolean {
    const auto& used = c.vertex_array_names;
    const auto it = used.find(array);
    return array != 0 && it != used.end() && it->second ? GL_TRUE : GL_FALSE;
  });
}

}  // extern "C"
