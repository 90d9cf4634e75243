// Client pixel data (GL 1.5 §3.6, §4.3.2): the formats and types of tables 3.5–3.8, where each
// pixel lies under the pack or unpack modes, and pixels converted to and from RGBA floats —
// what glTexImage, glDrawPixels and glBitmap read and glReadPixels and glGetTexImage write.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "facet/gl/attribute_groups.hpp"

namespace facet::gl {

// A colour format's components in memory order, each an index into (r, g, b, a); −1 for
// luminance (r + g + b when packing, all three when unpacking).
struct FormatLayout {
  int count = 0;
  int component[4] = {};
};
std::optional<FormatLayout> color_format(GLenum format);

// A type of table 3.5: an element of `bytes` bytes per component, or for the packed types of
// table 3.8 one element of `bytes` holding every component, component k in `bits[k]` bits
// (the first from the top, or with _REV from the bottom).
struct PixelType {
  int bytes = 0;
  bool packed = false;
  bool reversed = false;
  bool is_signed = false;
  bool is_float = false;
  int components = 0;  // a packed type's component count (3 or 4)
  int bits[4] = {};
};
std::optional<PixelType> pixel_type(GLenum type);

// The bytes of one pixel of `components` components.
inline std::size_t pixel_bytes(const PixelType& t, int components) {
  return static_cast<std::size_t>(t.packed ? t.bytes : t.bytes * components);
}

// Validates format and type for colour data: the GL error to raise (with what was wrong), or
// nothing. A packed type must have as many components as the format (GL_INVALID_OPERATION).
struct PixelError {
  GLenum code;
  std::string_view why;
};
std::optional<PixelError> check_color_pixels(GLenum format, GLenum type);

class Context;
// check_color_pixels with its error raised on `c`; false after one.
bool color_pixels_ok(Context& c, GLenum format, GLenum type);

// A w × h image of the current context's client pixels, unpacked now by its unpack modes (so
// that a display list keeps them) without the pixel transfer: null without pixels, with a
// format or type the command will refuse, or beyond 2²⁴ pixels.
std::shared_ptr<const std::vector<glm::vec4>> unpack_colors_now(GLsizei w, GLsizei h, GLenum format,
                                                                GLenum type, const void* data);

// Where pixel (i, j) of image k of a width × height × depth block lies, in bytes from the
// start, under pack or unpack modes (row length, image height, skipped pixels, rows and
// images, alignment; GL 1.5 §3.6.4).
struct PixelLayout {
  std::size_t pixel = 0, row = 0, image = 0, first = 0;

  PixelLayout(const PixelStoreModes& modes, int width, int height, std::size_t pixel_bytes);
  std::size_t at(int i, int j, int k = 0) const {
    return first + static_cast<std::size_t>(k) * image + static_cast<std::size_t>(j) * row +
           static_cast<std::size_t>(i) * pixel;
  }
  // The bytes a block of this size spans, from the start (for bounds checks on buffers).
  std::size_t extent(int width, int height, int depth) const {
    if (width <= 0 || height <= 0 || depth <= 0) return 0;
    return at(width - 1, height - 1, depth - 1) + pixel;
  }
};

// The pixels of a width × height × depth block in `format` and `type` (checked already) as
// RGBA floats, x fastest: components normalized by table 2.9 (floats as they are), missing
// colour components 0 and a missing alpha 1, luminance into r, g and b.
std::vector<glm::vec4> unpack_color(const PixelStoreModes& modes, int width, int height, int depth,
                                    GLenum format, GLenum type, const void* data);

// One pixel of colour `rgba` written in `layout`'s components as type `t`, by the inverse of
// table 2.9 (luminance the clamped sum r + g + b), its elements' bytes swapped with `swap`.
void pack_color(const PixelType& t, const FormatLayout& layout, const glm::vec4& rgba, bool swap,
                unsigned char* out);

// A w × h image of RGBA colours (x fastest) written in `format` and `type` (checked already)
// under the pack modes, each pixel by pack_color.
void pack_colors(const PixelStoreModes& modes, int w, int h, GLenum format, GLenum type,
                 const std::vector<glm::vec4>& colors, unsigned char* out);

// Where bit (i, j) of a bitmap w bits wide lies under pack or unpack modes (GL 1.5 §3.6.4,
// §3.7: rows of bytes padded to the alignment, each byte's bit 7 first unless LSB_FIRST).
struct BitmapLayout {
  std::size_t row = 0;
  int skip_pixels = 0, skip_rows = 0;
  bool lsb_first = false;

  BitmapLayout(const PixelStoreModes& m, int width)
      : skip_pixels(m.skip_pixels), skip_rows(m.skip_rows), lsb_first(m.lsb_first) {
    const auto pixels = static_cast<std::size_t>(m.row_length > 0 ? m.row_length : width);
    const auto align = static_cast<std::size_t>(m.alignment);
    row = ((pixels + 7) / 8 + align - 1) / align * align;
  }
  std::size_t byte(int i, int j) const {
    return static_cast<std::size_t>(skip_rows + j) * row +
           static_cast<std::size_t>(skip_pixels + i) / 8;
  }
  int bit(int i) const {
    const int k = (skip_pixels + i) % 8;
    return lsb_first ? k : 7 - k;
  }
};

// A w × h bitmap's bits (row 0 first, x fastest), and the reverse.
std::vector<bool> unpack_bitmap(const PixelStoreModes& modes, int w, int h, const GLubyte* data);
void pack_bitmap(const PixelStoreModes& modes, int w, int h, const std::vector<bool>& bits,
                 GLubyte* data);

// One component v (normalized: [0, 1], or [−1, 1] for signed types) written as a non-packed
// `type`, by the inverse of table 2.9; `integer` values (stencil indices) as they are.
void store_component(GLenum type, double v, bool integer, unsigned char* out);

}  // namespace facet::gl
