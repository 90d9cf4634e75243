// Vertex arrays and buffer objects (GL 1.5 §2.8, §2.9): where each attribute's array lies — in
// client memory, or at an offset into a buffer object bound when the pointer was given — with its
// size, type and stride, and the buffer objects themselves. A draw reads the arrays through a
// VertexSource (vertex_source.hpp) after checking the elements it reads from buffer objects
// against the buffers' sizes, so that a draw past a buffer's end is an error, never a read
// beyond it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>

#include "facet/gl/fixed_vertex.hpp"
#include "facet/gl/limits.hpp"

namespace facet::gl {

struct BufferObject {
  std::vector<std::byte> data;
  GLenum usage = GL_STATIC_DRAW;
  bool mapped = false;
  GLenum access = GL_READ_WRITE;
};

// The names in use and their buffers. A name from glGenBuffers is reserved; its buffer object
// is made at its first glBindBuffer.
class BufferObjects {
 public:
  void generate(GLsizei n, GLuint* names);
  // The buffer of `name`, made now when the name is new or only reserved (glBindBuffer).
  std::shared_ptr<BufferObject> bind(GLuint name);
  std::shared_ptr<BufferObject> find(GLuint name) const;
  bool exists(GLuint name) const;
  void remove(GLuint name) { objects_.erase(name); }

 private:
  std::map<GLuint, std::shared_ptr<BufferObject>> objects_;  // null: reserved, not yet bound
  GLuint next_ = 1;
};

// One attribute's array (the state glVertexPointer and the others set).
struct ArrayPointer {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;             // as given; 0 means tightly packed
  const void* pointer = nullptr;  // client memory, or an offset when `buffer` is set
  GLuint buffer_name = 0;
  std::shared_ptr<BufferObject> buffer;  // the buffer bound when the pointer was given
  // Generic attributes' arrays (glVertexAttribPointer) alone: integers normalized to [0, 1] or
  // [−1, 1]; integers kept integers (glVertexAttribIPointer); one element per `divisor`
  // instances (0: one per vertex).
  bool normalized = false;
  bool integer = false;
  GLuint divisor = 0;

  // The bytes from one element to the next.
  std::size_t step() const noexcept;
};

// GL_CLIENT_VERTEX_ARRAY_BIT's state: every attribute's array, and the buffer bindings.
struct ClientArrays {
  ArrayPointer vertex{false, 4, GL_FLOAT};
  ArrayPointer normal{false, 3, GL_FLOAT};
  ArrayPointer color{false, 4, GL_FLOAT};
  ArrayPointer secondary_color{false, 3, GL_FLOAT};
  ArrayPointer fog_coord{false, 1, GL_FLOAT};
  ArrayPointer edge_flag{false, 1, GL_BOOL};
  ArrayPointer index{false, 1, GL_FLOAT};  // colour indices: kept, unused in RGBA mode
  std::array<ArrayPointer, kMaxTextureUnits> tex_coords{};
  std::array<ArrayPointer, kMaxVertexAttribs> generic{};  // by attribute location
  GLenum client_active_texture = GL_TEXTURE0;
  GLuint array_buffer = 0;
  GLuint element_array_buffer = 0;

  // The texture coordinates' array of the client's active unit (glClientActiveTexture).
  ArrayPointer& active_tex_coords() noexcept {
    return tex_coords[client_active_texture - GL_TEXTURE0];
  }
  const ArrayPointer& active_tex_coords() const noexcept {
    return tex_coords[client_active_texture - GL_TEXTURE0];
  }
};

// Element i of the enabled arrays as a vertex: the attributes whose arrays are disabled keep
// `defaults` (the current values). False when an array in a buffer object would be read past
// the buffer's end (nothing is read then).
bool fetch_vertex(const ClientArrays& arrays, std::size_t i, const FixedVertex& defaults,
                  FixedVertex& out);

// The size in bytes of one value of a GL type (GL_BYTE … GL_DOUBLE), 0 for others.
int type_bytes(GLenum type) noexcept;

}  // namespace facet::gl
