// Pixel transfer (GL 1.5 §3.6.3, §3.6.5): glPixelTransfer's scales, biases and enables,
// glPixelMap's tables and glGetPixelMap, glPixelZoom — and the transfer itself, which colours
// drawn, read, copied or made into textures pass through.
#include <algorithm>
#include <cmath>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

glm::vec4 PixelTransferGroup::transfer(glm::vec4 c) const {
  c = c * scale + bias;
  if (!map_color) return c;
  for (int k = 0; k < 4; ++k) {
    const std::vector<float>& m = maps[static_cast<std::size_t>(6 + k)];
    const float v = c[k] > 0 ? (c[k] < 1 ? c[k] : 1.0f) : 0.0f;  // clamped, NaN to 0
    const auto i = static_cast<std::size_t>(std::lround(v * static_cast<float>(m.size() - 1)));
    c[k] = std::clamp(m[std::min(i, m.size() - 1)], 0.0f, 1.0f);
  }
  return c;
}

bool Context::colors_transfer_unchanged() const {
  return pixel_transfer.identity() && !pixel_transfer.imaging.any() &&
         color_matrix_.top() == glm::mat4(1.0f);
}

bool Context::transfer_colors(ImageShape shape, std::vector<glm::vec4>& pixels, int& width,
                              int& height) {
  for (glm::vec4& p : pixels) p = pixel_transfer.transfer(p);
  bool kept = true;
  if (pixel_transfer.imaging.any() || color_matrix_.top() != glm::mat4(1.0f))
    kept = run_imaging(pixel_transfer.imaging, imaging, color_matrix_.top(), shape, pixels, width,
                       height);
  // The final conversion (GL 1.5 §3.6.5, §4.3.2): each component clamped to [0, 1].
  for (glm::vec4& p : pixels)
    for (int k = 0; k < 4; ++k) p[k] = p[k] > 0 ? (p[k] < 1 ? p[k] : 1.0f) : 0.0f;
  return kept;
}

namespace {

void pixel_transfer(Context& c, GLenum pname, float v) {
  PixelTransferGroup& p = c.pixel_transfer;
  switch (pname) {
    case GL_MAP_COLOR:
      p.map_color = v != 0;
      return;
    case GL_MAP_STENCIL:
      p.map_stencil = v != 0;
      return;
    case GL_INDEX_SHIFT:
      p.index_shift = static_cast<GLint>(std::lround(v));
      return;
    case GL_INDEX_OFFSET:
      p.index_offset = static_cast<GLint>(std::lround(v));
      return;
    case GL_RED_SCALE:
    case GL_GREEN_SCALE:
    case GL_BLUE_SCALE:
    case GL_ALPHA_SCALE: {
      static const GLenum order[4] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE};
      p.scale[static_cast<int>(std::find(order, order + 4, pname) - order)] = v;
      return;
    }
    case GL_RED_BIAS:
    case GL_GREEN_BIAS:
    case GL_BLUE_BIAS:
    case GL_ALPHA_BIAS: {
      static const GLenum order[4] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS};
      p.bias[static_cast<int>(std::find(order, order + 4, pname) - order)] = v;
      return;
    }
    case GL_DEPTH_SCALE:
      p.depth_scale = v;
      return;
    case GL_DEPTH_BIAS:
      p.depth_bias = v;
      return;
    default:
      break;
  }
  // The imaging subset's: GL_POST_CONVOLUTION_RED_SCALE … _ALPHA_BIAS, then the same after the
  // colour matrix, each four scales then four biases.
  ImagingModes& m = p.imaging;
  if (pname >= GL_POST_CONVOLUTION_RED_SCALE && pname <= GL_POST_CONVOLUTION_ALPHA_BIAS) {
    const GLenum k = pname - GL_POST_CONVOLUTION_RED_SCALE;
    (k < 4 ? m.post_convolution_scale : m.post_convolution_bias)[static_cast<int>(k % 4)] = v;
    return;
  }
  if (pname >= GL_POST_COLOR_MATRIX_RED_SCALE && pname <= GL_POST_COLOR_MATRIX_ALPHA_BIAS) {
    const GLenum k = pname - GL_POST_COLOR_MATRIX_RED_SCALE;
    (k < 4 ? m.post_color_matrix_scale : m.post_color_matrix_bias)[static_cast<int>(k % 4)] = v;
    return;
  }
  c.invalid_enum("pname", pname);
}

// The map's index in PixelTransferGroup::maps, or −1.
int map_index(GLenum map) {
  return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A
             ? static_cast<int>(map - GL_PIXEL_MAP_I_TO_I)
             : -1;
}

void pixel_map(Context& c, GLenum map, GLsizei size, const std::vector<float>& values) {
  const int k = map_index(map);
  if (k < 0) return c.invalid_enum("map", map);
  const auto n = static_cast<std::size_t>(std::max(size, 0));
  if (n < 1 || n > static_cast<std::size_t>(kMaxPixelMapTable))
    return c.error(GL_INVALID_VALUE, "the map's size is outside [1, GL_MAX_PIXEL_MAP_TABLE]");
  // The index maps (I_TO_*, S_TO_S) take a power of two.
  if (map <= GL_PIXEL_MAP_I_TO_A && (n & (n - 1)) != 0)
    return c.error(GL_INVALID_VALUE, "an index map's size is a power of two");
  if (values.size() != n) return;  // no values given
  c.pixel_transfer.maps[static_cast<std::size_t>(k)] = values;
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

namespace {

// The colour maps take [0, 1] values; unsigned integer forms map their range onto it.
template <typename T>
void map(const char* name, GLenum which, GLsizei size, const T* values, double range) {
  std::vector<float> v;
  if (size > 0 && size <= facet::gl::kMaxPixelMapTable && values != nullptr) {
    const bool index = which == GL_PIXEL_MAP_I_TO_I || which == GL_PIXEL_MAP_S_TO_S;
    for (GLsizei i = 0; i < size; ++i)
      v.push_back(index || range == 0 ? static_cast<float>(values[i])
                                      : static_cast<float>(values[i] / range));
  }
  entry::command(name, [=](Context& c) { gl::pixel_map(c, which, size, v); });
}

template <typename T>
void get_map(const char* name, GLenum which, T* values, double range) {
  entry::immediate(name, [=](Context& c) {
    const int k = gl::map_index(which);
    if (k < 0) return c.invalid_enum("map", which);
    const bool index = which == GL_PIXEL_MAP_I_TO_I || which == GL_PIXEL_MAP_S_TO_S;
    const auto& m = c.pixel_transfer.maps[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < m.size(); ++i)
      values[i] =
          index || range == 0 ? static_cast<T>(m[i]) : static_cast<T>(std::lround(m[i] * range));
  });
}

}  // namespace

extern "C" {

void glPixelTransferf(GLenum pname, GLfloat param) {
  entry::command("glPixelTransferf", [=](Context& c) { gl::pixel_transfer(c, pname, param); });
}

void glPixelTransferi(GLenum pname, GLint param) {
  const auto v = static_cast<float>(param);
  entry::command("glPixelTransferi", [=](Context& c) { gl::pixel_transfer(c, pname, v); });
}

void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  entry::command("glPixelZoom", [=](Context& c) {
    c.pixel_transfer.zoom_x = xfactor;
    c.pixel_transfer.zoom_y = yfactor;
  });
}

void glPixelMapfv(GLenum which, GLsizei size, const GLfloat* values) {
  map("glPixelMapfv", which, size, values, 0);
}
void glPixelMapuiv(GLenum which, GLsizei size, const GLuint* values) {
  map("glPixelMapuiv", which, size, values, 4294967295.0);
}
void glPixelMapusv(GLenum which, GLsizei size, const GLushort* values) {
  map("glPixelMapusv", which, size, values, 65535.0);
}
void glGetPixelMapfv(GLenum which, GLfloat* values) {
  get_map("glGetPixelMapfv", which, values, 0);
}
void glGetPixelMapuiv(GLenum which, GLuint* values) {
  get_map("glGetPixelMapuiv", which, values, 4294967295.0);
}
void glGetPixelMapusv(GLenum which, GLushort* values) {
  get_map("glGetPixelMapusv", which, values, 65535.0);
}

}  // extern "C"
