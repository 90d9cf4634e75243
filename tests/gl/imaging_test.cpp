// The imaging subset (ARB_imaging: colour tables, convolution, the colour matrix, histogram
// and minmax) through the C entry points, in this process. Mesa no longer has it, so each
// expectation is computed by hand from the spec's definitions (GL 1.5 §3.6.3, §3.6.5); colours
// are compared to the byte, the round trip through 8-bit buffers allowing ±1.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "support/gl_surface.hpp"

namespace {

using facet::testing::Surface;

// A surface of w × h, cleared to black, with glDrawPixels drawing from the lower left corner
// and no unpack padding.
struct PixelSurface : Surface {
  PixelSurface(int w, int h) : Surface(w, h) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2i(0, 0);
  }
};

// The surface's pixel, once what was drawn has reached it.
std::array<int, 4> rgba_at(const Surface& s, int x, int y) {
  glFinish();
  const std::uint8_t* p = s.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

void expect_near(const std::array<int, 4>& got, const std::array<int, 4>& want, const char* what,
                 int x = 0) {
  for (int k = 0; k < 4; ++k)
    EXPECT_LE(std::abs(got[static_cast<std::size_t>(k)] - want[static_cast<std::size_t>(k)]), 1)
        << what << " at " << x << ", component " << k << ": " << got[static_cast<std::size_t>(k)]
        << " for " << want[static_cast<std::size_t>(k)];
}

TEST(Imaging, ColorTableReplacesTheComponentsOfItsFormat) {
  PixelSurface s(4, 1);
  // An RGBA table that inverts every component.
  std::vector<GLubyte> invert(256 * 4);
  for (int i = 0; i < 256; ++i)
    for (int k = 0; k < 4; ++k)
      invert[static_cast<std::size_t>(i * 4 + k)] = static_cast<GLubyte>(255 - i);
  glColorTable(GL_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, invert.data());
  glEnable(GL_COLOR_TABLE);
  const GLubyte image[4 * 4] = {0, 64, 128, 255, 10, 20, 30, 40, 200, 100, 50, 25, 255, 0, 1, 2};
  glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  for (int x = 0; x < 4; ++x) {
    const GLubyte* p = image + 4 * x;
    expect_near(rgba_at(s, x, 0), {255 - p[0], 255 - p[1], 255 - p[2], 255 - p[3]}, "RGBA", x);
  }
  // A luminance table of 0.5 replaces red, green and blue; alpha passes. An alpha table the
  // other way round.
  const GLfloat half[2] = {0.5f, 0.5f};
  glColorTable(GL_COLOR_TABLE, GL_LUMINANCE, 2, GL_LUMINANCE, GL_FLOAT, half);
  glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  for (int x = 0; x < 4; ++x)
    expect_near(rgba_at(s, x, 0), {128, 128, 128, image[4 * x + 3]}, "L", x);
  glColorTable(GL_COLOR_TABLE, GL_ALPHA, 2, GL_ALPHA, GL_FLOAT, half);
  glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  for (int x = 0; x < 4; ++x) {
    const GLubyte* p = image + 4 * x;
    expect_near(rgba_at(s, x, 0), {p[0], p[1], p[2], 128}, "A", x);
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Imaging, ColorTablesTakeScaleBiasAndReadBack) {
  PixelSurface s(2, 2);
  const GLfloat scale[4] = {0.5f, 0.5f, 0.5f, 0.5f}, bias[4] = {0.25f, 0, 0, 0};
  glColorTableParameterfv(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_COLOR_TABLE_SCALE, scale);
  glColorTableParameterfv(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_COLOR_TABLE_BIAS, bias);
  const GLfloat entries[4 * 4] = {1, 1, 1, 1, 0, 0, 0, 0, 0.5f, 0.5f, 0.5f, 0.5f, 2, 2, 2, 2};
  glColorTable(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_RGB8, 4, GL_RGBA, GL_FLOAT, entries);
  GLfloat back[4 * 4] = {};
  glGetColorTable(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_RGBA, GL_FLOAT, back);
  // Scaled, biased and clamped; an RGB table returns alpha 1.
  const float want[4][4] = {
      {0.75f, 0.5f, 0.5f, 1}, {0.25f, 0, 0, 1}, {0.5f, 0.25f, 0.25f, 1}, {1, 1, 1, 1}};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(back[i * 4 + k], want[i][k]) << i << " " << k;
  GLint v = 0;
  glGetColorTableParameteriv(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &v);
  EXPECT_EQ(v, 4);
  glGetColorTableParameteriv(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_COLOR_TABLE_FORMAT, &v);
  EXPECT_EQ(v, GL_RGB8);
  glGetColorTableParameteriv(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_COLOR_TABLE_ALPHA_SIZE, &v);
  EXPECT_EQ(v, 0);
  // glColorSubTable replaces entries; past the end it is an error that changes nothing.
  const GLfloat zero[4] = {0, 0, 0, 0};
  glColorSubTable(GL_POST_COLOR_MATRIX_COLOR_TABLE, 3, 1, GL_RGBA, GL_FLOAT, zero);
  glColorSubTable(GL_POST_COLOR_MATRIX_COLOR_TABLE, 4, 1, GL_RGBA, GL_FLOAT, zero);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetColorTable(GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_RGBA, GL_FLOAT, back);
  EXPECT_FLOAT_EQ(back[12], 0.25f);  // 0 scaled and biased
  EXPECT_FLOAT_EQ(back[8], 0.5f);
}

// Each table applies where it is enabled, convolution or not; the post-convolution scale and
// bias only after a convolution.
TEST(Imaging, TablesApplyWithoutConvolution) {
  PixelSurface s(1, 1);
  const GLfloat quarter[2] = {0.25f, 0.25f};
  glColorTable(GL_POST_CONVOLUTION_COLOR_TABLE, GL_ALPHA, 2, GL_ALPHA, GL_FLOAT, quarter);
  glEnable(GL_POST_CONVOLUTION_COLOR_TABLE);
  glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, 0);
  const GLubyte image[4] = {200, 100, 50, 255};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  expect_near(rgba_at(s, 0, 0), {200, 100, 50, 64}, "post-convolution table");
}

TEST(Imaging, ProxyTablesAndErrors) {
  PixelSurface s(2, 2);
  GLint width = -1;
  glColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, 8192, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGetColorTableParameteriv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &width);
  EXPECT_EQ(width, 0);
  glColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGetColorTableParameteriv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &width);
  EXPECT_EQ(width, 256);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glColorTable(GL_COLOR_TABLE, GL_RGBA, 8192, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_TABLE_TOO_LARGE));
  glColorTable(GL_COLOR_TABLE, GL_RGBA, 3, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glColorTable(GL_COLOR_TABLE, GL_DEPTH_COMPONENT, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glColorTable(GL_TEXTURE_2D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glHistogram(GL_HISTOGRAM, 5, GL_RGBA, GL_FALSE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glHistogram(GL_PROXY_HISTOGRAM, 1 << 20, GL_RGBA, GL_FALSE);
  glGetHistogramParameteriv(GL_PROXY_HISTOGRAM, GL_HISTOGRAM_WIDTH, &width);
  EXPECT_EQ(width, 0);
  glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 12, 3, GL_RGBA, GL_FLOAT, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPEAT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  GLint max = 0;
  glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_MAX_CONVOLUTION_WIDTH, &max);
  EXPECT_GE(max, 3);
}

// A 3 × 3 box filter of luminance 1/9 over a 5 × 5 image with one bright pixel: with REDUCE the
// image drawn is 3 × 3, each pixel the window's mean in red, green and blue, alpha (which a
// luminance filter passes) the window's centre's.
TEST(Imaging, Convolution2DReducesTheImage) {
  PixelSurface s(6, 6);
  std::vector<GLfloat> box(9, 1.0f / 9);
  glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, box.data());
  glEnable(GL_CONVOLUTION_2D);
  std::vector<GLfloat> image(5 * 5 * 4, 0.0f);
  for (int i = 0; i < 25; ++i) image[static_cast<std::size_t>(i * 4 + 3)] = 0.5f;  // alpha
  const auto at = [&](int x, int y) { return static_cast<std::size_t>((y * 5 + x) * 4); };
  for (int k = 0; k < 3; ++k) image[at(1, 1) + static_cast<std::size_t>(k)] = 0.9f;
  image[at(2, 2) + 3] = 1.0f;
  glDrawPixels(5, 5, GL_RGBA, GL_FLOAT, image.data());
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) {
      if (x >= 3 || y >= 3) {
        expect_near(rgba_at(s, x, y), {0, 0, 0, 0}, "outside the reduced image", x);
        continue;
      }
      // Output (x, y) sums source (x + m, y + n): the bright pixel (1, 1) lies in the windows
      // of outputs (0..1, 0..1).
      const int c = x <= 1 && y <= 1 ? static_cast<int>(std::lround(0.1 * 255)) : 0;
      const int a = x == 1 && y == 1 ? 255 : 128;  // the centre (x + 1, y + 1)'s alpha
      expect_near(rgba_at(s, x, y), {c, c, c, a}, "reduced", x + 10 * y);
    }
  GLint w = 0;
  glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, &w);
  EXPECT_EQ(w, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A [¼, ½, ¼] row filter over the row (0, 1, 0, 0.5) read back with glReadPixels: the border
// modes decide the ends.
TEST(Imaging, ConvolutionBorderModes) {
  PixelSurface s(4, 1);
  const GLfloat row[4 * 4] = {0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0.5f, 0.5f, 0.5f, 1};
  glDrawPixels(4, 1, GL_RGBA, GL_FLOAT, row);
  const GLfloat filter[3 * 3] = {0.25f, 0.25f, 0.25f, 0.5f, 0.5f, 0.5f, 0.25f, 0.25f, 0.25f};
  glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGB, 3, 1, GL_RGB, GL_FLOAT, filter,
                      std::array<GLfloat, 3>{1, 1, 1}.data());
  glEnable(GL_SEPARABLE_2D);
  const auto read = [&] {
    std::array<GLfloat, 16> out{};
    for (float& v : out) v = -1;
    glReadPixels(0, 0, 4, 1, GL_RGBA, GL_FLOAT, out.data());
    return out;
  };
  const auto expect_row = [](const std::array<GLfloat, 16>& got, std::array<float, 4> want,
                             const char* what) {
    for (int x = 0; x < 4; ++x) {
      if (want[static_cast<std::size_t>(x)] < 0) {
        EXPECT_EQ(got[static_cast<std::size_t>(x * 4)], -1) << what << " wrote " << x;
        continue;
      }
      EXPECT_NEAR(got[static_cast<std::size_t>(x * 4)], want[static_cast<std::size_t>(x)], 1e-6)
          << what << " " << x;
      EXPECT_NEAR(got[static_cast<std::size_t>(x * 4 + 3)], 1, 1e-6) << what << " alpha " << x;
    }
  };
  // The last pixel's 0.5 is 128 / 255 in the 8-bit buffer. REDUCE: two pixels, ¼·0 + ½·1 + ¼·0
  // and ¼·1 + ½·0 + ¼·q; the rest of memory untouched.
  const float q = 128.0f / 255;
  expect_row(read(), {0.5f, 0.25f + 0.25f * q, -1, -1}, "reduce");
  glConvolutionParameteri(GL_SEPARABLE_2D, GL_CONVOLUTION_BORDER_MODE, GL_CONSTANT_BORDER);
  const GLfloat border[4] = {1, 1, 1, 1};
  glConvolutionParameterfv(GL_SEPARABLE_2D, GL_CONVOLUTION_BORDER_COLOR, border);
  expect_row(read(), {0.25f + 0.25f, 0.5f, 0.25f + 0.25f * q, 0.5f * q + 0.25f}, "constant");
  glConvolutionParameteri(GL_SEPARABLE_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
  expect_row(read(), {0.25f, 0.5f, 0.25f + 0.25f * q, 0.75f * q}, "replicate");
  // The post-convolution scale and bias apply after it.
  glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, 2);
  glPixelTransferf(GL_POST_CONVOLUTION_RED_BIAS, -0.25f);
  std::array<GLfloat, 16> scaled = read();
  EXPECT_NEAR(scaled[4], 0.75f, 1e-6);
  EXPECT_NEAR(scaled[5], 0.5f, 1e-6);  // green is not scaled
  GLfloat got = 0;
  glGetFloatv(GL_POST_CONVOLUTION_RED_SCALE, &got);
  EXPECT_EQ(got, 2);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A separable filter is the 2D filter of its row and column's products.
TEST(Imaging, SeparableFilterIsTheOuterProduct) {
  const GLfloat row[3] = {0.25f, 0.5f, 0.25f}, column[3] = {0.2f, 0.3f, 0.5f};
  GLfloat outer[9];
  for (int n = 0; n < 3; ++n)
    for (int m = 0; m < 3; ++m) outer[n * 3 + m] = row[m] * column[n];
  std::vector<GLubyte> image(8 * 8 * 4);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = static_cast<GLubyte>((i * 37) % 256);
  std::vector<std::uint8_t> results[2];
  for (int pass = 0; pass < 2; ++pass) {
    PixelSurface s(8, 8);
    if (pass == 0) {
      glSeparableFilter2D(GL_SEPARABLE_2D, GL_INTENSITY, 3, 3, GL_RED, GL_FLOAT, row, column);
      glEnable(GL_SEPARABLE_2D);
    } else {
      glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_INTENSITY, 3, 3, GL_RED, GL_FLOAT, outer);
      glEnable(GL_CONVOLUTION_2D);
    }
    glConvolutionParameteri(pass == 0 ? GL_SEPARABLE_2D : GL_CONVOLUTION_2D,
                            GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    glFinish();
    results[pass] = s.pixels;
  }
  int worst = 0;
  for (std::size_t i = 0; i < results[0].size(); ++i)
    worst = std::max(worst, std::abs(results[0][i] - results[1][i]));
  EXPECT_LE(worst, 1);
  EXPECT_NE(results[0], std::vector<std::uint8_t>(results[0].size(), 0));
}

TEST(Imaging, ColorMatrixTransformsColours) {
  PixelSurface s(2, 1);
  glMatrixMode(GL_COLOR);
  // Red and blue swapped, green halved (column-major: column k is where component k goes).
  const GLfloat m[16] = {0, 0, 1, 0, 0, 0.5f, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1};
  glLoadMatrixf(m);
  glMatrixMode(GL_MODELVIEW);
  const GLubyte image[8] = {255, 200, 0, 255, 0, 100, 50, 128};
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  expect_near(rgba_at(s, 0, 0), {0, 100, 255, 255}, "swapped", 0);
  expect_near(rgba_at(s, 1, 0), {50, 50, 0, 128}, "swapped", 1);
  GLfloat got[16];
  glGetFloatv(GL_COLOR_MATRIX, got);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(got[i], m[i]) << i;
  // The post-colour-matrix scale and bias.
  glPixelTransferf(GL_POST_COLOR_MATRIX_ALPHA_SCALE, 0);
  glPixelTransferf(GL_POST_COLOR_MATRIX_ALPHA_BIAS, 0.25f);
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  EXPECT_NEAR(rgba_at(s, 0, 0)[3], 64, 1);
  // Its stack: 10 deep.
  glMatrixMode(GL_COLOR);
  GLint depth = 0, max = 0;
  glGetIntegerv(GL_MAX_COLOR_MATRIX_STACK_DEPTH, &max);
  EXPECT_GE(max, 2);
  for (int i = 1; i < max; ++i) glPushMatrix();
  glGetIntegerv(GL_COLOR_MATRIX_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, max);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
}

TEST(Imaging, HistogramCountsAndSinks) {
  PixelSurface s(4, 2);
  glHistogram(GL_HISTOGRAM, 4, GL_LUMINANCE_ALPHA, GL_TRUE);
  glEnable(GL_HISTOGRAM);
  // Red (luminance's) values 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1: bins round(v · 3) = 0, 1, 1, 2, 2,
  // 3, 3, 3; alphas all 1 (bin 3).
  GLfloat image[8 * 4];
  const float reds[8] = {0, 0.2f, 0.4f, 0.6f, 0.8f, 1, 1, 1};
  for (int i = 0; i < 8; ++i) {
    image[i * 4] = reds[i];
    image[i * 4 + 1] = 0.5f;
    image[i * 4 + 2] = 0.5f;
    image[i * 4 + 3] = 1;
  }
  glDrawPixels(4, 2, GL_RGBA, GL_FLOAT, image);
  // The sink consumed them: nothing drawn.
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) expect_near(rgba_at(s, x, y), {0, 0, 0, 0}, "sunk", x);
  GLuint counts[4 * 2] = {};
  glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_LUMINANCE_ALPHA, GL_UNSIGNED_INT, counts);
  const GLuint luminance[4] = {1, 2, 2, 3}, alpha[4] = {0, 0, 0, 8};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(counts[i * 2], luminance[i]) << i;
    EXPECT_EQ(counts[i * 2 + 1], alpha[i]) << i;
  }
  // Reset by the read: zero.
  glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_LUMINANCE, GL_UNSIGNED_INT, counts);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(counts[i], 0u) << i;
  GLint sink = 0;
  glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_SINK, &sink);
  EXPECT_EQ(sink, GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Imaging, MinmaxKeepsTheExtremes) {
  PixelSurface s(3, 1);
  glMinmax(GL_MINMAX, GL_RGB, GL_FALSE);
  glEnable(GL_MINMAX);
  const GLfloat image[12] = {0.2f, 0.9f, 0.5f, 1, 0.7f, 0.1f, 0.5f, 0.3f, 0.4f, 0.5f, 0.6f, 0.8f};
  glDrawPixels(3, 1, GL_RGBA, GL_FLOAT, image);
  expect_near(rgba_at(s, 0, 0), {51, 230, 128, 255}, "drawn (no sink)", 0);
  GLfloat mm[8] = {};
  glGetMinmax(GL_MINMAX, GL_TRUE, GL_RGBA, GL_FLOAT, mm);
  const float want[8] = {0.2f, 0.1f, 0.5f, 1, 0.7f, 0.9f, 0.6f, 1};  // RGB: alpha returned 1
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(mm[i], want[i]) << i;
  GLint format = 0;
  glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_FORMAT, &format);
  EXPECT_EQ(format, GL_RGB);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glTexImage2D's image through a REDUCE convolution: the texture is the reduced size.
TEST(Imaging, TexImageTakesTheConvolvedSize) {
  PixelSurface s(2, 2);
  const GLfloat one[9] = {0, 0, 0, 0, 1, 0, 0, 0, 0};  // the identity, 3 × 3
  glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, one);
  glEnable(GL_CONVOLUTION_2D);
  std::vector<GLubyte> image(6 * 6 * 4, 200);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 4);
  std::vector<GLubyte> back(4 * 4 * 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back[0], 200);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_PIXEL_MODE_BIT keeps the imaging modes, GL_ENABLE_BIT their enables.
TEST(Imaging, AttributeStackKeepsTheModes) {
  PixelSurface s(2, 2);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glEnable(GL_COLOR_TABLE);
  glEnable(GL_HISTOGRAM);
  glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, 3);
  glConvolutionParameteri(GL_CONVOLUTION_1D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_COLOR_TABLE));
  EXPECT_FALSE(glIsEnabled(GL_HISTOGRAM));
  GLfloat v = 0;
  glGetFloatv(GL_POST_COLOR_MATRIX_RED_SCALE, &v);
  EXPECT_EQ(v, 1);
  GLint mode = 0;
  glGetConvolutionParameteriv(GL_CONVOLUTION_1D, GL_CONVOLUTION_BORDER_MODE, &mode);
  EXPECT_EQ(mode, GL_REDUCE);
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_SEPARABLE_2D);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_SEPARABLE_2D));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glCopyTexImage2D takes the pixel transfer too.
TEST(Imaging, CopyTexImageTakesThePixelTransfer) {
  PixelSurface s(4, 4);
  glClearColor(0.8f, 0.6f, 0.4f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  GLubyte back[4 * 4 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  EXPECT_NEAR(back[0], 102, 1);  // 0.8 · 0.5
  EXPECT_NEAR(back[1], 153, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
