// The imaging subset (GL 1.5 §3.6.3 and §3.6.5, ARB_imaging): colour tables, convolution
// filters, the colour matrix, the histogram and minmax, the stages of the pixel transfer that
// colours drawn, copied, read back or made into textures pass through after the scale, bias and
// maps of glPixelTransfer:
//
//   scale and bias → colour maps → COLOR_TABLE → convolution (with its scale and bias)
//   → POST_CONVOLUTION_COLOR_TABLE → colour matrix (with its scale and bias)
//   → POST_COLOR_MATRIX_COLOR_TABLE → histogram → minmax → clamped to [0, 1]
//
// A table or filter keeps the components of its internal format (table 3.15): alpha,
// luminance, luminance and alpha, intensity, RGB or RGBA. A table lookup replaces those of a
// colour's components (the colour clamped to [0, 1], times width − 1, rounded, is the index);
// a filter convolves them, passing the others through unchanged. With GL_REDUCE, the border
// mode at first, a convolved image loses Wf − 1 columns and Hf − 1 rows; with
// GL_CONSTANT_BORDER and GL_REPLICATE_BORDER it keeps its size, pixels beyond its edges taken to
// be the border colour or the nearest edge pixel. (A component a filter passes through comes
// from the pixel under the filter's centre, ⌊Wf / 2⌋, ⌊Hf / 2⌋ from its corner: the spec leaves
// which one open for GL_REDUCE.) A histogram counts each of its components' values in `width`
// bins; minmax keeps each component's least and greatest value. Either, made with `sink`,
// consumes the pixels: nothing is drawn, read or stored.
//
// The modes — the enables, each table's scale and bias, each filter's border mode, colour,
// scale and bias, and the post-convolution and post-colour-matrix scales and biases — are
// GL_PIXEL_MODE_BIT's state (ImagingModes, in PixelTransferGroup); the tables, filters,
// histogram and minmax themselves are not pushed (Imaging, in the Context).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <GL/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace facet::gl {

// The limits: tables and histograms of up to 4,096 entries (powers of two), filters of up to
// 11 × 11, a colour matrix stack of 10.
inline constexpr int kMaxColorTableWidth = 4096;
inline constexpr int kMaxHistogramWidth = 4096;
inline constexpr int kMaxConvolutionWidth = 11;
inline constexpr int kMaxConvolutionHeight = 11;
inline constexpr int kMaxColorMatrixStackDepth = 10;

// The three colour tables, in the order of their targets (GL_COLOR_TABLE …).
enum class TableStage : std::uint8_t { kColor, kPostConvolution, kPostColorMatrix };
inline constexpr int kTableStages = 3;
// The three filters: GL_CONVOLUTION_1D, GL_CONVOLUTION_2D, GL_SEPARABLE_2D.
enum class FilterKind : std::uint8_t { k1D, k2D, kSeparable };
inline constexpr int kFilterKinds = 3;

struct FilterModes {
  GLenum border_mode = GL_REDUCE;
  glm::vec4 border_color{0};
  glm::vec4 scale{1}, bias{0};
};

// GL_PIXEL_MODE_BIT's part of the imaging state.
struct ImagingModes {
  std::array<bool, kTableStages> table_enabled{};
  std::array<glm::vec4, kTableStages> table_scale{glm::vec4(1), glm::vec4(1), glm::vec4(1)};
  std::array<glm::vec4, kTableStages> table_bias{};
  std::array<bool, kFilterKinds> filter_enabled{};
  std::array<FilterModes, kFilterKinds> filters{};
  glm::vec4 post_convolution_scale{1}, post_convolution_bias{0};
  glm::vec4 post_color_matrix_scale{1}, post_color_matrix_bias{0};
  bool histogram = false, minmax = false;

  bool any() const {
    for (bool b : table_enabled)
      if (b) return true;
    for (bool b : filter_enabled)
      if (b) return true;
    return histogram || minmax || post_convolution_scale != glm::vec4(1) ||
           post_convolution_bias != glm::vec4(0) || post_color_matrix_scale != glm::vec4(1) ||
           post_color_matrix_bias != glm::vec4(0);
  }
};

// Which of a colour's components a table, filter, histogram or minmax keeps: its base internal
// format (GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB or GL_RGBA), or
// nothing for a format it does not take. Histograms and minmax take no intensity.
std::optional<GLenum> imaging_base_format(GLenum internal_format, bool intensity = true);

struct ColorTable {
  GLenum internal_format = GL_RGBA;  // as given (the base format decides the lookup)
  GLenum base = GL_RGBA;
  int width = 0;
  std::vector<glm::vec4> entries;  // clamped to [0, 1]; L and I in r
};

struct ConvolutionFilter {
  GLenum internal_format = GL_RGBA;
  GLenum base = GL_RGBA;
  int width = 0, height = 0;
  std::vector<glm::vec4> values;  // width × height, row 0 first; separable: row, then column
  std::vector<glm::vec4> column;  // a separable filter's column (its row in `values`)
};

struct Histogram {
  GLenum internal_format = GL_RGBA;
  GLenum base = GL_RGBA;
  int width = 0;
  bool sink = false;
  std::vector<std::array<std::uint32_t, 4>> counts;  // per bin: r (or luminance), g, b, a
};

struct Minmax {
  GLenum internal_format = GL_RGBA;
  GLenum base = GL_RGBA;
  bool sink = false;
  glm::vec4 min{std::numeric_limits<float>::max()}, max{std::numeric_limits<float>::lowest()};
  void reset() {
    min = glm::vec4(std::numeric_limits<float>::max());
    max = glm::vec4(std::numeric_limits<float>::lowest());
  }
};

// The tables (and their proxies, which hold only the format and width), filters, histogram (and
// proxy) and minmax.
struct Imaging {
  std::array<ColorTable, kTableStages> tables, proxy_tables;
  std::array<ConvolutionFilter, kFilterKinds> filters;
  Histogram histogram, proxy_histogram;
  Minmax minmax;
};

// Which convolution an image takes: 1D textures the one-dimensional filter; DrawPixels,
// CopyPixels, ReadPixels and 2D textures the two-dimensional or separable one; 3D textures none.
enum class ImageShape : std::uint8_t { k1D, k2D, k3D };

// A colour image through the imaging stages (the pipeline above, from COLOR_TABLE on), its
// colours after glPixelTransfer's scale, bias and maps: width × height pixels (× depth images
// for 3D), x fastest, replaced by the result, which a REDUCE convolution makes smaller (then
// `width` and `height` are updated; either may reach 0). The histogram and minmax count it.
// Returns false where a histogram or minmax with `sink` consumed the pixels. The result is not
// yet clamped (transfer_image does that).
bool run_imaging(const ImagingModes& modes, Imaging& imaging, const glm::mat4& color_matrix,
                 ImageShape shape, std::vector<glm::vec4>& pixels, int& width, int& height);

// A table's, filter's or histogram's stored entry as its Get call returns it (GL 1.5 table 6.1):
// luminance and intensity in red, the components the format lacks 0 (alpha 1).
glm::vec4 returned_color(GLenum base, const glm::vec4& stored);
std::vector<glm::vec4> returned_colors(GLenum base, const std::vector<glm::vec4>& stored);

// The size a REDUCE convolution leaves of a width × height image of that shape under `modes`
// (the dimensions TexImage checks).
void convolved_size(const ImagingModes& modes, const Imaging& imaging, ImageShape shape, int& width,
                    int& height);

}  // namespace facet::gl
