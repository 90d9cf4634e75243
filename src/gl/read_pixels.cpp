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
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

void read_pixels(Context& c, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                 GLenum type, unsigned char* pixels) {
  if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  const auto t = pixel_type(type);
  if (!depth && !stencil) {
    if (const auto e = check_color_pixels(format, type)) return c.error(e->code, e->why);
  } else if (!t) {
    return c.invalid_enum("type", type);
  } else if (t->packed) {
    return c.error(GL_INVALID_OPERATION, "depth and stencil take no packed type");
  }
  const auto layout = color_format(format);
  if (depth && c.read_bits().depth == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no depth buffer");
  if (stencil && c.read_bits().stencil == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no stencil buffer");
  if (pixels == nullptr) return;
  pipeline::Framebuffer* const target = c.read_framebuffer();
  if (target == nullptr) return;
  pipeline::Framebuffer& fb = *target;
  if (!depth && !stencil && fb.color_attachments() == 0)
    return c.error(GL_INVALID_OPERATION, "the read buffer is GL_NONE");
  // Pixels outside the framebuffer are left as they are (their values are undefined in GL).
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 =
      static_cast<int>(std::min<long long>(static_cast<long long>(x) + width, fb.width()));
  const int y1 =
      static_cast<int>(std::min<long long>(static_cast<long long>(y) + height, fb.height()));
  if (x0 >= x1 || y0 >= y1) return;
  const int w = x1 - x0, h = y1 - y0;
  const int components = layout ? layout->count : 1;
  const PixelLayout pack(c.pack, width, height, pixel_bytes(*t, components));
  const int di = x0 - x, dj = y0 - y;
  const auto put = [&](double v, bool integer, unsigned char* out) {
    store_component(type, v, integer, out);
    if (c.pack.swap_bytes) std::reverse(out, out + t->bytes);
  };
  if (depth) {
    const DepthImage d = fb.read_depth(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) put(d(i, j), false, pixels + pack.at(i + di, j + dj));
    return;
  }
  if (stencil) {
    const StencilImage s = fb.read_stencil(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) put(s(i, j), true, pixels + pack.at(i + di, j + dj));
    return;
  }
  const bool float_buffer = fb.color_format(0) == pipeline::ColorFormat::kRgba32F;
  // The common case, RGBA bytes from an 8-bit buffer, row by row.
  if (!float_buffer && format == GL_RGBA && type == GL_UNSIGNED_BYTE &&
      c.colors_transfer_unchanged()) {
    if (!c.reads_from_object() && c.reads_front()) {
      const ImageRgba8& front = fb.front();
      for (int j = 0; j < h; ++j)
        std::memcpy(pixels + pack.at(di, j + dj), &front(x0, y0 + j),
                    static_cast<std::size_t>(w) * 4);
      return;
    }
    const ImageRgba8 image = fb.read_pixels(x0, y0, w, h);
    for (int j = 0; j < h; ++j)
      std::memcpy(pixels + pack.at(di, j + dj), image.row(j).data(),
                  static_cast<std::size_t>(w) * 4);
    return;
  }
  // Through the pixel transfer: the part inside the framebuffer, which a convolution may make
  // smaller (and a sinking histogram or minmax consume).
  std::vector<glm::vec4> colors = c.read_colors(x0, y0, w, h);
  int out_w = w, out_h = h;
  // A floating-point buffer's colours are read unclamped (GL 3.0's CLAMP_READ_COLOR,
  // FIXED_ONLY), where no pixel transfer changes them.
  const bool as_stored = float_buffer && c.colors_transfer_unchanged();
  if (!as_stored && !c.transfer_colors(ImageShape::k2D, colors, out_w, out_h)) return;
  for (int j = 0; j < out_h; ++j)
    for (int i = 0; i < out_w; ++i)
      pack_color(*t, *layout,
                 colors[static_cast<std::size_t>(j) * static_cast<std::size_t>(out_w) +
                        static_cast<std::size_t>(i)],
                 c.pack.swap_bytes, pixels + pack.at(i + di, j + dj));
}

}  // namespace

std::vector<glm::vec4> Context::read_colors(GLint x, GLint y, GLsizei w, GLsizei h, bool depths) {
  std::vector<glm::vec4> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h),
                             glm::vec4(0));
  const pipeline::Framebuffer* const target = read_framebuffer();
  if (target == nullptr || (!depths && target->color_attachments() == 0)) return out;
  const pipeline::Framebuffer& fb = *target;
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = static_cast<int>(std::min<long long>(static_cast<long long>(x) + w, fb.width()));
  const int y1 = static_cast<int>(std::min<long long>(static_cast<long long>(y) + h, fb.height()));
  if (x0 >= x1 || y0 >= y1) return out;
  if (depths) {
    const DepthImage d = fb.read_depth(x0, y0, x1 - x0, y1 - y0);
    const PixelTransferGroup& pt = pixel_transfer;
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i)
        out[static_cast<std::size_t>(j - y) * static_cast<std::size_t>(w) +
            static_cast<std::size_t>(i - x)] =
            glm::vec4(std::clamp(d(i - x0, j - y0) * pt.depth_scale + pt.depth_bias, 0.0f, 1.0f));
    return out;
  }
  const auto put = [&](int i, int j, const glm::vec4& p) {
    out[static_cast<std::size_t>(j - y) * static_cast<std::size_t>(w) +
        static_cast<std::size_t>(i - x)] = p;
  };
  if (!reads_from_object() && reads_front()) {  // (the front picture, RGBA8)
    const ImageRgba8& front = fb.front();
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i) put(i, j, pipeline::to_vec4(front(i, j)));
    return out;
  }
  const ImageRgbaF32 image = fb.read_pixels_f32(x0, y0, x1 - x0, y1 - y0);
  for (int j = y0; j < y1; ++j)
    for (int i = x0; i < x1; ++i) {
      const auto& p = image(i - x0, j - y0);
      put(i, j, {p.r, p.g, p.b, p.a});
    }
  return out;
}

namespace {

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
