// Uniforms and the program's active variables (GL 2.0 §2.15.3, §6.1.14; GL 3.0's unsigned
// forms): locations, glUniform* into each stage's uniform slots with the type checks GL
// names, glGetUniform*, glGetActiveUniform and glGetActiveAttrib.
#include <algorithm>
#include <bit>
#include <cstring>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

namespace {

using glsl::SamplerKind;
using glsl::Scalar;

// The GL type of a uniform or attribute (GL_FLOAT_VEC3, GL_SAMPLER_2D, ...).
GLenum gl_type(const glsl::Variable& v) {
  switch (v.sampler) {
    case SamplerKind::k1D:
      return GL_SAMPLER_1D;
    case SamplerKind::k2D:
      return GL_SAMPLER_2D;
    case SamplerKind::k3D:
      return GL_SAMPLER_3D;
    case SamplerKind::kCube:
      return GL_SAMPLER_CUBE;
    case SamplerKind::k1DShadow:
      return GL_SAMPLER_1D_SHADOW;
    case SamplerKind::k2DShadow:
      return GL_SAMPLER_2D_SHADOW;
    case SamplerKind::kCubeShadow:
      return GL_SAMPLER_CUBE_SHADOW;
    case SamplerKind::k1DArray:
      return GL_SAMPLER_1D_ARRAY;
    case SamplerKind::k2DArray:
      return GL_SAMPLER_2D_ARRAY;
    case SamplerKind::k1DArrayShadow:
      return GL_SAMPLER_1D_ARRAY_SHADOW;
    case SamplerKind::k2DArrayShadow:
      return GL_SAMPLER_2D_ARRAY_SHADOW;
    case SamplerKind::k2DRect:
      return GL_SAMPLER_2D_RECT;
    case SamplerKind::k2DRectShadow:
      return GL_SAMPLER_2D_RECT_SHADOW;
    case SamplerKind::kBuffer:
      return GL_SAMPLER_BUFFER;
    case SamplerKind::kNone:
      break;
  }
  if (v.columns > 1) {
    static const GLenum kMatrices[3][3] = {{GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4},
                                           {GL_FLOAT_MAT3x2, GL_FLOAT_MAT3, GL_FLOAT_MAT3x4},
                                           {GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3, GL_FLOAT_MAT4}};
    return kMatrices[v.columns - 2][v.rows - 2];
  }
  static const GLenum kVectors[4][4] = {
      {GL_FLOAT, GL_FLOAT_VEC2, GL_FLOAT_VEC3, GL_FLOAT_VEC4},
      {GL_INT, GL_INT_VEC2, GL_INT_VEC3, GL_INT_VEC4},
      {GL_UNSIGNED_INT, GL_UNSIGNED_INT_VEC2, GL_UNSIGNED_INT_VEC3, GL_UNSIGNED_INT_VEC4},
      {GL_BOOL, GL_BOOL_VEC2, GL_BOOL_VEC3, GL_BOOL_VEC4}};
  return kVectors[static_cast<int>(v.scalar)][v.rows - 1];
}

// The program glUniform* sets: the current one, or null after GL_INVALID_OPERATION.
ProgramObject* current_program(Context& c) {
  ProgramObject* p = c.shader_objects.program(c.current_program);
  if (p == nullptr || !p->linked) c.error(GL_INVALID_OPERATION, "no program is in use");
  return p != nullptr && p->linked ? p : nullptr;
}

// glUniform*: `count` elements of `components` values each of type `given` (float, int or
// uint; for matrices columns × rows floats), from location on.
void set_uniform(Context& c, GLint location, int components, Scalar given, GLsizei count,
                 const void* values, int columns = 1, bool transpose = false) {
  if (location == -1) return;  // GL ignores location −1
  ProgramObject* p = current_program(c);
  if (p == nullptr) return;
  if (count < 0) return c.error(GL_INVALID_VALUE, "count is negative");
  int element = 0;
  const glsl::Uniform* u = p->program->uniform_at(location, &element);
  if (u == nullptr) return c.error(GL_INVALID_OPERATION, "not the location of a uniform");
  const glsl::Variable& v = u->variable;
  if (v.columns != columns || v.rows != components)
    return c.error(GL_INVALID_OPERATION, "the uniform's size is not the call's");
  const bool sampler = v.sampler != SamplerKind::kNone;
  if (sampler ? given != Scalar::kInt : (v.scalar != Scalar::kBool && v.scalar != given))
    return c.error(GL_INVALID_OPERATION, "the uniform's type is not the call's");
  if (count > 1 && v.array_size == 0)
    return c.error(GL_INVALID_OPERATION, "count is above 1 for a uniform that is no array");
  const int elements = std::min<int>(count, std::max(v.array_size, 1) - element);
  const int per = v.element_slots();
  std::vector<std::uint32_t> words(static_cast<std::size_t>(elements * per));
  const auto* in = static_cast<const std::uint32_t*>(values);
  for (int e = 0; e < elements; ++e)
    for (int col = 0; col < columns; ++col)
      for (int row = 0; row < components; ++row) {
        const int from = e * per + (transpose ? row * columns + col : col * components + row);
        std::uint32_t w = in[from];
        if (v.scalar == Scalar::kBool)
          w = (given == Scalar::kFloat ? std::bit_cast<float>(w) != 0.0f : w != 0) ? 1u : 0u;
        words[static_cast<std::size_t>(e * per + col * components + row)] = w;
      }
  if (sampler)
    for (std::uint32_t w : words)
      if (static_cast<GLint>(w) < 0 || static_cast<GLint>(w) >= kMaxTextureUnits)
        return c.error(GL_INVALID_VALUE, "a sampler's unit is out of range");
  const auto first = static_cast<std::size_t>(element * per);
  if (u->vertex_slot >= 0)
    std::copy(words.begin(), words.end(),
              p->vertex_uniforms.begin() + u->vertex_slot + static_cast<std::ptrdiff_t>(first));
  if (u->fragment_slot >= 0)
    std::copy(words.begin(), words.end(),
              p->fragment_uniforms.begin() + u->fragment_slot + static_cast<std::ptrdiff_t>(first));
}

template <typename T, int N>
void uniform(const char* name, GLint location, Scalar given, std::array<T, N> values) {
  entry::command(name, [=](Context& c) { set_uniform(c, location, N, given, 1, values.data()); });
}

template <typename T>
void uniform_v(const char* name, GLint location, int components, Scalar given, GLsizei count,
               const T* values, int columns = 1, bool transpose = false) {
  // The values are copied at the call: a display list keeps them.
  std::vector<T> copy;
  if (count > 0 && values != nullptr)
    copy.assign(values, values + static_cast<std::size_t>(count) *
                                     static_cast<std::size_t>(components * columns));
  entry::command(name, [=, copy = std::move(copy)](Context& c) {
    if (count > 0 && copy.empty()) return c.error(GL_INVALID_VALUE, "value is null");
    set_uniform(c, location, components, given, count, copy.data(), columns, transpose);
  });
}

// glGetUniform*: the uniform's values at location, converted to T.
template <typename T>
void get_uniform(const char* name, GLuint program, GLint location, T* params) {
  entry::immediate(name, [=](Context& c) {
    ProgramObject* p = c.shader_objects.program(program);
    if (p == nullptr)
      return c.error(c.shader_objects.exists(program) ? GL_INVALID_OPERATION : GL_INVALID_VALUE,
                     "not the name of a program");
    if (!p->linked) return c.error(GL_INVALID_OPERATION, "the program is not linked");
    int element = 0;
    const glsl::Uniform* u = p->program->uniform_at(location, &element);
    if (u == nullptr) return c.error(GL_INVALID_OPERATION, "not the location of a uniform");
    const std::vector<std::uint32_t>& words =
        u->vertex_slot >= 0 ? p->vertex_uniforms : p->fragment_uniforms;
    const int slot = (u->vertex_slot >= 0 ? u->vertex_slot : u->fragment_slot) +
                     element * u->variable.element_slots();
    for (int k = 0; k < u->variable.element_slots(); ++k) {
      const std::uint32_t w = words[static_cast<std::size_t>(slot + k)];
      switch (u->variable.scalar) {
        case Scalar::kFloat:
          params[k] = static_cast<T>(std::bit_cast<float>(w));
          break;
        case Scalar::kInt:
          params[k] = static_cast<T>(static_cast<std::int32_t>(w));
          break;
        default:
          params[k] = static_cast<T>(w);
          break;
      }
    }
  });
}

// glGetActiveUniform and glGetActiveAttrib: variable `index`'s name, size and type.
void describe(Context& c, const glsl::Variable& v, GLsizei buf_size, GLsizei* length, GLint* size,
              GLenum* type, GLchar* name) {
  if (buf_size < 0) return c.error(GL_INVALID_VALUE, "bufSize is negative");
  // An array is named by its first element, as GL 3.0 has it.
  const std::string n = v.array_size > 0 ? v.name + "[0]" : v.name;
  GLsizei written = 0;
  if (buf_size > 0 && name != nullptr) {
    written = static_cast<GLsizei>(
        std::min<std::size_t>(n.size(), static_cast<std::size_t>(buf_size - 1)));
    std::memcpy(name, n.data(), static_cast<std::size_t>(written));
    name[written] = '\0';
  }
  if (length != nullptr) *length = written;
  if (size != nullptr) *size = std::max(v.array_size, 1);
  if (type != nullptr) *type = gl_type(v);
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
using facet::glsl::Scalar;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

GLint glGetUniformLocation(GLuint program, const GLchar* name) {
  return entry::query<GLint>("glGetUniformLocation", -1, [=](Context& c) -> GLint {
    gl::ProgramObject* p = c.shader_objects.program(program);
    if (p == nullptr) {
      c.error(c.shader_objects.exists(program) ? GL_INVALID_OPERATION : GL_INVALID_VALUE,
              "not the name of a program");
      return -1;
    }
    if (!p->linked) {
      c.error(GL_INVALID_OPERATION, "the program is not linked");
      return -1;
    }
    return name != nullptr ? p->program->uniform_location(name) : -1;
  });
}

void glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length, GLint* size,
                        GLenum* type, GLchar* name) {
  entry::immediate("glGetActiveUniform", [=](Context& c) {
    gl::ProgramObject* p = c.shader_objects.program(program);
    if (p == nullptr) return c.error(GL_INVALID_VALUE, "not the name of a program");
    const auto& list = p->linked ? p->program->uniforms() : std::vector<facet::glsl::Uniform>{};
    if (index >= list.size())
      return c.error(GL_INVALID_VALUE, "index is not below GL_ACTIVE_UNIFORMS");
    gl::describe(c, list[index].variable, bufSize, length, size, type, name);
  });
}

void glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length, GLint* size,
                       GLenum* type, GLchar* name) {
  entry::immediate("glGetActiveAttrib", [=](Context& c) {
    gl::ProgramObject* p = c.shader_objects.program(program);
    if (p == nullptr) return c.error(GL_INVALID_VALUE, "not the name of a program");
    const auto& list = p->linked ? p->program->attributes() : std::vector<facet::glsl::Attribute>{};
    if (index >= list.size())
      return c.error(GL_INVALID_VALUE, "index is not below GL_ACTIVE_ATTRIBUTES");
    gl::describe(c, list[index].variable, bufSize, length, size, type, name);
  });
}

void glGetUniformfv(GLuint program, GLint location, GLfloat* params) {
  gl::get_uniform("glGetUniformfv", program, location, params);
}
void glGetUniformiv(GLuint program, GLint location, GLint* params) {
  gl::get_uniform("glGetUniformiv", program, location, params);
}
void glGetUniformuiv(GLuint program, GLint location, GLuint* params) {
  gl::get_uniform("glGetUniformuiv", program, location, params);
}

// clang-format off
void glUniform1f(GLint l, GLfloat x) { gl::uniform<GLfloat, 1>("glUniform1f", l, Scalar::kFloat, {x}); }
void glUniform2f(GLint l, GLfloat x, GLfloat y) { gl::uniform<GLfloat, 2>("glUniform2f", l, Scalar::kFloat, {x, y}); }
void glUniform3f(GLint l, GLfloat x, GLfloat y, GLfloat z) { gl::uniform<GLfloat, 3>("glUniform3f", l, Scalar::kFloat, {x, y, z}); }
void glUniform4f(GLint l, GLfloat x, GLfloat y, GLfloat z, GLfloat w) { gl::uniform<GLfloat, 4>("glUniform4f", l, Scalar::kFloat, {x, y, z, w}); }
void glUniform1i(GLint l, GLint x) { gl::uniform<GLint, 1>("glUniform1i", l, Scalar::kInt, {x}); }
void glUniform2i(GLint l, GLint x, GLint y) { gl::uniform<GLint, 2>("glUniform2i", l, Scalar::kInt, {x, y}); }
void glUniform3i(GLint l, GLint x, GLint y, GLint z) { gl::uniform<GLint, 3>("glUniform3i", l, Scalar::kInt, {x, y, z}); }
void glUniform4i(GLint l, GLint x, GLint y, GLint z, GLint w) { gl::uniform<GLint, 4>("glUniform4i", l, Scalar::kInt, {x, y, z, w}); }
void glUniform1ui(GLint l, GLuint x) { gl::uniform<GLuint, 1>("glUniform1ui", l, Scalar::kUint, {x}); }
void glUniform2ui(GLint l, GLuint x, GLuint y) { gl::uniform<GLuint, 2>("glUniform2ui", l, Scalar::kUint, {x, y}); }
void glUniform3ui(GLint l, GLuint x, GLuint y, GLuint z) { gl::uniform<GLuint, 3>("glUniform3ui", l, Scalar::kUint, {x, y, z}); }
void glUniform4ui(GLint l, GLuint x, GLuint y, GLuint z, GLuint w) { gl::uniform<GLuint, 4>("glUniform4ui", l, Scalar::kUint, {x, y, z, w}); }
void glUniform1fv(GLint l, GLsizei n, const GLfloat* v) { gl::uniform_v("glUniform1fv", l, 1, Scalar::kFloat, n, v); }
void glUniform2fv(GLint l, GLsizei n, const GLfloat* v) { gl::uniform_v("glUniform2fv", l, 2, Scalar::kFloat, n, v); }
void glUniform3fv(GLint l, GLsizei n, const GLfloat* v) { gl::uniform_v("glUniform3fv", l, 3, Scalar::kFloat, n, v); }
void glUniform4fv(GLint l, GLsizei n, const GLfloat* v) { gl::uniform_v("glUniform4fv", l, 4, Scalar::kFloat, n, v); }
void glUniform1iv(GLint l, GLsizei n, const GLint* v) { gl::uniform_v("glUniform1iv", l, 1, Scalar::kInt, n, v); }
void glUniform2iv(GLint l, GLsizei n, const GLint* v) { gl::uniform_v("glUniform2iv", l, 2, Scalar::kInt, n, v); }
void glUniform3iv(GLint l, GLsizei n, const GLint* v) { gl::uniform_v("glUniform3iv", l, 3, Scalar::kInt, n, v); }
void glUniform4iv(GLint l, GLsizei n, const GLint* v) { gl::uniform_v("glUniform4iv", l, 4, Scalar::kInt, n, v); }
void glUniform1uiv(GLint l, GLsizei n, const GLuint* v) { gl::uniform_v("glUniform1uiv", l, 1, Scalar::kUint, n, v); }
void glUniform2uiv(GLint l, GLsizei n, const GLuint* v) { gl::uniform_v("glUniform2uiv", l, 2, Scalar::kUint, n, v); }
void glUniform3uiv(GLint l, GLsizei n, const GLuint* v) { gl::uniform_v("glUniform3uiv", l, 3, Scalar::kUint, n, v); }
void glUniform4uiv(GLint l, GLsizei n, const GLuint* v) { gl::uniform_v("glUniform4uiv", l, 4, Scalar::kUint, n, v); }
void glUniformMatrix2fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix2fv", l, 2, Scalar::kFloat, n, v, 2, t); }
void glUniformMatrix3fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix3fv", l, 3, Scalar::kFloat, n, v, 3, t); }
void glUniformMatrix4fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix4fv", l, 4, Scalar::kFloat, n, v, 4, t); }
void glUniformMatrix2x3fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix2x3fv", l, 3, Scalar::kFloat, n, v, 2, t); }
void glUniformMatrix3x2fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix3x2fv", l, 2, Scalar::kFloat, n, v, 3, t); }
void glUniformMatrix2x4fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix2x4fv", l, 4, Scalar::kFloat, n, v, 2, t); }
void glUniformMatrix4x2fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix4x2fv", l, 2, Scalar::kFloat, n, v, 4, t); }
void glUniformMatrix3x4fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix3x4fv", l, 4, Scalar::kFloat, n, v, 3, t); }
void glUniformMatrix4x3fv(GLint l, GLsizei n, GLboolean t, const GLfloat* v) { gl::uniform_v("glUniformMatrix4x3fv", l, 3, Scalar::kFloat, n, v, 4, t); }
// clang-format on

}  // extern "C"
