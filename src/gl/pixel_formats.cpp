// Client pixel data: formats, types, layouts and the conversions of table 2.9.
#include "pixel_formats.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include <GL/glext.h>

#include "facet/gl/context.hpp"

namespace facet::gl {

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

std::optional<PixelType> pixel_type(GLenum type) {
  const auto plain = [](int bytes, bool is_signed, bool is_float = false) {
    PixelType t;
    t.bytes = bytes;
    t.is_signed = is_signed;
    t.is_float = is_float;
    return t;
  };
  const auto packed = [](int bytes, bool reversed, std::initializer_list<int> bits) {
    PixelType t;
    t.bytes = bytes;
    t.packed = true;
    t.reversed = reversed;
    t.components = static_cast<int>(bits.size());
    std::copy(bits.begin(), bits.end(), t.bits);
    return t;
  };
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return plain(1, false);
    case GL_BYTE:
      return plain(1, true);
    case GL_UNSIGNED_SHORT:
      return plain(2, false);
    case GL_SHORT:
      return plain(2, true);
    case GL_UNSIGNED_INT:
      return plain(4, false);
    case GL_INT:
      return plain(4, true);
    case GL_FLOAT:
      return plain(4, false, true);
    case GL_UNSIGNED_BYTE_3_3_2:
      return packed(1, false, {3, 3, 2});
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return packed(1, true, {3, 3, 2});
    case GL_UNSIGNED_SHORT_5_6_5:
      return packed(2, false, {5, 6, 5});
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return packed(2, true, {5, 6, 5});
    case GL_UNSIGNED_SHORT_4_4_4_4:
      return packed(2, false, {4, 4, 4, 4});
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      return packed(2, true, {4, 4, 4, 4});
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return packed(2, false, {5, 5, 5, 1});
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return packed(2, true, {5, 5, 5, 1});
    case GL_UNSIGNED_INT_8_8_8_8:
      return packed(4, false, {8, 8, 8, 8});
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return packed(4, true, {8, 8, 8, 8});
    case GL_UNSIGNED_INT_10_10_10_2:
      return packed(4, false, {10, 10, 10, 2});
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return packed(4, true, {10, 10, 10, 2});
    default:
      return std::nullopt;
  }
}

std::optional<PixelError> check_color_pixels(GLenum format, GLenum type) {
  const auto layout = color_format(format);
  if (!layout) return PixelError{GL_INVALID_ENUM, "the format is not a colour format"};
  const auto t = pixel_type(type);
  if (!t) return PixelError{GL_INVALID_ENUM, "the type is not a pixel type"};
  if (t->packed && t->components != layout->count)
    return PixelError{GL_INVALID_OPERATION,
                      "a packed type needs a format of as many components (RGB or RGBA/BGRA)"};
  return std::nullopt;
}

PixelLayout::PixelLayout(const PixelStoreModes& modes, int width, int height,
                         std::size_t pixel_bytes)
    : pixel(pixel_bytes) {
  const auto row_pixels = static_cast<std::size_t>(modes.row_length > 0 ? modes.row_length : width);
  // GL 1.5 (3.13)–(3.14): rows padded to the alignment (rows of elements at least as large as it
  // are aligned already).
  const auto align = static_cast<std::size_t>(modes.alignment);
  row = (row_pixels * pixel + align - 1) / align * align;
  const auto rows = static_cast<std::size_t>(modes.image_height > 0 ? modes.image_height : height);
  image = rows * row;
  first = static_cast<std::size_t>(modes.skip_images) * image +
          static_cast<std::size_t>(modes.skip_rows) * row +
          static_cast<std::size_t>(modes.skip_pixels) * pixel;
}

namespace {

// An element of `bytes` bytes at p, its bytes reversed with GL_UNPACK_SWAP_BYTES.
std::uint32_t element(const unsigned char* p, int bytes, bool swap) {
  unsigned char b[4] = {};
  std::memcpy(b, p, static_cast<std::size_t>(bytes));
  if (swap) std::reverse(b, b + bytes);
  switch (bytes) {
    case 1:
      return b[0];
    case 2: {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
  }
}

// A non-packed component as a float by table 2.9: unsigned c/(2^b − 1), signed
// (2c + 1)/(2^b − 1), floats as they are.
float normalized(const PixelType& t, std::uint32_t bits) {
  if (t.is_float) {
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  switch (t.bytes) {
    case 1:
      return t.is_signed ? (2.0f * static_cast<float>(static_cast<std::int8_t>(bits)) + 1) / 255.0f
                         : static_cast<float>(bits) / 255.0f;
    case 2:
      return t.is_signed
                 ? (2.0f * static_cast<float>(static_cast<std::int16_t>(bits)) + 1) / 65535.0f
                 : static_cast<float>(bits) / 65535.0f;
    default:
      return t.is_signed
                 ? static_cast<float>((2.0 * static_cast<std::int32_t>(bits) + 1) / 4294967295.0)
                 : static_cast<float>(bits / 4294967295.0);
  }
}

}  // namespace

std::vector<glm::vec4> unpack_color(const PixelStoreModes& modes, int width, int height, int depth,
                                    GLenum format, GLenum type, const void* data) {
  const FormatLayout layout = *color_format(format);
  const PixelType t = *pixel_type(type);
  const PixelLayout where(modes, width, height, pixel_bytes(t, layout.count));
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::vector<glm::vec4> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                             static_cast<std::size_t>(depth));
  std::size_t n = 0;
  for (int k = 0; k < depth; ++k) {
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        const unsigned char* p = bytes + where.at(i, j, k);
        float c[4];
        if (t.packed) {
          const std::uint32_t v = element(p, t.bytes, modes.swap_bytes);
          int shift = t.bytes * 8;
          for (int m = 0; m < t.components; ++m) {
            // Non-reversed types hold the first component in the top bits; _REV ones in the
            // bottom bits, so component m sits above the ones before it.
            const int b = t.bits[m];
            int at;
            if (t.reversed) {
              at = 0;
              for (int q = 0; q < m; ++q) at += t.bits[q];
            } else {
              shift -= b;
              at = shift;
            }
            const std::uint32_t max = (1u << b) - 1;
            c[m] = static_cast<float>((v >> at) & max) / static_cast<float>(max);
          }
        } else {
          for (int m = 0; m < layout.count; ++m)
            c[m] = normalized(t, element(p + m * t.bytes, t.bytes, modes.swap_bytes));
        }
        glm::vec4 rgba{0, 0, 0, 1};
        for (int m = 0; m < layout.count; ++m) {
          const int to = layout.component[m];
          if (to < 0)
            rgba.r = rgba.g = rgba.b = c[m];
          else
            rgba[to] = c[m];
        }
        out[n++] = rgba;
      }
    }
  }
  return out;
}

void pack_color(const PixelType& t, const FormatLayout& layout, const glm::vec4& rgba, bool swap,
                unsigned char* out) {
  double c[4];
  for (int m = 0; m < layout.count; ++m) {
    const int from = layout.component[m];
    c[m] = from < 0 ? std::min(1.0, double{rgba.r} + rgba.g + rgba.b) : rgba[from];
  }
  if (t.packed) {
    std::uint32_t v = 0;
    int shift = t.bytes * 8, low = 0;
    for (int m = 0; m < t.components; ++m) {
      const int b = t.bits[m];
      const std::uint32_t max = (1u << b) - 1;
      const auto q = static_cast<std::uint32_t>(std::round(std::clamp(c[m], 0.0, 1.0) * max));
      if (t.reversed) {
        v |= q << low;
        low += b;
      } else {
        shift -= b;
        v |= q << shift;
      }
    }
    unsigned char b[4];
    if (t.bytes == 1) {
      b[0] = static_cast<unsigned char>(v);
    } else if (t.bytes == 2) {
      const auto h = static_cast<std::uint16_t>(v);
      std::memcpy(b, &h, 2);
    } else {
      std::memcpy(b, &v, 4);
    }
    if (swap) std::reverse(b, b + t.bytes);
    std::memcpy(out, b, static_cast<std::size_t>(t.bytes));
    return;
  }
  const GLenum type = t.is_float     ? GL_FLOAT
                      : t.bytes == 1 ? (t.is_signed ? GL_BYTE : GL_UNSIGNED_BYTE)
                      : t.bytes == 2 ? (t.is_signed ? GL_SHORT : GL_UNSIGNED_SHORT)
                                     : (t.is_signed ? GL_INT : GL_UNSIGNED_INT);
  for (int m = 0; m < layout.count; ++m) {
    unsigned char* p = out + m * t.bytes;
    store_component(type, c[m], false, p);
    if (swap) std::reverse(p, p + t.bytes);
  }
}

std::vector<bool> unpack_bitmap(const PixelStoreModes& m, int w, int h, const GLubyte* data) {
  std::vector<bool> bits(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  if (data == nullptr) return bits;
  const BitmapLayout layout(m, w);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      bits[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
           static_cast<std::size_t>(i)] = ((data[layout.byte(i, j)] >> layout.bit(i)) & 1) != 0;
  return bits;
}

void pack_bitmap(const PixelStoreModes& m, int w, int h, const std::vector<bool>& bits,
                 GLubyte* data) {
  const BitmapLayout layout(m, w);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      GLubyte& byte = data[layout.byte(i, j)];
      const auto mask = static_cast<GLubyte>(1u << layout.bit(i));
      if (bits[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(i)])
        byte = static_cast<GLubyte>(byte | mask);
      else
        byte = static_cast<GLubyte>(byte & ~mask);
    }
}

void store_component(GLenum type, double v, bool integer, unsigned char* out) {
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

void pack_colors(const PixelStoreModes& modes, int w, int h, GLenum format, GLenum type,
                 const std::vector<glm::vec4>& colors, unsigned char* out) {
  const FormatLayout layout = *color_format(format);
  const PixelType t = *pixel_type(type);
  const PixelLayout pack(modes, w, h, pixel_bytes(t, layout.count));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      pack_color(t, layout,
                 colors[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(i)],
                 modes.swap_bytes, out + pack.at(i, j));
}

bool color_pixels_ok(Context& c, GLenum format, GLenum type) {
  if (const auto e = check_color_pixels(format, type)) {
    c.error(e->code, std::string(e->why));
    return false;
  }
  return true;
}

std::shared_ptr<const std::vector<glm::vec4>> unpack_colors_now(GLsizei w, GLsizei h, GLenum format,
                                                                GLenum type, const void* data) {
  const Context* c = current_context();
  if (c == nullptr || data == nullptr || w <= 0 || h <= 0 || check_color_pixels(format, type) ||
      static_cast<long long>(w) * h > 1LL << 24)
    return nullptr;
  return std::make_shared<const std::vector<glm::vec4>>(
      unpack_color(c->unpack, w, h, 1, format, type, data));
}

}  // namespace facet::gl
