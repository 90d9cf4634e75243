// Convolution filters (GL 1.5 §3.6.3, ARB_imaging): glConvolutionFilter1D and 2D,
// glSeparableFilter2D, glCopyConvolutionFilter1D and 2D, glConvolutionParameter,
// glGetConvolutionFilter, glGetSeparableFilter and glGetConvolutionParameter. A filter's
// values are its pixels unpacked (or read from the framebuffer) without the pixel transfer,
// scaled and biased by the filter's parameters and not clamped (imaging.hpp convolves).
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

std::optional<FilterKind> filter_target(GLenum target) {
  switch (target) {
    case GL_CONVOLUTION_1D:
      return FilterKind::k1D;
    case GL_CONVOLUTION_2D:
      return FilterKind::k2D;
    case GL_SEPARABLE_2D:
      return FilterKind::kSeparable;
    default:
      return std::nullopt;
  }
}

// Defines the filter of `kind` (checked against `expected`): w × h values (and for a separable
// filter a row of w and a column of h), scaled and biased by the filter's parameters.
void define_filter(Context& c, GLenum target, FilterKind expected, GLenum internal, GLsizei w,
                   GLsizei h, const std::vector<glm::vec4>* values,
                   const std::vector<glm::vec4>* column) {
  const auto kind = filter_target(target);
  if (!kind || *kind != expected) return c.invalid_enum("target", target);
  const auto base = imaging_base_format(internal);
  if (!base) return c.invalid_enum("internalformat", internal);
  if (w < 0 || w > kMaxConvolutionWidth)
    return c.error(GL_INVALID_VALUE, "width is outside [0, GL_MAX_CONVOLUTION_WIDTH]");
  if (h < 0 || h > kMaxConvolutionHeight)
    return c.error(GL_INVALID_VALUE, "height is outside [0, GL_MAX_CONVOLUTION_HEIGHT]");
  const FilterModes& m = c.pixel_transfer.imaging.filters[static_cast<std::size_t>(*kind)];
  const auto scaled = [&](const std::vector<glm::vec4>* v, std::size_t n) {
    std::vector<glm::vec4> out(n, glm::vec4(0));
    if (v != nullptr)
      for (std::size_t i = 0; i < n && i < v->size(); ++i) out[i] = (*v)[i] * m.scale + m.bias;
    return out;
  };
  ConvolutionFilter& f = c.imaging.filters[static_cast<std::size_t>(*kind)];
  f.internal_format = internal;
  f.base = *base;
  f.width = w;
  f.height = h;
  const bool separable = *kind == FilterKind::kSeparable;
  f.values =
      scaled(values, static_cast<std::size_t>(w) * static_cast<std::size_t>(separable ? 1 : h));
  f.column = separable ? scaled(column, static_cast<std::size_t>(h)) : std::vector<glm::vec4>{};
}

// glConvolutionParameter: the border mode (any form), or with a vector form the border colour,
// the filter scale or the filter bias. `normalized`: an integer border colour, mapped from the
// integers' range onto [−1, 1].
void filter_parameter(Context& c, GLenum target, GLenum pname, const float* v, bool vector,
                      bool integer) {
  const auto kind = filter_target(target);
  if (!kind) return c.invalid_enum("target", target);
  FilterModes& m = c.pixel_transfer.imaging.filters[static_cast<std::size_t>(*kind)];
  const glm::vec4 four = vector ? glm::vec4(v[0], v[1], v[2], v[3]) : glm::vec4(0);
  switch (pname) {
    case GL_CONVOLUTION_BORDER_MODE: {
      const auto mode = static_cast<GLenum>(v[0]);
      if (mode != GL_REDUCE && mode != GL_CONSTANT_BORDER && mode != GL_REPLICATE_BORDER)
        return c.invalid_enum("border mode", mode);
      m.border_mode = mode;
      return;
    }
    case GL_CONVOLUTION_BORDER_COLOR:
      if (!vector) break;
      m.border_color = integer ? (2.0f * four + 1.0f) / 4294967295.0f : four;
      return;
    case GL_CONVOLUTION_FILTER_SCALE:
      if (!vector) break;
      m.scale = four;
      return;
    case GL_CONVOLUTION_FILTER_BIAS:
      if (!vector) break;
      m.bias = four;
      return;
    default:
      break;
  }
  c.invalid_enum("pname", pname);
}

// glGetConvolutionParameter's values; empty after the error.
std::vector<float> filter_parameters(Context& c, GLenum target, GLenum pname) {
  const auto kind = filter_target(target);
  if (!kind) return c.invalid_enum("target", target), std::vector<float>{};
  const FilterModes& m = c.pixel_transfer.imaging.filters[static_cast<std::size_t>(*kind)];
  const ConvolutionFilter& f = c.imaging.filters[static_cast<std::size_t>(*kind)];
  const auto four = [](const glm::vec4& v) { return std::vector<float>{v.r, v.g, v.b, v.a}; };
  switch (pname) {
    case GL_CONVOLUTION_BORDER_MODE:
      return {static_cast<float>(m.border_mode)};
    case GL_CONVOLUTION_BORDER_COLOR:
      return four(m.border_color);
    case GL_CONVOLUTION_FILTER_SCALE:
      return four(m.scale);
    case GL_CONVOLUTION_FILTER_BIAS:
      return four(m.bias);
    case GL_CONVOLUTION_FORMAT:
      return {static_cast<float>(f.internal_format)};
    case GL_CONVOLUTION_WIDTH:
      return {static_cast<float>(f.width)};
    case GL_CONVOLUTION_HEIGHT:
      if (*kind == FilterKind::k1D) break;
      return {static_cast<float>(f.height)};
    case GL_MAX_CONVOLUTION_WIDTH:
      return {static_cast<float>(kMaxConvolutionWidth)};
    case GL_MAX_CONVOLUTION_HEIGHT:
      if (*kind == FilterKind::k1D) break;
      return {static_cast<float>(kMaxConvolutionHeight)};
    default:
      break;
  }
  c.invalid_enum("pname", pname);
  return {};
}

// (The vector forms read four values for the colour, scale and bias, one for the others.)
int parameter_count(GLenum pname) {
  return pname == GL_CONVOLUTION_BORDER_COLOR || pname == GL_CONVOLUTION_FILTER_SCALE ||
                 pname == GL_CONVOLUTION_FILTER_BIAS
             ? 4
             : 1;
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
using facet::gl::FilterKind;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glConvolutionFilter1D(GLenum target, GLenum internalformat, GLsizei width, GLenum format,
                           GLenum type, const GLvoid* image) {
  const auto values = gl::unpack_colors_now(width, 1, format, type, image);
  entry::command("glConvolutionFilter1D", [=](Context& c) {
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::define_filter(c, target, FilterKind::k1D, internalformat, width, 1, values.get(), nullptr);
  });
}

void glConvolutionFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height,
                           GLenum format, GLenum type, const GLvoid* image) {
  const auto values = gl::unpack_colors_now(width, height, format, type, image);
  entry::command("glConvolutionFilter2D", [=](Context& c) {
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::define_filter(c, target, FilterKind::k2D, internalformat, width, height, values.get(),
                      nullptr);
  });
}

void glSeparableFilter2D(GLenum target, GLenum internalformat, GLsizei width, GLsizei height,
                         GLenum format, GLenum type, const GLvoid* row, const GLvoid* column) {
  const auto r = gl::unpack_colors_now(width, 1, format, type, row);
  const auto col = gl::unpack_colors_now(height, 1, format, type, column);
  entry::command("glSeparableFilter2D", [=](Context& c) {
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::define_filter(c, target, FilterKind::kSeparable, internalformat, width, height, r.get(),
                      col.get());
  });
}

void glCopyConvolutionFilter1D(GLenum target, GLenum internalformat, GLint x, GLint y,
                               GLsizei width) {
  entry::command("glCopyConvolutionFilter1D", [=](Context& c) {
    const bool fits = width > 0 && width <= gl::kMaxConvolutionWidth;
    const std::vector<glm::vec4> v =
        fits ? c.read_colors(x, y, width, 1) : std::vector<glm::vec4>{};
    gl::define_filter(c, target, FilterKind::k1D, internalformat, width, 1, &v, nullptr);
  });
}

void glCopyConvolutionFilter2D(GLenum target, GLenum internalformat, GLint x, GLint y,
                               GLsizei width, GLsizei height) {
  entry::command("glCopyConvolutionFilter2D", [=](Context& c) {
    const bool fits = width > 0 && width <= gl::kMaxConvolutionWidth && height > 0 &&
                      height <= gl::kMaxConvolutionHeight;
    const std::vector<glm::vec4> v =
        fits ? c.read_colors(x, y, width, height) : std::vector<glm::vec4>{};
    gl::define_filter(c, target, FilterKind::k2D, internalformat, width, height, &v, nullptr);
  });
}

void glConvolutionParameterf(GLenum target, GLenum pname, GLfloat param) {
  entry::command("glConvolutionParameterf",
                 [=](Context& c) { gl::filter_parameter(c, target, pname, &param, false, false); });
}

void glConvolutionParameteri(GLenum target, GLenum pname, GLint param) {
  const auto v = static_cast<float>(param);
  entry::command("glConvolutionParameteri",
                 [=](Context& c) { gl::filter_parameter(c, target, pname, &v, false, true); });
}

void glConvolutionParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  std::array<float, 4> v{};
  std::copy(params, params + gl::parameter_count(pname), v.begin());
  entry::command("glConvolutionParameterfv", [=](Context& c) {
    gl::filter_parameter(c, target, pname, v.data(), true, false);
  });
}

void glConvolutionParameteriv(GLenum target, GLenum pname, const GLint* params) {
  std::array<float, 4> v{};
  for (int k = 0; k < gl::parameter_count(pname); ++k)
    v[static_cast<std::size_t>(k)] = static_cast<float>(params[k]);
  // Only the border colour is normalized; the scale and bias are values.
  const bool normalized = pname == GL_CONVOLUTION_BORDER_COLOR;
  entry::command("glConvolutionParameteriv", [=](Context& c) {
    gl::filter_parameter(c, target, pname, v.data(), true, normalized);
  });
}

void glGetConvolutionFilter(GLenum target, GLenum format, GLenum type, GLvoid* image) {
  entry::immediate("glGetConvolutionFilter", [=](Context& c) {
    const auto kind = gl::filter_target(target);
    if (!kind || *kind == FilterKind::kSeparable) return c.invalid_enum("target", target);
    if (!gl::color_pixels_ok(c, format, type)) return;
    const gl::ConvolutionFilter& f = c.imaging.filters[static_cast<std::size_t>(*kind)];
    if (f.width == 0 || image == nullptr) return;
    gl::pack_colors(c.pack, f.width, *kind == FilterKind::k1D ? 1 : f.height, format, type,
                    gl::returned_colors(f.base, f.values), static_cast<unsigned char*>(image));
  });
}

void glGetSeparableFilter(GLenum target, GLenum format, GLenum type, GLvoid* row, GLvoid* column,
                          GLvoid*) {
  entry::immediate("glGetSeparableFilter", [=](Context& c) {
    if (target != GL_SEPARABLE_2D) return c.invalid_enum("target", target);
    if (!gl::color_pixels_ok(c, format, type)) return;
    const gl::ConvolutionFilter& f =
        c.imaging.filters[static_cast<std::size_t>(FilterKind::kSeparable)];
    if (f.width > 0 && row != nullptr)
      gl::pack_colors(c.pack, f.width, 1, format, type, gl::returned_colors(f.base, f.values),
                      static_cast<unsigned char*>(row));
    if (f.height > 0 && column != nullptr)
      gl::pack_colors(c.pack, f.height, 1, format, type, gl::returned_colors(f.base, f.column),
                      static_cast<unsigned char*>(column));
  });
}

void glGetConvolutionParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetConvolutionParameterfv", [=](Context& c) {
    entry::write_values(gl::filter_parameters(c, target, pname), params);
  });
}

void glGetConvolutionParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetConvolutionParameteriv", [=](Context& c) {
    entry::write_values(gl::filter_parameters(c, target, pname), params,
                        pname == GL_CONVOLUTION_BORDER_COLOR);
  });
}

}  // extern "C"
