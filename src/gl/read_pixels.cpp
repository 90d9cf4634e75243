// glPixelStore and glReadPixels (GL 1.5 §3.6.1, §4.3.2): the pack and unpack modes, and reading
// the colour, depth and stencil buffers into client memory in the formats and types of tables
// 3.5 and 3.6, laid out by the pack modes (row length, skipped rows and pixels, alignment).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

namespace {

// The components a format has, by index into (r, g, b, a); −1 for luminance (r + g + b).
struct FormatLayout {
  int count = 0;
  int component[4] = {};
};

std::optional<FormatLayout> color_format(GLenum format) {
  switch (format) {
    case GL_RGBA:
      return FormatLayout{4, {0, 1, 2, 3}};
    case GL_BGRA:
      return FormatLayout{4, {2, 1, 0, 3}};
    case GL_RGB:
      return FormatLayout{3, {0, 1, 2}};
    case GL_BGR:
      return FormatLayout{3, {2, 1, 0}};
    case GL_RED:
      return FormatLayout{1, {0}};
    case GL_GREEN:
      return FormatLayout{1, {1}};
    case GL_BLUE:
      return FormatLayout{1, {2}};
    case GL_ALPHA:
      return FormatLayout{1, {3}};
    case GL_LUMINANCE:
      return FormatLayout{1, {-1}};
    case GL_LUMINANCE_ALPHA:
      return FormatLayout{2, {-1, 3}};
    default:
      return std::nullopt;
  }
}

int type_size(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// Component value v (normalized: [0, 1], or [−1, 1] for signed types) written as `type`, by the
// inverse of table 2.9; `integer` values (stencil indices) are written as they are.
void store(GLenum type, double v, bool integer, unsigned char* out) {
  auto put = [out](auto x) { std::memcpy(out, &x, sizeof x); };
  auto unorm = [&](double max) { return std::round(std::clamp(v, 0.0, 1.0) * max); };
  auto snorm = [&](double max) { return std::round((std::clamp(v, -1.0, 1.0) * max - 1) / 2); };
  switch (type) {
    case GL_UNSIGNED_BYTE:
      put(static_cast<GLubyte>(integer ? v : unorm(255)));
      break;
    case GL_BYTE:
      put(static_cast<GLbyte>(integer ? v : snorm(255)));
      break;
    case GL_UNSIGNED_SHORT:
      put(static_cast<GLushort>(integer ? v : unorm(65535)));
      break;
    case GL_SHORT:
      put(static_cast<GLshort>(integer ? v : snorm(65535)));
      break;
    case GL_UNSIGNED_INT:
      put(static_cast<GLuint>(integer ? v : unorm(4294967295.0)));
      break;
    case GL_INT:
      put(static_cast<GLint>(integer ? v : snorm(4294967295.0)));
      break;
    case GL_FLOAT:
      put(static_cast<GLfloat>(v));
      break;
    default:
      break;
  }
}

// Where pixel (i, j) of a w-wide image goes under the pack modes, in bytes from the start.
struct PackLayout {
  std::size_t pixel_bytes;
  std::size_t row_bytes;
  std::size_t first;

  PackLayout(const PixelStoreModes& p, GLsizei width, int components, int size) {
    pixel_bytes = static_cast<std::size_t>(components * size);
    const auto row_pixels = static_cast<std::size_t>(p.row_length > 0 ? p.row_length : width);
    const auto align = static_cast<std::size_t>(std::max(p.alignment, size));
    row_bytes = (row_pixels * pixel_bytes + align - 1) / align * align;
    first = static_cast<std::size_t>(p.skip_rows) * row_bytes +
            static_cast<std::size_t>(p.skip_pixels) * pixel_bytes;
  }
  std::size_t at(int i, int j) const {
    return first + static_cast<std::size_t>(j) * row_bytes +
           static_cast<std::size_t>(i) * pixel_bytes;
  }
};

void read_pixels(Context& c, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                 GLenum type, unsigned char* pixels) {
  if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  const auto layout = color_format(format);
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  if (!layout && !depth && !stencil) return c.invalid_enum("format", format);
  const int size = type_size(type);
  if (size == 0) return c.invalid_enum("type", type);
  if (depth && c.config().depth_bits == 0)
    return c.error(GL_INVALID_OPERATION, "the surface has no depth buffer");
  if (stencil && c.config().stencil_bits == 0)
    return c.error(GL_INVALID_OPERATION, "the surface has no stencil buffer");
  if (!c.has_surface() || pixels == nullptr) return;
  pipeline::Framebuffer& fb = c.framebuffer();
  // Pixels outside the framebuffer are left as they are (their values are undefined in GL).
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 =
      static_cast<int>(std::min<long long>(static_cast<long long>(x) + width, fb.width()));
  const int y1 =
      static_cast<int>(std::min<long long>(static_cast<long long>(y) + height, fb.height()));
  if (x0 >= x1 || y0 >= y1) return;
  const int w = x1 - x0, h = y1 - y0;
  const int components = layout ? layout->count : 1;
  const PackLayout pack(c.pack, width, components, size);
  const int di = x0 - x, dj = y0 - y;
  if (depth) {
    const DepthImage d = fb.read_depth(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) store(type, d(i, j), false, pixels + pack.at(i + di, j + dj));
    return;
  }
  if (stencil) {
    const StencilImage s = fb.read_stencil(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) store(type, s(i, j), true, pixels + pack.at(i + di, j + dj));
    return;
  }
  const bool float_buffer = fb.color_format(0) == pipeline::ColorFormat::kRgba32F;
  // The common case, RGBA bytes from an 8-bit buffer, row by row.
  if (!float_buffer && format == GL_RGBA && type == GL_UNSIGNED_BYTE) {
    const ImageRgba8 image = fb.read_pixels(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      std::memcpy(pixels + pack.at(di, j + dj), image.row(j).data(),
                  static_cast<std::size_t>(w) * 4);
    return;
  }
  const ImageRgbaF32 image = fb.read_pixels_f32(x0, y0, w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const auto& p = image(i, j);
      const float rgba[4] = {p.r, p.g, p.b, p.a};
      unsigned char* out = pixels + pack.at(i + di, j + dj);
      for (int k = 0; k < components; ++k) {
        const int from = layout->component[k];
        const double v = from < 0 ? std::min(1.0, double{rgba[0]} + rgba[1] + rgba[2]) : rgba[from];
        store(type, v, false, out + k * size);
      }
    }
  }
}

void pixel_store(Context& c, GLenum pname, GLint value) {
  PixelStoreModes* modes = nullptr;
  GLenum p = pname;
  if (pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT) {
    modes = &c.unpack;
    p = pname - GL_UNPACK_SWAP_BYTES + GL_PACK_SWAP_BYTES;
  } else if (pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT) {
    modes = &c.pack;
  } else if (pname == GL_UNPACK_IMAGE_HEIGHT || pname == GL_UNPACK_SKIP_IMAGES) {
    modes = &c.unpack;
  } else if (pname == GL_PACK_IMAGE_HEIGHT || pname == GL_PACK_SKIP_IMAGES) {
    modes = &c.pack;
  } else {
    return c.invalid_enum("pname", pname);
  }
  if (value < 0) return c.error(GL_INVALID_VALUE, "the value is negative");
  switch (p) {
    case GL_PACK_SWAP_BYTES:
      modes->swap_bytes = value != 0;
      break;
    case GL_PACK_LSB_FIRST:
      modes->lsb_first = value != 0;
      break;
    case GL_PACK_ROW_LENGTH:
      modes->row_length = value;
      break;
    case GL_PACK_SKIP_ROWS:
      modes->skip_rows = value;
      break;
    case GL_PACK_SKIP_PIXELS:
      modes->skip_pixels = value;
      break;
    case GL_PACK_ALIGNMENT:
      if (value != 1 && value != 2 && value != 4 && value != 8)
        return c.error(GL_INVALID_VALUE, "the alignment must be 1, 2, 4 or 8");
      modes->alignment = value;
      break;
    case GL_UNPACK_IMAGE_HEIGHT:
    case GL_PACK_IMAGE_HEIGHT:
      modes->image_height = value;
      break;
    case GL_UNPACK_SKIP_IMAGES:
    case GL_PACK_SKIP_IMAGES:
      modes->skip_images = value;
      break;
    default:
      break;
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  GLvoid* pixels) {
  entry::immediate("glReadPixels", [=](Context& c) {
    facet::gl::read_pixels(c, x, y, width, height, format, type,
                           static_cast<unsigned char*>(pixels));
  });
}

void glPixelStorei(GLenum pname, GLint param) {
  entry::immediate("glPixelStorei", [=](Context& c) { facet::gl::pixel_store(c, pname, param); });
}

void glPixelStoref(GLenum pname, GLfloat param) {
  // Rounded to the nearest integer (GL 1.5 §3.6.1).
  const auto value = static_cast<GLint>(std::lround(param));
  entry::immediate("glPixelStoref", [=](Context& c) { facet::gl::pixel_store(c, pname, value); });
}

}  // extern "C"
