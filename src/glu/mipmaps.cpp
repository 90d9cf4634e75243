// GLU's image scaling and mipmap builders (GLU 1.3 §3): gluScaleImage, gluBuild1D/2D/3DMipmaps
// and their Levels forms. An image is read from client memory under GL's unpack modes, each
// component kept as its type's raw value; scaling averages the source area each output pixel
// covers (a box filter), and each mipmap level halves the one before by averaging 2 × 2 (× 2)
// blocks — integer types rounding as GLU's sample implementation rounds, (a + b + c + d + 2)/4 —
// so that the levels are the ones a program gets from Mesa's GLU. The levels go to GL through
// glTexImage with tight unpack modes, which are restored afterwards.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

int components_of(GLenum format) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
      return 1;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    default:
      return 0;
  }
}

// The bytes of one component of a non-packed type (0: not one GLU takes here).
int type_bytes(GLenum type) {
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

// An image as raw component values, components fastest, then x, y, z.
struct RawImage {
  int width = 0, height = 0, depth = 0, components = 0;
  std::vector<double> values;

  std::size_t index(int x, int y, int z, int c) const {
    return ((static_cast<std::size_t>(z) * static_cast<std::size_t>(height) +
             static_cast<std::size_t>(y)) *
                static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(components) +
           static_cast<std::size_t>(c);
  }
  double& at(int x, int y, int z, int c) { return values[index(x, y, z, c)]; }
  double at(int x, int y, int z, int c) const { return values[index(x, y, z, c)]; }
};

struct StoreModes {
  GLint row_length, image_height, skip_rows, skip_pixels, skip_images, alignment;
  GLboolean swap_bytes;
};

StoreModes unpack_modes() {
  StoreModes m{};
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &m.row_length);
  glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &m.image_height);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &m.skip_rows);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &m.skip_pixels);
  glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &m.skip_images);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &m.alignment);
  glGetBooleanv(GL_UNPACK_SWAP_BYTES, &m.swap_bytes);
  return m;
}

StoreModes pack_modes() {
  StoreModes m{};
  glGetIntegerv(GL_PACK_ROW_LENGTH, &m.row_length);
  glGetIntegerv(GL_PACK_IMAGE_HEIGHT, &m.image_height);
  glGetIntegerv(GL_PACK_SKIP_ROWS, &m.skip_rows);
  glGetIntegerv(GL_PACK_SKIP_PIXELS, &m.skip_pixels);
  glGetIntegerv(GL_PACK_SKIP_IMAGES, &m.skip_images);
  glGetIntegerv(GL_PACK_ALIGNMENT, &m.alignment);
  glGetBooleanv(GL_PACK_SWAP_BYTES, &m.swap_bytes);
  return m;
}

// Where pixel (x, y, z) of a w × h image lies under the modes, in bytes.
struct Layout {
  std::size_t pixel, row, image, first;
  Layout(const StoreModes& m, int w, int h, int components, int bytes) {
    pixel = static_cast<std::size_t>(components * bytes);
    const auto row_pixels = static_cast<std::size_t>(m.row_length > 0 ? m.row_length : w);
    const auto align = static_cast<std::size_t>(std::max(m.alignment, 1));
    row = (row_pixels * pixel + align - 1) / align * align;
    image = static_cast<std::size_t>(m.image_height > 0 ? m.image_height : h) * row;
    first = static_cast<std::size_t>(m.skip_images) * image +
            static_cast<std::size_t>(m.skip_rows) * row +
            static_cast<std::size_t>(m.skip_pixels) * pixel;
  }
  std::size_t at(int x, int y, int z) const {
    return first + static_cast<std::size_t>(z) * image + static_cast<std::size_t>(y) * row +
           static_cast<std::size_t>(x) * pixel;
  }
};

double read_value(GLenum type, const unsigned char* p, bool swap) {
  unsigned char b[4];
  const int n = type_bytes(type);
  std::memcpy(b, p, static_cast<std::size_t>(n));
  if (swap) std::reverse(b, b + n);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return b[0];
    case GL_BYTE:
      return static_cast<std::int8_t>(b[0]);
    case GL_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case GL_SHORT: {
      std::int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case GL_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case GL_INT: {
      std::int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
  }
}

void write_value(GLenum type, double v, unsigned char* p, bool swap) {
  unsigned char b[4] = {};
  const auto put = [&](auto x) { std::memcpy(b, &x, sizeof x); };
  switch (type) {
    case GL_UNSIGNED_BYTE:
      put(static_cast<std::uint8_t>(v));
      break;
    case GL_BYTE:
      put(static_cast<std::int8_t>(v));
      break;
    case GL_UNSIGNED_SHORT:
      put(static_cast<std::uint16_t>(v));
      break;
    case GL_SHORT:
      put(static_cast<std::int16_t>(v));
      break;
    case GL_UNSIGNED_INT:
      put(static_cast<std::uint32_t>(v));
      break;
    case GL_INT:
      put(static_cast<std::int32_t>(v));
      break;
    default:
      put(static_cast<float>(v));
      break;
  }
  const int n = type_bytes(type);
  if (swap) std::reverse(b, b + n);
  std::memcpy(p, b, static_cast<std::size_t>(n));
}

RawImage read_image(const StoreModes& m, int w, int h, int d, GLenum format, GLenum type,
                    const void* data) {
  RawImage image{w, h, d, components_of(format), {}};
  image.values.resize(static_cast<std::size_t>(w) * h * d * image.components);
  const Layout layout(m, w, h, image.components, type_bytes(type));
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < image.components; ++c)
          image.at(x, y, z, c) =
              read_value(type, bytes + layout.at(x, y, z) + c * type_bytes(type), m.swap_bytes);
  return image;
}

void write_image(const StoreModes& m, const RawImage& image, GLenum type, void* data) {
  const Layout layout(m, image.width, image.height, image.components, type_bytes(type));
  auto* bytes = static_cast<unsigned char*>(data);
  for (int z = 0; z < image.depth; ++z)
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < image.components; ++c)
          write_value(type, image.at(x, y, z, c), bytes + layout.at(x, y, z) + c * type_bytes(type),
                      m.swap_bytes);
}

// An average as its type keeps it. GLU's sample implementation scales 8-bit images as 16-bit
// ones (v·257), rounds the average there and takes its top byte; others round to the nearest.
double stored(GLenum type, double average) {
  if (type == GL_FLOAT) return average;
  if (type == GL_UNSIGNED_BYTE) return std::floor(std::floor(average * 257 + 0.5) / 256);
  return std::floor(average + 0.5);
}

// The image resampled to w × h × d: each output pixel the average of the source region it
// covers, partly covered source pixels weighed by their share. (Enlarging, GLU's sample
// implementation weighs the sources otherwise: its pixels may differ by one or two.)
RawImage scale(const RawImage& in, int w, int h, int d, GLenum type) {
  RawImage out{w, h, d, in.components, {}};
  out.values.assign(static_cast<std::size_t>(w) * h * d * in.components, 0.0);
  const auto spans = [](int from, int to) {
    // For output index i, the source indices it covers with their weights.
    std::vector<std::vector<std::pair<int, double>>> s(static_cast<std::size_t>(to));
    const double step = static_cast<double>(from) / to;
    for (int i = 0; i < to; ++i) {
      const double a = i * step, b = (i + 1) * step;
      for (int k = static_cast<int>(std::floor(a));
           k < std::min(from, static_cast<int>(std::ceil(b))); ++k) {
        const double weight = std::min(b, k + 1.0) - std::max(a, static_cast<double>(k));
        if (weight > 0) s[static_cast<std::size_t>(i)].push_back({k, weight / step});
      }
    }
    return s;
  };
  const auto sx = spans(in.width, w), sy = spans(in.height, h), sz = spans(in.depth, d);
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < in.components; ++c) {
          double sum = 0;
          for (const auto& [kz, wz] : sz[static_cast<std::size_t>(z)])
            for (const auto& [ky, wy] : sy[static_cast<std::size_t>(y)])
              for (const auto& [kx, wx] : sx[static_cast<std::size_t>(x)])
                sum += in.at(kx, ky, kz, c) * wx * wy * wz;
          out.at(x, y, z, c) = stored(type, sum);
        }
  return out;
}

// The next level: each side halved (a side of 1 stays), each texel the average of the 2, 4 or
// 8 it covers; integer types add half the count before dividing, as GLU's sample
// implementation does.
RawImage halve(const RawImage& in, GLenum type) {
  const int w = std::max(1, in.width / 2), h = std::max(1, in.height / 2),
            d = std::max(1, in.depth / 2);
  const int fx = in.width > 1 ? 2 : 1, fy = in.height > 1 ? 2 : 1, fz = in.depth > 1 ? 2 : 1;
  const int n = fx * fy * fz;
  RawImage out{w, h, d, in.components, {}};
  out.values.resize(static_cast<std::size_t>(w) * h * d * in.components);
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < in.components; ++c) {
          double sum = 0;
          for (int k = 0; k < fz; ++k)
            for (int j = 0; j < fy; ++j)
              for (int i = 0; i < fx; ++i) sum += in.at(fx * x + i, fy * y + j, fz * z + k, c);
          out.at(x, y, z, c) = type == GL_FLOAT ? sum / n : std::trunc((sum + n / 2) / n);
        }
  return out;
}

GLint check(GLenum format, GLenum type, int w, int h, int d) {
  if (w < 1 || h < 1 || d < 1) return GLU_INVALID_VALUE;
  if (components_of(format) == 0 || type_bytes(type) == 0) return GLU_INVALID_ENUM;
  return 0;
}

// The power of two nearest n as GLU's sample implementation takes it: n's highest bit, or the
// one above when the next bit is set too (n ≥ 1.5·2^k rounds up to 2^(k+1)).
int nearest_power(int n) {
  int p = 1;
  for (unsigned v = static_cast<unsigned>(n); v > 1; v >>= 1) {
    if (v == 3) return p * 4;
    p *= 2;
  }
  return p;
}

// Sends every level from `base` (of size w × h × d) to `top` of the chain, each halving the
// one before, through glTexImage with tight unpack modes, which are restored after; only
// levels in [first, last] are given to GL (the Levels forms).
void upload_chain(int dims, GLenum target, GLint internal, RawImage image, GLenum format,
                  GLenum type, int level0, int first, int last) {
  const StoreModes saved = unpack_modes();
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  const StoreModes tight{0, 0, 0, 0, 0, 1, GL_FALSE};
  std::vector<unsigned char> bytes;
  for (int level = level0;; ++level) {
    if (level >= first && level <= last) {
      bytes.assign(image.values.size() * static_cast<std::size_t>(type_bytes(type)), 0);
      write_image(tight, image, type, bytes.data());
      if (dims == 1)
        glTexImage1D(target, level, internal, image.width, 0, format, type, bytes.data());
      else if (dims == 2)
        glTexImage2D(target, level, internal, image.width, image.height, 0, format, type,
                     bytes.data());
      else
        glTexImage3D(target, level, internal, image.width, image.height, image.depth, 0, format,
                     type, bytes.data());
    }
    if ((image.width == 1 && image.height == 1 && image.depth == 1) || level >= last) break;
    image = halve(image, type);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, saved.row_length);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, saved.image_height);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, saved.skip_rows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, saved.skip_pixels);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, saved.skip_images);
  glPixelStorei(GL_UNPACK_ALIGNMENT, saved.alignment);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, saved.swap_bytes);
}

// The size the base level takes: each side the nearest power of two, halved while a proxy
// texture of that size does not fit (GLU's closest fit).
void closest_fit(int dims, GLenum target, GLint internal, GLenum format, GLenum type, int& w,
                 int& h, int& d) {
  w = nearest_power(w);
  h = dims >= 2 ? nearest_power(h) : 1;
  d = dims == 3 ? nearest_power(d) : 1;
  GLenum proxy = dims == 1   ? GL_PROXY_TEXTURE_1D
                 : dims == 3 ? GL_PROXY_TEXTURE_3D
                             : GL_PROXY_TEXTURE_2D;
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
    proxy = GL_PROXY_TEXTURE_CUBE_MAP;
  for (;;) {
    if (dims == 1)
      glTexImage1D(proxy, 0, internal, w, 0, format, type, nullptr);
    else if (dims == 2)
      glTexImage2D(proxy, 0, internal, w, h, 0, format, type, nullptr);
    else
      glTexImage3D(proxy, 0, internal, w, h, d, 0, format, type, nullptr);
    GLint fits = 0;
    glGetTexLevelParameteriv(proxy, 0, GL_TEXTURE_WIDTH, &fits);
    if (fits != 0 || (w == 1 && h == 1 && d == 1)) return;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
    d = std::max(1, d / 2);
  }
}

GLint build(int dims, GLenum target, GLint internal, GLsizei w, GLsizei h, GLsizei d, GLenum format,
            GLenum type, const void* data, int level0 = 0, int first = 0, int last = 1000,
            bool levels_form = false) {
  if (const GLint e = check(format, type, w, h, d)) return e;
  if (levels_form && (first < level0 || first > last || level0 < 0)) return GLU_INVALID_VALUE;
  RawImage image = read_image(unpack_modes(), w, h, d, format, type, data);
  if (!levels_form) {
    int fw = w, fh = h, fd = d;
    closest_fit(dims, target, internal, format, type, fw, fh, fd);
    if (fw != w || fh != h || fd != d) image = scale(image, fw, fh, fd, type);
  }
  upload_chain(dims, target, internal, std::move(image), format, type, level0, first, last);
  return 0;
}

}  // namespace

extern "C" {

GLint gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void* dataIn,
                    GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (components_of(format) == 0 || type_bytes(typeIn) == 0 || type_bytes(typeOut) == 0)
    return GLU_INVALID_ENUM;
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  RawImage in = read_image(unpack_modes(), wIn, hIn, 1, format, typeIn, dataIn);
  // Between types, values keep their place in [0, 1] (floats as they are).
  if (typeIn != typeOut) {
    const auto range = [](GLenum t) {
      switch (t) {
        case GL_UNSIGNED_BYTE:
          return 255.0;
        case GL_BYTE:
          return 127.0;
        case GL_UNSIGNED_SHORT:
          return 65535.0;
        case GL_SHORT:
          return 32767.0;
        case GL_UNSIGNED_INT:
          return 4294967295.0;
        case GL_INT:
          return 2147483647.0;
        default:
          return 1.0;
      }
    };
    for (double& v : in.values) v = v / range(typeIn) * range(typeOut);
  }
  RawImage out = scale(in, wOut, hOut, 1, typeOut);
  write_image(pack_modes(), out, typeOut, dataOut);
  return 0;
}

GLint gluBuild1DMipmaps(GLenum target, GLint internal, GLsizei width, GLenum format, GLenum type,
                        const void* data) {
  return build(1, target, internal, width, 1, 1, format, type, data);
}

GLint gluBuild2DMipmaps(GLenum target, GLint internal, GLsizei width, GLsizei height, GLenum format,
                        GLenum type, const void* data) {
  return build(2, target, internal, width, height, 1, format, type, data);
}

GLint gluBuild3DMipmaps(GLenum target, GLint internal, GLsizei width, GLsizei height, GLsizei depth,
                        GLenum format, GLenum type, const void* data) {
  return build(3, target, internal, width, height, depth, format, type, data);
}

GLint gluBuild1DMipmapLevels(GLenum target, GLint internal, GLsizei width, GLenum format,
                             GLenum type, GLint level, GLint base, GLint max, const void* data) {
  return build(1, target, internal, width, 1, 1, format, type, data, level, base, max, true);
}

GLint gluBuild2DMipmapLevels(GLenum target, GLint internal, GLsizei width, GLsizei height,
                             GLenum format, GLenum type, GLint level, GLint base, GLint max,
                             const void* data) {
  return build(2, target, internal, width, height, 1, format, type, data, level, base, max, true);
}

GLint gluBuild3DMipmapLevels(GLenum target, GLint internal, GLsizei width, GLsizei height,
                             GLsizei depth, GLenum format, GLenum type, GLint level, GLint base,
                             GLint max, const void* data) {
  return build(3, target, internal, width, height, depth, format, type, data, level, base, max,
               true);
}

}  // extern "C"
