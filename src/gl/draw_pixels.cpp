// Drawing pixels (GL 1.5 §3.6.4–3.6.5, §3.7, §4.3.3): glBitmap, glDrawPixels and glCopyPixels.
// Each makes fragments at the raster position — a bitmap's set bits, an image's pixels grown by
// the pixel zoom — that take the raster position's depth, texture coordinates and distance
// and (a bitmap, and depth images) its colour, and go through texturing, fog and the fragment
// operations as a point's would (Context::draw_window_points). Stencil images are written to
// the stencil buffer directly, under the scissor and the stencil write mask.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

// In feedback mode a bitmap or image writes its token and the raster position.
void feedback_raster(Context& c, GLenum token) {
  const RasterPosition& r = c.current.raster;
  c.feedback_buffer.token(token);
  c.feedback_buffer.vertex({r.window, r.color, r.tex_coords[0]});
}

// A fragment at pixel (x, y) as draw_window_points takes it, with the raster position's
// attributes.
FixedVertex fragment_at(const RasterPosition& r, int x, int y, float z, const glm::vec4& color) {
  FixedVertex v;
  v.position = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, 1};
  v.color = color;
  v.secondary_color = r.secondary_color;
  v.tex_coords = r.tex_coords;
  v.fog_coord = r.distance;
  return v;
}

void bitmap(Context& c, GLsizei w, GLsizei h, float xorig, float yorig, float xmove, float ymove,
            const std::vector<bool>& bits) {
  if (w < 0 || h < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  RasterPosition& r = c.current.raster;
  if (!r.valid) return;
  // The fragment of bit (i, j) is at (⌊x_r − x_o⌋ + i, ⌊y_r − y_o⌋ + j) (GL 1.5 §3.7).
  const int x0 = static_cast<int>(std::floor(r.window.x - xorig));
  const int y0 = static_cast<int>(std::floor(r.window.y - yorig));
  // In selection mode bitmaps and images make no hits (GL 1.5 appendix B, corollary 6: the
  // raster position made one already); the raster position still moves.
  if (c.render_mode != GL_RENDER) {
    if (c.render_mode == GL_FEEDBACK) feedback_raster(c, GL_BITMAP_TOKEN);
    r.window.x += xmove;
    r.window.y += ymove;
    return;
  }
  std::vector<FixedVertex> fragments;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (bits[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(i)])
        fragments.push_back(fragment_at(r, x0 + i, y0 + j, r.window.z, r.color));
  if (!fragments.empty() && c.has_surface()) c.draw_window_points(fragments);
  r.window.x += xmove;
  r.window.y += ymove;
}

// The pixels an image's column (or row) n covers under zoom z from the raster position p: those
// whose centres lie in [p + z·n, p + z·(n + 1)) (or the reverse interval for negative zoom).
std::pair<int, int> zoomed(float p, float z, int n) {
  float a = p + z * static_cast<float>(n), b = p + z * static_cast<float>(n + 1);
  if (a > b) std::swap(a, b);
  return {static_cast<int>(std::ceil(a - 0.5f)), static_cast<int>(std::ceil(b - 0.5f))};
}

// The fragments of a w × h image at the raster position: colours (or, for depth images, the
// raster colour with their depths).
void draw_image(Context& c, int w, int h, const std::vector<glm::vec4>* colors,
                const std::vector<float>* depths) {
  const RasterPosition& r = c.current.raster;
  const PixelTransferGroup& t = c.pixel_transfer;
  std::vector<FixedVertex> fragments;
  fragments.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int j = 0; j < h; ++j) {
    const auto [y0, y1] = zoomed(r.window.y, t.zoom_y, j);
    for (int i = 0; i < w; ++i) {
      const auto [x0, x1] = zoomed(r.window.x, t.zoom_x, i);
      const std::size_t k =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      const glm::vec4 color = colors != nullptr ? (*colors)[k] : r.color;
      const float z = depths != nullptr ? (*depths)[k] : r.window.z;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) fragments.push_back(fragment_at(r, x, y, z, color));
    }
  }
  if (!fragments.empty()) c.draw_window_points(fragments);
}

// Stencil values written at the raster position under the zoom, the scissor and the write
// mask (they skip the fragment operations, GL 1.5 §4.3.1).
void draw_stencil(Context& c, int w, int h, const std::vector<int>& values) {
  const RasterPosition& r = c.current.raster;
  const PixelTransferGroup& t = c.pixel_transfer;
  pipeline::Framebuffer* const target = c.draw_framebuffer();
  if (target == nullptr) return;
  pipeline::Framebuffer& fb = *target;
  const auto mask = static_cast<std::uint8_t>(c.stencil.front.write_mask);
  for (int j = 0; j < h; ++j) {
    const auto [y0, y1] = zoomed(r.window.y, t.zoom_y, j);
    for (int i = 0; i < w; ++i) {
      const auto [x0, x1] = zoomed(r.window.x, t.zoom_x, i);
      int v = values[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                     static_cast<std::size_t>(i)];
      v = t.index_shift >= 0 ? v << t.index_shift : v >> -t.index_shift;
      v += t.index_offset;
      if (t.map_stencil) {
        const auto& m = t.maps[GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I];
        v = static_cast<int>(m[static_cast<std::size_t>(v) & (m.size() - 1)]);
      }
      const auto value = static_cast<std::uint8_t>(v & 0xFF);
      for (int y = std::max(y0, 0); y < std::min(y1, fb.height()); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, fb.width()); ++x) {
          if (c.scissor.test &&
              (x < c.scissor.x || y < c.scissor.y || x >= c.scissor.x + c.scissor.width ||
               y >= c.scissor.y + c.scissor.height))
            continue;
          for (int k = 0; k < fb.samples(); ++k) {  // (every sample of a multisampled pixel)
            std::uint8_t& s = fb.stencil_sample(k)(x, y);
            s = static_cast<std::uint8_t>((s & ~mask) | (value & mask));
          }
        }
    }
  }
}

// glDrawPixels' image, unpacked when the call is made (a display list keeps it).
struct PixelImage {
  GLenum format = 0;
  std::vector<glm::vec4> colors;
  std::vector<float> depths;  // DEPTH_COMPONENT, normalized
  std::vector<int> indices;   // STENCIL_INDEX
};

std::shared_ptr<const PixelImage> unpack_image(GLsizei w, GLsizei h, GLenum format, GLenum type,
                                               const void* pixels) {
  Context* c = current_context();
  if (c == nullptr || pixels == nullptr || w <= 0 || h <= 0) return nullptr;
  if (static_cast<long long>(w) * h > 1LL << 26) return nullptr;
  auto image = std::make_shared<PixelImage>();
  image->format = format;
  const auto t = pixel_type(type);
  if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) {
    if (!t || t->packed) return nullptr;
    // Depth and stencil are one component: unpacked as the red of a GL_RED image, the stencil
    // index read back from it as an integer.
    PixelStoreModes m = c->unpack;
    const std::vector<glm::vec4> v = unpack_color(m, w, h, 1, GL_RED, type, pixels);
    for (const glm::vec4& p : v) {
      if (format == GL_DEPTH_COMPONENT) {
        image->depths.push_back(std::clamp(p.r, 0.0f, 1.0f));
      } else {
        const double max = t->is_float ? 1.0 : std::ldexp(1.0, 8 * t->bytes) - 1;
        image->indices.push_back(static_cast<int>(std::lround(p.r * max)));
      }
    }
    return image;
  }
  if (check_color_pixels(format, type)) return nullptr;
  image->colors = unpack_color(c->unpack, w, h, 1, format, type, pixels);
  return image;
}

void draw_pixels(Context& c, GLsizei w, GLsizei h, GLenum format, GLenum type,
                 const std::shared_ptr<const PixelImage>& image, bool had_pixels) {
  if (w < 0 || h < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  if (!depth && !stencil) {
    if (const auto e = check_color_pixels(format, type)) return c.error(e->code, e->why);
  } else if (const auto t = pixel_type(type); !t) {
    return c.invalid_enum("type", type);
  } else if (t->packed) {
    return c.error(GL_INVALID_OPERATION, "depth and stencil take no packed type");
  }
  if (depth && c.draw_bits().depth == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no depth buffer");
  if (stencil && c.draw_bits().stencil == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no stencil buffer");
  if (!c.current.raster.valid || w == 0 || h == 0) return;
  if (c.render_mode == GL_FEEDBACK) return feedback_raster(c, GL_DRAW_PIXEL_TOKEN);
  if (c.render_mode == GL_SELECT || !c.has_surface() || !had_pixels) return;
  if (image == nullptr) return c.error(GL_OUT_OF_MEMORY, "the image is too large");
  const PixelTransferGroup& t = c.pixel_transfer;
  if (depth) {
    std::vector<float> z = image->depths;
    for (float& d : z) d = std::clamp(d * t.depth_scale + t.depth_bias, 0.0f, 1.0f);
    return draw_image(c, w, h, nullptr, &z);
  }
  if (stencil) return draw_stencil(c, w, h, image->indices);
  if (c.colors_transfer_unchanged()) return draw_image(c, w, h, &image->colors, nullptr);
  std::vector<glm::vec4> colors = image->colors;
  int out_w = w, out_h = h;
  if (!c.transfer_colors(ImageShape::k2D, colors, out_w, out_h) || out_w == 0 || out_h == 0) return;
  draw_image(c, out_w, out_h, &colors, nullptr);
}

void copy_pixels(Context& c, GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
  if (w < 0 || h < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL)
    return c.invalid_enum("type", type);
  if (type == GL_DEPTH && (c.read_bits().depth == 0 || c.draw_bits().depth == 0))
    return c.error(GL_INVALID_OPERATION, "a framebuffer has no depth buffer");
  if (type == GL_STENCIL && (c.read_bits().stencil == 0 || c.draw_bits().stencil == 0))
    return c.error(GL_INVALID_OPERATION, "a framebuffer has no stencil buffer");
  if (!c.current.raster.valid || w == 0 || h == 0) return;
  if (c.render_mode == GL_FEEDBACK) return feedback_raster(c, GL_COPY_PIXEL_TOKEN);
  if (c.render_mode == GL_SELECT || !c.has_surface()) return;
  // The source rectangle's pixels, those outside the framebuffer 0.
  if (type == GL_COLOR) {
    std::vector<glm::vec4> colors = c.read_colors(x, y, w, h);
    int out_w = w, out_h = h;
    if (!c.transfer_colors(ImageShape::k2D, colors, out_w, out_h) || out_w == 0 || out_h == 0)
      return;
    return draw_image(c, out_w, out_h, &colors, nullptr);
  }
  if (type == GL_DEPTH) {
    // (Through the depth scale and bias: each value in every component.)
    const std::vector<glm::vec4> read = c.read_colors(x, y, w, h, true);
    std::vector<float> depths(read.size());
    std::transform(read.begin(), read.end(), depths.begin(),
                   [](const glm::vec4& p) { return p.r; });
    return draw_image(c, w, h, nullptr, &depths);
  }
  const pipeline::Framebuffer* const source = c.read_framebuffer();
  if (source == nullptr) return;
  const pipeline::Framebuffer& fb = *source;
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = static_cast<int>(std::min<long long>(static_cast<long long>(x) + w, fb.width()));
  const int y1 = static_cast<int>(std::min<long long>(static_cast<long long>(y) + h, fb.height()));
  const auto at = [&](int i, int j) {
    return static_cast<std::size_t>(j - y) * static_cast<std::size_t>(w) +
           static_cast<std::size_t>(i - x);
  };
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<int> indices(n, 0);
  if (x0 < x1 && y0 < y1) {
    const StencilImage s = fb.read_stencil(x0, y0, x1 - x0, y1 - y0);
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i) indices[at(i, j)] = s(i - x0, j - y0);
  }
  draw_stencil(c, w, h, indices);
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
              GLfloat ymove, const GLubyte* bitmap) {
  // The bits are unpacked now: a display list keeps them.
  std::vector<bool> bits;
  if (const Context* c = facet::gl::current_context(); c != nullptr && width > 0 && height > 0)
    bits = gl::unpack_bitmap(c->unpack, width, height, bitmap);
  entry::command("glBitmap", [=](Context& c) {
    gl::bitmap(c, width, height, xorig, yorig, xmove, ymove, bits);
  });
}

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  const auto image = gl::unpack_image(width, height, format, type, pixels);
  const bool had = pixels != nullptr;
  entry::command("glDrawPixels",
                 [=](Context& c) { gl::draw_pixels(c, width, height, format, type, image, had); });
}

void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  entry::command("glCopyPixels",
                 [=](Context& c) { gl::copy_pixels(c, x, y, width, height, type); });
}

}  // extern "C"
