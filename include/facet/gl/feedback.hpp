// Feedback (GL 1.5 §5.3): in GL_FEEDBACK mode a draw rasterizes nothing; each primitive that
// survives clipping (and culling) is written to the program's buffer as a token and its
// vertices — window coordinates, and as the buffer's type asks, the colour and the texture
// coordinates — as are glPassThrough's markers and the raster positions of bitmaps and images.
#pragma once

#include <cstddef>

#include <GL/gl.h>
#include <glm/vec4.hpp>

namespace facet::gl {

// One vertex as feedback writes it.
struct FeedbackVertex {
  glm::vec4 window{0};  // x, y, z in window coordinates, w the clip w
  glm::vec4 color{1};
  glm::vec4 tex_coord{0, 0, 0, 1};
};

class Feedback {
 public:
  void set_buffer(GLfloat* buffer, GLsizei size, GLenum type) noexcept {
    buffer_ = buffer;
    size_ = static_cast<std::size_t>(size);
    type_ = type;
  }
  bool has_buffer() const noexcept { return buffer_ != nullptr; }
  std::size_t buffer_size() const noexcept { return size_; }
  GLenum type() const noexcept { return type_; }

  // Entering GL_FEEDBACK: an empty buffer. Leaving it: the number of values written, or −1
  // when they overflowed the buffer.
  void begin() noexcept {
    count_ = 0;
    overflow_ = false;
  }
  GLint end() noexcept {
    const GLint result = overflow_ ? -1 : static_cast<GLint>(count_);
    begin();
    return result;
  }

  void token(GLenum t) noexcept { write(static_cast<GLfloat>(t)); }
  void value(GLfloat v) noexcept { write(v); }
  // A vertex's values for the buffer's type (GL 1.5 table 5.2).
  void vertex(const FeedbackVertex& v) noexcept;

 private:
  void write(GLfloat v) noexcept {
    if (count_ < size_)
      buffer_[count_] = v;
    else
      overflow_ = true;
    ++count_;
  }

  GLfloat* buffer_ = nullptr;
  std::size_t size_ = 0, count_ = 0;
  GLenum type_ = GL_2D;
  bool overflow_ = false;
};

}  // namespace facet::gl
