// Selection (GL 1.5 §5.2): the render mode, the name stack and the hit records that picking
// reads. In GL_SELECT mode a draw rasterizes nothing: each primitive that survives clipping
// marks a hit and widens the hit's depth range to its clipped vertices' window depths, and the
// hit is written to the program's buffer — the names on the stack with the depth range — when
// the name stack changes or the mode is left.
#pragma once

#include <cstddef>
#include <vector>

#include <GL/gl.h>

namespace facet::gl {

class Selection {
 public:
  // glSelectBuffer: where hit records go (the program's memory).
  void set_buffer(GLuint* buffer, GLsizei size) noexcept {
    buffer_ = buffer;
    size_ = static_cast<std::size_t>(size);
  }
  bool has_buffer() const noexcept { return buffer_ != nullptr; }
  std::size_t buffer_size() const noexcept { return size_; }

  // Entering GL_SELECT: an empty buffer, no hit, an empty name stack.
  void begin() noexcept;
  // Leaving it: the last hit written; the number of hit records, or −1 when they overflowed
  // the buffer.
  GLint end();

  // A primitive (or raster position) inside the view volume at window depth z in [0, 1].
  void hit(float z) noexcept;
  // glInitNames, glLoadName, glPushName, glPopName; each writes the pending hit first. Push
  // and pop return false for a full or empty stack (the caller raises the error).
  void init_names();
  void load_name(GLuint name);
  bool push_name(GLuint name, std::size_t max_depth);
  bool pop_name();
  std::size_t depth() const noexcept { return names_.size(); }

 private:
  void write_hit();
  void write(GLuint value) noexcept;

  GLuint* buffer_ = nullptr;
  std::size_t size_ = 0, count_ = 0;
  GLint hits_ = 0;
  bool hit_ = false, overflow_ = false;
  float min_z_ = 1, max_z_ = 0;
  std::vector<GLuint> names_;
};

}  // namespace facet::gl
