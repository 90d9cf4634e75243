// The imaging stages of the pixel transfer (imaging.hpp): colour table lookups, convolution, the
// colour matrix, the histogram and minmax.
#include "facet/gl/imaging.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <GL/glext.h>

namespace facet::gl {

std::optional<GLenum> imaging_base_format(GLenum f, bool intensity) {
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
      return GL_ALPHA;
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      return GL_LUMINANCE;
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      if (!intensity) return std::nullopt;
      return GL_INTENSITY;
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      return GL_RGB;
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
      return GL_RGBA;
    default:
      return std::nullopt;
  }
}

namespace {

// For a base format: the stored component each of R, G, B and A reads (−1: none), luminance
// and intensity being stored in r (table 3.15's mapping).
std::array<int, 4> components_of(GLenum base) {
  switch (base) {
    case GL_ALPHA:
      return {-1, -1, -1, 3};
    case GL_LUMINANCE:
      return {0, 0, 0, -1};
    case GL_LUMINANCE_ALPHA:
      return {0, 0, 0, 3};
    case GL_INTENSITY:
      return {0, 0, 0, 0};
    case GL_RGB:
      return {0, 1, 2, -1};
    default:
      return {0, 1, 2, 3};
  }
}

// For a histogram's or minmax's base format: whether each of R, G, B and A is counted
// (luminance counts R).
std::array<bool, 4> counted_of(GLenum base) {
  const std::array<int, 4> from = components_of(base);
  if (base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA) return {true, false, false, from[3] >= 0};
  return {from[0] >= 0, from[1] >= 0, from[2] >= 0, from[3] >= 0};
}

// A component as an index into `width` entries: clamped to [0, 1] (NaN to 0), scaled by
// width − 1 and rounded to the nearest.
std::size_t index_of(float v, int width) {
  const float c = v > 0 ? (v < 1 ? v : 1.0f) : 0.0f;
  return static_cast<std::size_t>(std::lround(c * static_cast<float>(width - 1)));
}

// The table's lookup: the components of its format replaced by the entries they index.
void look_up(const ColorTable& t, std::vector<glm::vec4>& pixels) {
  if (t.width == 0) return;
  const std::array<int, 4> from = components_of(t.base);
  for (glm::vec4& p : pixels)
    for (int k = 0; k < 4; ++k)
      if (from[k] >= 0) p[k] = t.entries[index_of(p[k], t.width)][from[k]];
}

// A filter entry as the weight of each of R, G, B and A (0 where the filter passes the
// component through), and which components it passes.
glm::vec4 weights_of(const glm::vec4& entry, const std::array<int, 4>& from) {
  glm::vec4 w(0);
  for (int k = 0; k < 4; ++k)
    if (from[k] >= 0) w[k] = entry[from[k]];
  return w;
}

// The convolution of a width × height image (GL 1.5 §3.6.5) by a wf × hf filter whose weight at
// (m, n) is weight(m, n), under the border mode; `pass` is 1 for the components passed through.
template <typename Weight>
std::vector<glm::vec4> convolve(const std::vector<glm::vec4>& src, int width, int height, int wf,
                                int hf, Weight&& weight, const glm::vec4& pass,
                                const FilterModes& modes, int& out_width, int& out_height) {
  const bool reduce = modes.border_mode == GL_REDUCE;
  out_width = reduce ? std::max(width - std::max(wf - 1, 0), 0) : width;
  out_height = reduce ? std::max(height - std::max(hf - 1, 0), 0) : height;
  std::vector<glm::vec4> out(static_cast<std::size_t>(out_width) *
                             static_cast<std::size_t>(out_height));
  const int cw = wf / 2, ch = hf / 2;
  // The source pixel at (x, y), beyond the edges by the border mode.
  const auto at = [&](int x, int y) -> glm::vec4 {
    if (x >= 0 && x < width && y >= 0 && y < height)
      return src[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)];
    if (modes.border_mode == GL_REPLICATE_BORDER)
      return src[static_cast<std::size_t>(std::clamp(y, 0, height - 1)) *
                     static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(std::clamp(x, 0, width - 1))];
    return modes.border_color;
  };
  // Output (i, j) sums the filter over source (i + m, j + n) with REDUCE, and over the filter
  // centred on (i, j) otherwise.
  const int dx = reduce ? 0 : -cw, dy = reduce ? 0 : -ch;
  for (int j = 0; j < out_height; ++j) {
    for (int i = 0; i < out_width; ++i) {
      glm::vec4 sum(0);
      for (int n = 0; n < hf; ++n)
        for (int m = 0; m < wf; ++m) sum += at(i + m + dx, j + n + dy) * weight(m, n);
      const glm::vec4 centre = at(i + dx + cw, j + dy + ch);
      out[static_cast<std::size_t>(j) * static_cast<std::size_t>(out_width) +
          static_cast<std::size_t>(i)] = sum + pass * centre;
    }
  }
  return out;
}

// The filter `kind` applied to the image, then the post-convolution scale and bias.
void convolve_image(const ImagingModes& modes, const Imaging& imaging, FilterKind kind,
                    std::vector<glm::vec4>& pixels, int& width, int& height) {
  const ConvolutionFilter& f = imaging.filters[static_cast<std::size_t>(kind)];
  const FilterModes& fm = modes.filters[static_cast<std::size_t>(kind)];
  const std::array<int, 4> from = components_of(f.base);
  glm::vec4 pass(0);
  for (int k = 0; k < 4; ++k) pass[k] = from[k] < 0 ? 1.0f : 0.0f;
  std::vector<glm::vec4> w(f.values.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = weights_of(f.values[i], from);
  std::vector<glm::vec4> column(f.column.size());
  for (std::size_t i = 0; i < column.size(); ++i) column[i] = weights_of(f.column[i], from);
  int out_w = 0, out_h = 0;
  if (kind == FilterKind::kSeparable) {
    pixels = convolve(
        pixels, width, height, f.width, f.height,
        [&](int m, int n) {
          return w[static_cast<std::size_t>(m)] * column[static_cast<std::size_t>(n)];
        },
        pass, fm, out_w, out_h);
  } else {
    const int hf = kind == FilterKind::k1D ? 1 : f.height;
    pixels = convolve(
        pixels, width, height, f.width, hf,
        [&](int m, int n) {
          return w[static_cast<std::size_t>(n) * static_cast<std::size_t>(f.width) +
                   static_cast<std::size_t>(m)];
        },
        pass, fm, out_w, out_h);
  }
  width = out_w;
  height = out_h;
  for (glm::vec4& p : pixels) p = p * modes.post_convolution_scale + modes.post_convolution_bias;
}

// The filter an image of the shape takes under `modes`, if any.
std::optional<FilterKind> filter_for(const ImagingModes& modes, ImageShape shape) {
  const auto on = [&](FilterKind k) { return modes.filter_enabled[static_cast<std::size_t>(k)]; };
  if (shape == ImageShape::k1D && on(FilterKind::k1D)) return FilterKind::k1D;
  if (shape == ImageShape::k2D && on(FilterKind::k2D)) return FilterKind::k2D;
  if (shape == ImageShape::k2D && on(FilterKind::kSeparable)) return FilterKind::kSeparable;
  return std::nullopt;
}

}  // namespace

glm::vec4 returned_color(GLenum base, const glm::vec4& v) {
  switch (base) {
    case GL_ALPHA:
      return {0, 0, 0, v.a};
    case GL_LUMINANCE:
    case GL_INTENSITY:
      return {v.r, 0, 0, 1};
    case GL_LUMINANCE_ALPHA:
      return {v.r, 0, 0, v.a};
    case GL_RGB:
      return {v.r, v.g, v.b, 1};
    default:
      return v;
  }
}

std::vector<glm::vec4> returned_colors(GLenum base, const std::vector<glm::vec4>& stored) {
  std::vector<glm::vec4> out(stored.size());
  std::transform(stored.begin(), stored.end(), out.begin(),
                 [&](const glm::vec4& v) { return returned_color(base, v); });
  return out;
}

void convolved_size(const ImagingModes& modes, const Imaging& imaging, ImageShape shape, int& width,
                    int& height) {
  const auto kind = filter_for(modes, shape);
  if (!kind || modes.filters[static_cast<std::size_t>(*kind)].border_mode != GL_REDUCE) return;
  const ConvolutionFilter& f = imaging.filters[static_cast<std::size_t>(*kind)];
  width = std::max(width - std::max(f.width - 1, 0), 0);
  if (*kind != FilterKind::k1D) height = std::max(height - std::max(f.height - 1, 0), 0);
}

bool run_imaging(const ImagingModes& modes, Imaging& imaging, const glm::mat4& color_matrix,
                 ImageShape shape, std::vector<glm::vec4>& pixels, int& width, int& height) {
  const auto table = [&](TableStage s) {
    const auto i = static_cast<std::size_t>(s);
    if (modes.table_enabled[i]) look_up(imaging.tables[i], pixels);
  };
  table(TableStage::kColor);
  // (The post-convolution scale and bias only where a filter ran; its table in any case.)
  if (const auto kind = filter_for(modes, shape))
    convolve_image(modes, imaging, *kind, pixels, width, height);
  table(TableStage::kPostConvolution);
  const bool identity = color_matrix == glm::mat4(1.0f);
  for (glm::vec4& p : pixels) {
    if (!identity) p = color_matrix * p;
    p = p * modes.post_color_matrix_scale + modes.post_color_matrix_bias;
  }
  table(TableStage::kPostColorMatrix);
  if (modes.histogram && imaging.histogram.width > 0) {
    Histogram& h = imaging.histogram;
    const std::array<bool, 4> counted = counted_of(h.base);
    for (const glm::vec4& p : pixels)
      for (int k = 0; k < 4; ++k)
        if (counted[static_cast<std::size_t>(k)])
          ++h.counts[index_of(p[k], h.width)][static_cast<std::size_t>(k)];
    if (h.sink) return false;
  }
  if (modes.minmax) {
    Minmax& m = imaging.minmax;
    const std::array<bool, 4> counted = counted_of(m.base);
    for (const glm::vec4& p : pixels)
      for (int k = 0; k < 4; ++k)
        if (counted[static_cast<std::size_t>(k)]) {
          m.min[k] = std::min(m.min[k], p[k]);
          m.max[k] = std::max(m.max[k], p[k]);
        }
    if (m.sink) return false;
  }
  return true;
}

}  // namespace facet::gl
