// The histogram and minmax (GL 1.5 §3.6.3, §3.6.5, ARB_imaging): glHistogram with its proxy,
// glResetHistogram, glGetHistogram, glGetHistogramParameter, glMinmax, glResetMinmax,
// glGetMinmax and glGetMinmaxParameter. Both count the pixels that reach the end of the pixel
// transfer (imaging.hpp); a histogram's counts are returned as the values of a pixel type
// (GL_UNSIGNED_INT: the counts themselves), minmax's least and greatest values as two pixels.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

void histogram(Context& c, GLenum target, GLsizei width, GLenum internal, bool sink) {
  if (target != GL_HISTOGRAM && target != GL_PROXY_HISTOGRAM)
    return c.invalid_enum("target", target);
  const bool proxy = target == GL_PROXY_HISTOGRAM;
  if (width < 0 || (width & (width - 1)) != 0)
    return c.error(GL_INVALID_VALUE, "width is not zero or a power of two");
  const auto base = imaging_base_format(internal, false);
  if (!base) return c.invalid_enum("internalformat", internal);
  Histogram& h = proxy ? c.imaging.proxy_histogram : c.imaging.histogram;
  if (width > kMaxHistogramWidth) {
    if (proxy) {
      h = Histogram{};
      h.internal_format = 0;
      return;
    }
    return c.error(GL_TABLE_TOO_LARGE, "the histogram is wider than 4096 entries");
  }
  h.internal_format = internal;
  h.base = *base;
  h.width = width;
  h.sink = sink;
  h.counts.assign(proxy ? 0 : static_cast<std::size_t>(width), {});
}

std::vector<float> histogram_parameters(Context& c, GLenum target, GLenum pname) {
  if (target != GL_HISTOGRAM && target != GL_PROXY_HISTOGRAM)
    return c.invalid_enum("target", target), std::vector<float>{};
  const Histogram& h =
      target == GL_PROXY_HISTOGRAM ? c.imaging.proxy_histogram : c.imaging.histogram;
  // Counts are 32 bits, for each component of the format.
  const auto size = [&](bool has) { return std::vector<float>{h.width > 0 && has ? 32.0f : 0.0f}; };
  const bool rgb = h.base == GL_RGB || h.base == GL_RGBA;
  const bool alpha = h.base == GL_ALPHA || h.base == GL_LUMINANCE_ALPHA || h.base == GL_RGBA;
  const bool luminance = h.base == GL_LUMINANCE || h.base == GL_LUMINANCE_ALPHA;
  switch (pname) {
    case GL_HISTOGRAM_WIDTH:
      return {static_cast<float>(h.width)};
    case GL_HISTOGRAM_FORMAT:
      return {static_cast<float>(h.internal_format)};
    case GL_HISTOGRAM_RED_SIZE:
    case GL_HISTOGRAM_GREEN_SIZE:
    case GL_HISTOGRAM_BLUE_SIZE:
      return size(rgb);
    case GL_HISTOGRAM_ALPHA_SIZE:
      return size(alpha);
    case GL_HISTOGRAM_LUMINANCE_SIZE:
      return size(luminance);
    case GL_HISTOGRAM_SINK:
      return {h.sink ? 1.0f : 0.0f};
    default:
      break;
  }
  c.invalid_enum("pname", pname);
  return {};
}

// Packs counts or values as `type`: for integer types the numbers themselves (clamped to the
// type's range), for GL_FLOAT as floats; through the pack modes.
void pack_values(const Context& c, int w, GLenum format, GLenum type,
                 const std::vector<glm::vec4>& values, unsigned char* out) {
  const FormatLayout layout = *color_format(format);
  const PixelType t = *pixel_type(type);
  const PixelLayout pack(c.pack, w, 1, pixel_bytes(t, layout.count));
  for (int i = 0; i < w; ++i) {
    const glm::vec4& v = values[static_cast<std::size_t>(i)];
    unsigned char* p = out + pack.at(i, 0);
    if (t.packed || t.is_float) {
      // Packed types and floats take the values as colours (floats unclamped).
      pack_color(t, layout, v, c.pack.swap_bytes, p);
      continue;
    }
    // (Counts beyond the type's range are clamped to it.)
    const double most = type == GL_UNSIGNED_BYTE    ? 255.0
                        : type == GL_BYTE           ? 127.0
                        : type == GL_UNSIGNED_SHORT ? 65535.0
                        : type == GL_SHORT          ? 32767.0
                        : type == GL_INT            ? 2147483647.0
                                                    : 4294967295.0;
    for (int k = 0; k < layout.count; ++k) {
      const int comp = layout.component[k];
      const double value =
          std::min(static_cast<double>(comp < 0 ? v.r + v.g + v.b : v[comp]), most);
      store_component(type, value, true, p + static_cast<std::size_t>(k * t.bytes));
      if (c.pack.swap_bytes) std::reverse(p + k * t.bytes, p + (k + 1) * t.bytes);
    }
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glHistogram(GLenum target, GLsizei width, GLenum internalformat, GLboolean sink) {
  const auto run = [=](Context& c) { gl::histogram(c, target, width, internalformat, sink != 0); };
  // A proxy's is not compiled into display lists (GL 1.5 §5.4).
  if (target == GL_PROXY_HISTOGRAM)
    entry::immediate("glHistogram", run);
  else
    entry::command("glHistogram", run);
}

void glResetHistogram(GLenum target) {
  entry::command("glResetHistogram", [=](Context& c) {
    if (target != GL_HISTOGRAM) return c.invalid_enum("target", target);
    auto& counts = c.imaging.histogram.counts;
    std::fill(counts.begin(), counts.end(), std::array<std::uint32_t, 4>{});
  });
}

void glGetHistogram(GLenum target, GLboolean reset, GLenum format, GLenum type, GLvoid* values) {
  entry::immediate("glGetHistogram", [=](Context& c) {
    if (target != GL_HISTOGRAM) return c.invalid_enum("target", target);
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::Histogram& h = c.imaging.histogram;
    if (h.width > 0 && values != nullptr) {
      std::vector<glm::vec4> counts(h.counts.size());
      for (std::size_t i = 0; i < counts.size(); ++i) {
        const auto& n = h.counts[i];
        counts[i] = gl::returned_color(
            h.base, glm::vec4(static_cast<float>(n[0]), static_cast<float>(n[1]),
                              static_cast<float>(n[2]), static_cast<float>(n[3])));
        if (h.base == GL_LUMINANCE || h.base == GL_RGB) counts[i].a = 0;  // no alpha counts
      }
      gl::pack_values(c, h.width, format, type, counts, static_cast<unsigned char*>(values));
    }
    if (reset != 0) std::fill(h.counts.begin(), h.counts.end(), std::array<std::uint32_t, 4>{});
  });
}

void glGetHistogramParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetHistogramParameterfv", [=](Context& c) {
    entry::write_values(gl::histogram_parameters(c, target, pname), params);
  });
}

void glGetHistogramParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetHistogramParameteriv", [=](Context& c) {
    entry::write_values(gl::histogram_parameters(c, target, pname), params);
  });
}

void glMinmax(GLenum target, GLenum internalformat, GLboolean sink) {
  entry::command("glMinmax", [=](Context& c) {
    if (target != GL_MINMAX) return c.invalid_enum("target", target);
    const auto base = gl::imaging_base_format(internalformat, false);
    if (!base) return c.invalid_enum("internalformat", internalformat);
    gl::Minmax& m = c.imaging.minmax;
    m.internal_format = internalformat;
    m.base = *base;
    m.sink = sink != 0;
    m.reset();
  });
}

void glResetMinmax(GLenum target) {
  entry::command("glResetMinmax", [=](Context& c) {
    if (target != GL_MINMAX) return c.invalid_enum("target", target);
    c.imaging.minmax.reset();
  });
}

void glGetMinmax(GLenum target, GLboolean reset, GLenum format, GLenum type, GLvoid* values) {
  entry::immediate("glGetMinmax", [=](Context& c) {
    if (target != GL_MINMAX) return c.invalid_enum("target", target);
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::Minmax& m = c.imaging.minmax;
    if (values != nullptr) {
      const std::vector<glm::vec4> two = {gl::returned_color(m.base, m.min),
                                          gl::returned_color(m.base, m.max)};
      gl::pack_colors(c.pack, 2, 1, format, type, two, static_cast<unsigned char*>(values));
    }
    if (reset != 0) m.reset();
  });
}

void glGetMinmaxParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetMinmaxParameterfv", [=](Context& c) {
    if (target != GL_MINMAX) return c.invalid_enum("target", target);
    if (pname == GL_MINMAX_FORMAT)
      *params = static_cast<GLfloat>(c.imaging.minmax.internal_format);
    else if (pname == GL_MINMAX_SINK)
      *params = c.imaging.minmax.sink ? 1.0f : 0.0f;
    else
      c.invalid_enum("pname", pname);
  });
}

void glGetMinmaxParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetMinmaxParameteriv", [=](Context& c) {
    if (target != GL_MINMAX) return c.invalid_enum("target", target);
    if (pname == GL_MINMAX_FORMAT)
      *params = static_cast<GLint>(c.imaging.minmax.internal_format);
    else if (pname == GL_MINMAX_SINK)
      *params = c.imaging.minmax.sink ? 1 : 0;
    else
      c.invalid_enum("pname", pname);
  });
}

}  // extern "C"
