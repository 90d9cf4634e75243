// An OSMesa context current on the calling thread, drawing into memory the test reads: the
// surface of the GL tests that run Facet's GL in their own process.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace facet::testing {

// An OSMesa context current on this thread for the test's life, drawing into `pixels`.
class Surface {
 public:
  Surface(int width, int height, GLenum format = OSMESA_RGBA, GLenum type = GL_UNSIGNED_BYTE,
          GLint depth = 24, GLint stencil = 8)
      : width_(width), height_(height) {
    context_ = OSMesaCreateContextExt(format, depth, stencil, 0, nullptr);
    const std::size_t bytes = type == GL_FLOAT ? 16 : 4;
    pixels.resize(static_cast<std::size_t>(width) * height * bytes);
    made_current = OSMesaMakeCurrent(context_, pixels.data(), type, width, height) == GL_TRUE;
  }
  ~Surface() { OSMesaDestroyContext(context_); }
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  OSMesaContext context() const { return context_; }
  const std::uint8_t* pixel(int x, int y) const { return &pixels[(y * width_ + x) * 4]; }

  std::vector<std::uint8_t> pixels;
  bool made_current = false;

 private:
  OSMesaContext context_;
  int width_, height_;
};

}  // namespace facet::testing
