// The OSMesa API (GL/osmesa.h): contexts that draw into the caller's memory, as Mesa's
// off-screen library has them. A context draws into a Facet framebuffer of the buffer's size;
// OSMesaMakeCurrent reads the client's buffer into it, and glFlush, glFinish, a switch to
// another context or buffer, OSMesaGetColorBuffer and OSMesaDestroyContext write it back in the
// buffer's format, type, row length and row order. (Mesa draws into the buffer itself, so a
// program that reads the buffer without flushing first sees its drawing there and not here; GL
// makes no promise before glFinish either.)
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "entry.hpp"
#include "facet/core/image_limits.hpp"

namespace {

using facet::gl::Context;

// The largest surface OSMesa accepts (OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT).
constexpr int kMaxSize = 16384;

bool valid_format(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565:
      return true;
    default:
      return false;
  }
}

// Each format's channels in memory order, as indices into (r, g, b, a).
int channels(GLenum format, int order[4]) {
  auto set = [order](int a, int b, int c, int d) {
    order[0] = a, order[1] = b, order[2] = c, order[3] = d;
  };
  switch (format) {
    case OSMESA_BGRA:
      set(2, 1, 0, 3);
      return 4;
    case OSMESA_ARGB:
      set(3, 0, 1, 2);
      return 4;
    case OSMESA_RGB:
      set(0, 1, 2, -1);
      return 3;
    case OSMESA_BGR:
      set(2, 1, 0, -1);
      return 3;
    default:
      set(0, 1, 2, 3);
      return 4;
  }
}

}  // namespace

// The context behind an OSMesaContext handle (the header's incomplete struct).
struct osmesa_context {
  osmesa_context(GLenum f, const facet::gl::SurfaceConfig& config) : gl(config), format(f) {
    gl.set_presenter([this](Context&) { write_back(); });
  }

  // The client's buffer, as OSMesaMakeCurrent gave it.
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  int width = 0, height = 0;
  int row_length = 0;  // OSMESA_ROW_LENGTH, in pixels; 0: the width
  bool y_up = true;    // OSMESA_Y_UP: row 0 of the buffer is the bottom row

  facet::gl::Context gl;
  GLenum format;
  std::vector<std::uint8_t> depth_copy;  // OSMesaGetDepthBuffer's

  int stride_pixels() const { return row_length > 0 ? row_length : width; }
  std::size_t pixel_bytes() const {
    int order[4];
    const int n = format == OSMESA_RGB_565 ? 1 : channels(format, order);
    switch (type) {
      case GL_FLOAT:
        return static_cast<std::size_t>(n) * 4;
      case GL_UNSIGNED_SHORT:
        return static_cast<std::size_t>(n) * 2;
      case GL_UNSIGNED_SHORT_5_6_5:
        return 2;
      default:
        return static_cast<std::size_t>(n);
    }
  }
  // The address of pixel (x, y) of the buffer, y counted from the bottom.
  unsigned char* address(int x, int y) const {
    const int row = y_up ? y : height - 1 - y;
    return static_cast<unsigned char*>(buffer) +
           (static_cast<std::size_t>(row) * static_cast<std::size_t>(stride_pixels()) +
            static_cast<std::size_t>(x)) *
               pixel_bytes();
  }

  // Pixel p of the buffer as floats in [0, 1] (or any value, for GL_FLOAT), and back.
  glm::vec4 load(const unsigned char* p) const {
    if (type == GL_UNSIGNED_SHORT_5_6_5) {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return {static_cast<float>(v >> 11) / 31.0f, static_cast<float>((v >> 5) & 63) / 63.0f,
              static_cast<float>(v & 31) / 31.0f, 1.0f};
    }
    int order[4];
    const int n = channels(format, order);
    glm::vec4 c(0, 0, 0, 1);
    for (int k = 0; k < n; ++k) {
      float v;
      if (type == GL_FLOAT) {
        std::memcpy(&v, p + 4 * k, 4);
      } else if (type == GL_UNSIGNED_SHORT) {
        std::uint16_t s;
        std::memcpy(&s, p + 2 * k, 2);
        v = static_cast<float>(s) / 65535.0f;
      } else {
        v = static_cast<float>(p[k]) / 255.0f;
      }
      c[order[k]] = v;
    }
    return c;
  }
  void store(const glm::vec4& c, unsigned char* p) const {
    auto unorm = [](float v, float max) {
      return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * max + 0.5f);
    };
    if (type == GL_UNSIGNED_SHORT_5_6_5) {
      const auto v =
          static_cast<std::uint16_t>(unorm(c.r, 31) << 11 | unorm(c.g, 63) << 5 | unorm(c.b, 31));
      std::memcpy(p, &v, 2);
      return;
    }
    int order[4];
    const int n = channels(format, order);
    for (int k = 0; k < n; ++k) {
      const float v = c[order[k]];
      if (type == GL_FLOAT) {
        std::memcpy(p + 4 * k, &v, 4);
      } else if (type == GL_UNSIGNED_SHORT) {
        const auto s = static_cast<std::uint16_t>(unorm(v, 65535));
        std::memcpy(p + 2 * k, &s, 2);
      } else {
        p[k] = static_cast<std::uint8_t>(unorm(v, 255));
      }
    }
  }

  // The client's buffer into the framebuffer (OSMesaMakeCurrent), and back (the presenter).
  // 8-bit RGBA in the client's format, byte for byte: OSMESA_RGBA is the framebuffer's own
  // layout, so its rows are copied whole.
  bool bytes_only() const { return type == GL_UNSIGNED_BYTE && format != OSMESA_RGB_565; }

  void read_in() {
    facet::pipeline::Framebuffer& fb = gl.surface();
    int order[4];
    const int n = channels(format, order);
    if (bytes_only()) {
      facet::ImageRgba8& image = fb.color();
      for (int y = 0; y < height; ++y) {
        const unsigned char* p = address(0, y);
        facet::Rgba8* row = image.row(y).data();
        if (format == OSMESA_RGBA) {
          std::memcpy(row, p, static_cast<std::size_t>(width) * 4);
          continue;
        }
        for (int x = 0; x < width; ++x, p += n) {
          std::uint8_t rgba[4] = {0, 0, 0, 255};
          for (int k = 0; k < n; ++k) rgba[order[k]] = p[k];
          row[x] = {rgba[0], rgba[1], rgba[2], rgba[3]};
        }
      }
      return;
    }
    const bool rgba8 = fb.color_format(0) == facet::pipeline::ColorFormat::kRgba8;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const glm::vec4 c = load(address(x, y));
        if (rgba8)
          fb.color()(x, y) = facet::pipeline::to_rgba8(c);
        else
          fb.color_f32()(x, y) = c;
      }
    }
  }

  void write_back() {
    if (buffer == nullptr) return;
    facet::pipeline::Framebuffer& fb = gl.surface();
    const bool rgba8 = fb.color_format(0) == facet::pipeline::ColorFormat::kRgba8;
    int order[4];
    const int n = channels(format, order);
    if (rgba8 && bytes_only()) {
      const facet::ImageRgba8& image = fb.color();
      for (int y = 0; y < height; ++y) {
        unsigned char* p = address(0, y);
        const facet::Rgba8* row = image.row(y).data();
        if (format == OSMESA_RGBA) {
          std::memcpy(p, row, static_cast<std::size_t>(width) * 4);
          continue;
        }
        for (int x = 0; x < width; ++x, p += n) {
          const std::uint8_t rgba[4] = {row[x].r, row[x].g, row[x].b, row[x].a};
          for (int k = 0; k < n; ++k) p[k] = rgba[order[k]];
        }
      }
      return;
    }
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const glm::vec4 c =
            rgba8 ? facet::pipeline::to_vec4(fb.color()(x, y)) : fb.color_f32()(x, y);
        store(c, address(x, y));
      }
    }
  }
};

namespace {

thread_local osmesa_context* t_osmesa = nullptr;

// The OSMesa context current on this thread: the last one made current here, while its GL
// context still is (a window's context made current since, window_system.hpp, displaces it).
osmesa_context* current_osmesa() {
  return t_osmesa != nullptr && facet::gl::current_context() == &t_osmesa->gl ? t_osmesa : nullptr;
}

OSMesaContext create(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits) {
  if (!valid_format(format)) return nullptr;
  facet::gl::SurfaceConfig config;
  // Mesa's choices: a depth request up to 24 bits gets 24, more gets 32; any stencil 8; any
  // accumulation 16.
  config.depth_bits = depth_bits <= 0 ? 0 : depth_bits <= 24 ? 24 : 32;
  config.stencil_bits = stencil_bits > 0 ? 8 : 0;
  config.accum_bits = accum_bits > 0 ? 16 : 0;
  config.double_buffered = false;
  try {
    return new osmesa_context(format, config);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

extern "C" {

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext) {
  return create(format, 24, 8, 0);
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depth_bits, GLint stencil_bits,
                                     GLint accum_bits, OSMesaContext) {
  return create(format, depth_bits, stencil_bits, accum_bits);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attribs, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  int depth = 0, stencil = 0, accum = 0, major = 1, minor = 0;
  int profile = OSMESA_COMPAT_PROFILE;
  for (const int* a = attribs; a != nullptr && a[0] != 0; a += 2) {
    switch (a[0]) {
      case OSMESA_FORMAT:
        format = static_cast<GLenum>(a[1]);
        break;
      case OSMESA_DEPTH_BITS:
        depth = a[1];
        break;
      case OSMESA_STENCIL_BITS:
        stencil = a[1];
        break;
      case OSMESA_ACCUM_BITS:
        accum = a[1];
        break;
      case OSMESA_PROFILE:
        profile = a[1];
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        major = a[1];
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        minor = a[1];
        break;
      default:
        return nullptr;  // an unknown attribute, as Mesa refuses it
    }
  }
  // Facet's GL is 1.5 with the compatibility profile's state: a later version or the core
  // profile is refused (the GLSL issue brings them).
  if (profile != OSMESA_COMPAT_PROFILE && profile != OSMESA_CORE_PROFILE) return nullptr;
  if (profile == OSMESA_CORE_PROFILE || major > 1 || (major == 1 && minor > 5)) return nullptr;
  return create(format, depth, stencil, accum);
}

void OSMesaDestroyContext(OSMesaContext ctx) {
  if (ctx == nullptr) return;
  if (t_osmesa == ctx) t_osmesa = nullptr;
  delete ctx;  // (no longer current, where it was: ~Context)
}

GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                            GLsizei height) {
  if (ctx == nullptr || buffer == nullptr || width < 1 || height < 1 || width > kMaxSize ||
      height > kMaxSize)
    return GL_FALSE;
  const bool ok = ctx->format == OSMESA_RGB_565
                      ? type == GL_UNSIGNED_SHORT_5_6_5
                      : type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_FLOAT;
  if (!ok) return GL_FALSE;
  // What the context being left drew goes to its buffer first.
  if (osmesa_context* left = current_osmesa(); left != nullptr && left->gl.has_surface())
    left->write_back();
  try {
    ctx->gl.bind_surface(width, height,
                         type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT_5_6_5
                             ? facet::pipeline::ColorFormat::kRgba8
                             : facet::pipeline::ColorFormat::kRgba32F);
  } catch (...) {
    return GL_FALSE;
  }
  ctx->buffer = buffer;
  ctx->type = type;
  ctx->width = width;
  ctx->height = height;
  ctx->read_in();
  t_osmesa = ctx;
  facet::gl::make_current(&ctx->gl);
  return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext() {
  return current_osmesa();
}

void OSMesaPixelStore(GLint pname, GLint value) {
  osmesa_context* c = current_osmesa();
  if (c == nullptr) return;
  c->gl.set_function("OSMesaPixelStore");
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) {
        c->gl.error(GL_INVALID_VALUE, "the row length is negative");
        break;
      }
      c->write_back();
      c->row_length = value;
      break;
    case OSMESA_Y_UP:
      c->write_back();
      c->y_up = value != 0;
      break;
    default:
      c->gl.invalid_enum("pname", static_cast<GLenum>(pname));
      break;
  }
  c->gl.set_function("");
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
  osmesa_context* c = current_osmesa();
  switch (pname) {
    case OSMESA_WIDTH:
      *value = c ? c->width : 0;
      return;
    case OSMESA_HEIGHT:
      *value = c ? c->height : 0;
      return;
    case OSMESA_FORMAT:
      *value = c ? static_cast<GLint>(c->format) : 0;
      return;
    case OSMESA_TYPE:
      *value = c ? static_cast<GLint>(c->type) : 0;
      return;
    case OSMESA_ROW_LENGTH:
      *value = c ? c->row_length : 0;
      return;
    case OSMESA_Y_UP:
      *value = c ? c->y_up : 0;
      return;
    case OSMESA_MAX_WIDTH:
      *value = kMaxSize;
      return;
    case OSMESA_MAX_HEIGHT:
      *value = kMaxSize;
      return;
    default:
      if (c != nullptr) {
        c->gl.set_function("OSMesaGetIntegerv");
        c->gl.invalid_enum("pname", static_cast<GLenum>(pname));
        c->gl.set_function("");
      }
      return;
  }
}

// The depth buffer as unsigned integers of 4 bytes, d · (2²⁴ − 1) for a 24-bit buffer and
// d · (2³² − 1) for a 32-bit one; a copy made at this call.
GLboolean OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytes_per_value,
                               void** buffer) {
  if (c == nullptr || !c->gl.has_surface() || c->gl.config().depth_bits == 0) {
    *width = *height = *bytes_per_value = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  const facet::DepthImage& depth = c->gl.surface().depth();
  const int bits = c->gl.config().depth_bits;
  const int bytes = 4;
  const double max = bits == 24 ? 16777215.0 : 4294967295.0;
  c->depth_copy.resize(static_cast<std::size_t>(depth.width()) * depth.height() * bytes);
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const double d = std::clamp(static_cast<double>(depth(x, y)), 0.0, 1.0) * max + 0.5;
      unsigned char* p =
          c->depth_copy.data() + (static_cast<std::size_t>(y) * depth.width() + x) * bytes;
      const auto v = static_cast<std::uint32_t>(std::min(d, max));
      std::memcpy(p, &v, 4);
    }
  }
  *width = depth.width();
  *height = depth.height();
  *bytes_per_value = bytes;
  *buffer = c->depth_copy.data();
  return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                               void** buffer) {
  if (c == nullptr || c->buffer == nullptr) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  c->write_back();
  *width = c->width;
  *height = c->height;
  *format = static_cast<GLint>(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

// Any GL or OSMesa entry point the library exports, by name: looked up in the library itself,
// so every function it has is found and no list is kept by hand.
OSMESAproc OSMesaGetProcAddress(const char* name) {
  if (name == nullptr || (std::strncmp(name, "gl", 2) != 0 && std::strncmp(name, "OSMesa", 6) != 0))
    return nullptr;
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&OSMesaGetProcAddress), &info) == 0) return nullptr;
  void* self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  if (self == nullptr) return nullptr;
  void* fn = dlsym(self, name);
  dlclose(self);
  return reinterpret_cast<OSMESAproc>(fn);
}

}  // extern "C"
