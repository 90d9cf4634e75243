// Buffer objects (GL 1.5 §2.9): names, binding, storage and its updates, mapping, queries. A
// vertex array given while a buffer is bound keeps that buffer (vertex_arrays.cpp), so deleting
// the name leaves the array's data alive, as the spec says.
#include <cstring>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "facet/gl/vertex_arrays.hpp"

namespace facet::gl {

void BufferObjects::generate(GLsizei n, GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    while (objects_.count(next_) != 0 || next_ == 0) ++next_;
    objects_.emplace(next_, nullptr);
    names[i] = next_++;
  }
}

std::shared_ptr<BufferObject> BufferObjects::bind(GLuint name) {
  auto& object = objects_[name];
  if (object == nullptr) object = std::make_shared<BufferObject>();
  return object;
}

std::shared_ptr<BufferObject> BufferObjects::find(GLuint name) const {
  const auto it = objects_.find(name);
  return it == objects_.end() ? nullptr : it->second;
}

bool BufferObjects::exists(GLuint name) const {
  const auto it = objects_.find(name);
  return it != objects_.end() && it->second != nullptr;
}

namespace {

// The binding a target names, or null for a target Facet's GL does not have.
GLuint* binding(Context& c, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER:
      return &c.arrays.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER:
      return &c.arrays.element_array_buffer;
    default:
      return nullptr;
  }
}

// The buffer bound to `target`, or null after recording the error the spec names.
std::shared_ptr<BufferObject> bound(Context& c, GLenum target) {
  GLuint* b = binding(c, target);
  if (b == nullptr) {
    c.invalid_enum("target", target);
    return nullptr;
  }
  if (*b == 0) {
    c.error(GL_INVALID_OPERATION, "no buffer is bound to the target");
    return nullptr;
  }
  return c.buffers.find(*b);
}

bool usage_ok(GLenum usage) {
  switch (usage) {
    case GL_STREAM_DRAW:
    case GL_STREAM_READ:
    case GL_STREAM_COPY:
    case GL_STATIC_DRAW:
    case GL_STATIC_READ:
    case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW:
    case GL_DYNAMIC_READ:
    case GL_DYNAMIC_COPY:
      return true;
    default:
      return false;
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::BufferObject;
using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glGenBuffers(GLsizei n, GLuint* buffers) {
  entry::immediate("glGenBuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    c.buffers.generate(n, buffers);
  });
}

void glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  entry::immediate("glDeleteBuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = buffers[i];
      if (name == 0) continue;
      // A deleted buffer is unbound; arrays that were given it keep its data.
      if (c.arrays.array_buffer == name) c.arrays.array_buffer = 0;
      if (c.arrays.element_array_buffer == name) c.arrays.element_array_buffer = 0;
      c.buffers.remove(name);
    }
  });
}

GLboolean glIsBuffer(GLuint buffer) {
  return entry::query<GLboolean>("glIsBuffer", GL_FALSE, [=](Context& c) -> GLboolean {
    return c.buffers.exists(buffer) ? GL_TRUE : GL_FALSE;
  });
}

void glBindBuffer(GLenum target, GLuint buffer) {
  entry::immediate("glBindBuffer", [=](Context& c) {
    GLuint* b = gl::binding(c, target);
    if (b == nullptr) return c.invalid_enum("target", target);
    if (buffer != 0) c.buffers.bind(buffer);
    *b = buffer;
  });
}

void glBufferData(GLenum target, GLsizeiptr size, const GLvoid* data, GLenum usage) {
  entry::immediate("glBufferData", [=](Context& c) {
    if (size < 0) return c.error(GL_INVALID_VALUE, "size is negative");
    if (!gl::usage_ok(usage)) return c.invalid_enum("usage", usage);
    const auto b = gl::bound(c, target);
    if (b == nullptr) return;
    b->data.assign(static_cast<std::size_t>(size), std::byte{0});
    if (data != nullptr && size > 0)
      std::memcpy(b->data.data(), data, static_cast<std::size_t>(size));
    b->usage = usage;
    b->mapped = false;
  });
}

void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid* data) {
  entry::immediate("glBufferSubData", [=](Context& c) {
    const auto b = gl::bound(c, target);
    if (b == nullptr) return;
    if (offset < 0 || size < 0 || static_cast<std::size_t>(offset + size) > b->data.size())
      return c.error(GL_INVALID_VALUE, "the range lies outside the buffer");
    if (b->mapped) return c.error(GL_INVALID_OPERATION, "the buffer is mapped");
    if (size > 0) std::memcpy(b->data.data() + offset, data, static_cast<std::size_t>(size));
  });
}

void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid* data) {
  entry::immediate("glGetBufferSubData", [=](Context& c) {
    const auto b = gl::bound(c, target);
    if (b == nullptr) return;
    if (offset < 0 || size < 0 || static_cast<std::size_t>(offset + size) > b->data.size())
      return c.error(GL_INVALID_VALUE, "the range lies outside the buffer");
    if (b->mapped) return c.error(GL_INVALID_OPERATION, "the buffer is mapped");
    if (size > 0) std::memcpy(data, b->data.data() + offset, static_cast<std::size_t>(size));
  });
}

GLvoid* glMapBuffer(GLenum target, GLenum access) {
  return entry::query<GLvoid*>("glMapBuffer", nullptr, [=](Context& c) -> GLvoid* {
    if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
      c.invalid_enum("access", access);
      return nullptr;
    }
    const auto b = gl::bound(c, target);
    if (b == nullptr) return nullptr;
    if (b->mapped) {
      c.error(GL_INVALID_OPERATION, "the buffer is mapped already");
      return nullptr;
    }
    b->mapped = true;
    b->access = access;
    return b->data.data();
  });
}

GLboolean glUnmapBuffer(GLenum target) {
  return entry::query<GLboolean>("glUnmapBuffer", GL_FALSE, [=](Context& c) -> GLboolean {
    const auto b = gl::bound(c, target);
    if (b == nullptr) return GL_FALSE;
    if (!b->mapped) {
      c.error(GL_INVALID_OPERATION, "the buffer is not mapped");
      return GL_FALSE;
    }
    b->mapped = false;
    return GL_TRUE;
  });
}

void glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetBufferParameteriv", [=](Context& c) {
    const auto b = gl::bound(c, target);
    if (b == nullptr) return;
    switch (pname) {
      case GL_BUFFER_SIZE:
        *params = static_cast<GLint>(b->data.size());
        return;
      case GL_BUFFER_USAGE:
        *params = static_cast<GLint>(b->usage);
        return;
      case GL_BUFFER_ACCESS:
        *params = static_cast<GLint>(b->access);
        return;
      case GL_BUFFER_MAPPED:
        *params = b->mapped ? GL_TRUE : GL_FALSE;
        return;
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

void glGetBufferPointerv(GLenum target, GLenum pname, GLvoid** params) {
  entry::immediate("glGetBufferPointerv", [=](Context& c) {
    if (pname != GL_BUFFER_MAP_POINTER) return c.invalid_enum("pname", pname);
    const auto b = gl::bound(c, target);
    if (b == nullptr) return;
    *params = b->mapped ? b->data.data() : nullptr;
  });
}

}  // extern "C"
