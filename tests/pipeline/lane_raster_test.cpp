// The SIMD-lane rasterizer against the scalar reference: the same pixels and depths, bit for bit,
// with four lanes (SSE) and eight (AVX2, where the processor has it), for lane, batch, plain and
// discarding shaders, under every depth function, D24 and D32F, blending, colour masks, scissor
// rectangles that cut chunks, float and multiple attachments, and triangles from a pixel wide to
// far past the screen, with perspective; and for chunk shaders, which shade a triangle's chunks
// after finding them.
#include "facet/pipeline/lane_raster.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "facet/core/image_compare.hpp"
#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/textured_color_shader.hpp"
#include "support/isa_limit.hpp"
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

using testing::ColoredVertex;

static_assert(LaneFragmentShader<VaryingColorShader<4>, 4>);
static_assert(!LaneFragmentShader<decltype(&testing::vertex_color), 4>);

// Colour from the varyings, discarding where red is above 0.7.
bool discarding(const Fragment<4>& f, glm::vec4& color) {
  if (f.varyings[0] > 0.7f) return false;
  color = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
  return true;
}

struct BatchColor {
  bool operator()(const Fragment<4>& f, glm::vec4& color) const {
    return testing::vertex_color(f, color);
  }
  void shade_batch(const Fragment<4>* f, int count, glm::vec4* colors) const {
    for (int i = 0; i < count; ++i) testing::vertex_color(f[i], colors[i]);
  }
};

// Triangles of every size, some with vertices far outside the view (the guard band) and with w
// between 0.5 and 2 (perspective-correct varyings), translucent colours.
std::vector<ColoredVertex> scene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0, 1), w(0.5f, 2);
  std::vector<ColoredVertex> v;
  for (int i = 0; i < 400; ++i) {
    const float size = i % 50 == 0 ? 8.0f : 0.005f + 0.4f * c(rng) * c(rng);
    const glm::vec2 centre{u(rng), u(rng)};
    const float depth = u(rng) * 0.7f;
    for (int k = 0; k < 3; ++k) {
      const float wk = w(rng);
      const glm::vec4 p{centre.x + size * u(rng), centre.y + size * u(rng), depth + 0.2f * u(rng),
                        1};
      v.push_back({p * wk, {c(rng), c(rng), c(rng), 0.4f + 0.6f * c(rng)}});
    }
  }
  // A grid of quads with corners on pixel centres, split along diagonals through pixel centres:
  // the top-left rule decides every edge pixel.
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 6; ++i) {
      const double x0 = 10.5 + 20 * i, y0 = 12.5 + 18 * j, x1 = x0 + 20, y1 = y0 + 18;
      const glm::vec4 a = testing::pixel(x0, y0, 157, 101, -0.9),
                      b = testing::pixel(x1, y0, 157, 101, -0.9),
                      e = testing::pixel(x1, y1, 157, 101, -0.9),
                      d = testing::pixel(x0, y1, 157, 101, -0.9);
      for (glm::vec4 p : {a, b, e, a, e, d}) v.push_back({p, {c(rng), c(rng), c(rng), 0.5f}});
    }
  }
  return v;
}

struct RasterSetup {
  FramebufferFormat format;
  CompareFunc depth_func = CompareFunc::kLess;
  bool depth_test = true, depth_write = true, blend = false;
  std::array<bool, 4> color_mask{true, true, true, true};
  std::optional<ScissorRect> scissor;
};

// The reference, and the lanes as SSE (four), AVX2 and AVX-512 (eight; on a processor without
// them, the widest it has).
enum class Path { kReference, kLanes4, kLanes8, kLanes8Avx512 };

// The instruction set a path's lanes are limited to, and its name in failure messages.
simd::Isa isa_of(Path path) {
  return path == Path::kLanes4   ? simd::Isa::kSse
         : path == Path::kLanes8 ? simd::Isa::kAvx2
                                 : simd::Isa::kAvx512;
}
const char* name_of(Path path) {
  return path == Path::kLanes4   ? "4 lanes"
         : path == Path::kLanes8 ? "8 lanes (AVX2)"
                                 : "8 lanes (AVX-512)";
}

// Texture coordinates from the colour, reaching past [0, 1] (every wrap mode takes part) and
// shrinking or stretching the texture by up to some 6× per pixel (magnified and minified).
pipeline::ShadedVertex<5> textured_vertex(const ColoredVertex& v) {
  pipeline::ShadedVertex<5> out;
  out.position = v.position;
  out.varyings = {v.color.r, v.color.g, v.color.b, 3 * v.color.r * v.color.b - 0.7f,
                  2.5f * v.color.g - 1.1f};
  return out;
}

template <typename VS, typename FS, int N>
Framebuffer render(const std::vector<ColoredVertex>& v, const RasterSetup& s, Path path,
                   int threads, VS vertex_shader, FS shader, const VaryingLayout<N>& layout) {
  Framebuffer fb(157, 101, s.format);
  fb.clear_color({0.1f, 0.2f, 0.3f, 1});
  fb.clear_depth(s.depth_func == CompareFunc::kGreater || s.depth_func == CompareFunc::kGreaterEqual
                     ? 0.0f
                     : 1.0f);
  Renderer r(threads);
  r.set_reference(path == Path::kReference);
  RenderState& st = r.state();
  st.depth_test = s.depth_test;
  st.depth_write = s.depth_write;
  st.depth_func = s.depth_func;
  st.color_mask = s.color_mask;
  st.scissor = s.scissor;
  if (s.blend) {
    st.blend = {true, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha, BlendFactor::kOne,
                BlendFactor::kOneMinusSrcAlpha};
  }
  const testing::ScopedIsaLimit limit(isa_of(path));
  DrawCall<ColoredVertex> call;
  call.vertices = v;
  r.draw(fb, call, vertex_shader, shader, layout);
  return fb;
}

template <typename FS>
Framebuffer render(const std::vector<ColoredVertex>& v, const RasterSetup& s, Path path,
                   int threads, FS shader) {
  return render(v, s, path, threads, &testing::pass_through, shader, VaryingLayout<4>{});
}

template <typename FS, typename VS = decltype(&testing::pass_through), int N = 4>
void expect_identical(const RasterSetup& s, FS shader, const char* what,
                      VS vertex_shader = &testing::pass_through,
                      const VaryingLayout<N>& layout = {}) {
  const std::vector<ColoredVertex> v = scene(7);
  const Framebuffer reference = render(v, s, Path::kReference, 0, vertex_shader, shader, layout);
  for (Path path : {Path::kLanes4, Path::kLanes8, Path::kLanes8Avx512}) {
    for (int threads : {0, 2}) {
      const Framebuffer fb = render(v, s, path, threads, vertex_shader, shader, layout);
      const std::string where =
          std::string(what) + ", " + name_of(path) + ", " + std::to_string(threads) + " threads";
      for (int a = 0; a < fb.color_attachments(); ++a) {
        if (fb.color_format(a) == ColorFormat::kRgba8) {
          EXPECT_TRUE(compare(fb.color(a), reference.color(a)).identical()) << where;
        } else {
          EXPECT_TRUE(compare(fb.color_f32(a), reference.color_f32(a)).identical()) << where;
        }
      }
      EXPECT_TRUE(compare(fb.depth(), reference.depth()).identical()) << where;
    }
  }
}

template <typename FS>
void expect_identical_everywhere(FS shader) {
  RasterSetup s;
  expect_identical(s, shader, "less");
  for (CompareFunc f :
       {CompareFunc::kLessEqual, CompareFunc::kGreater, CompareFunc::kGreaterEqual,
        CompareFunc::kEqual, CompareFunc::kNotEqual, CompareFunc::kAlways, CompareFunc::kNever}) {
    RasterSetup d;
    d.depth_func = f;
    expect_identical(d, shader, "depth function");
  }
  RasterSetup off;
  off.depth_test = false;
  expect_identical(off, shader, "no depth test");
  RasterSetup no_write;
  no_write.depth_write = false;
  expect_identical(no_write, shader, "no depth write");
  RasterSetup d24;
  d24.format.depth = DepthFormat::kD24;
  expect_identical(d24, shader, "D24");
  RasterSetup blended;
  blended.blend = true;
  expect_identical(blended, shader, "blending");
  RasterSetup masked;
  masked.color_mask = {true, false, true, false};
  expect_identical(masked, shader, "colour mask");
  RasterSetup scissored;
  scissored.scissor = ScissorRect{13, 7, 131, 77};
  expect_identical(scissored, shader, "scissor");
  RasterSetup attachments;
  attachments.format.colors = {ColorFormat::kRgba8, ColorFormat::kRgba32F};
  attachments.blend = true;
  expect_identical(attachments, shader, "RGBA8 and RGBA32F attachments");
}

TEST(LaneRaster, LaneShaderMatchesTheReference) {
  expect_identical_everywhere(VaryingColorShader<4>{});
}

TEST(LaneRaster, PlainShaderMatchesTheReference) {
  expect_identical_everywhere(&testing::vertex_color);
}

TEST(LaneRaster, DiscardingShaderMatchesTheReference) {
  expect_identical_everywhere(&discarding);
}

TEST(LaneRaster, BatchShaderMatchesTheReference) {
  expect_identical_everywhere(BatchColor{});
}

// VaryingColorShader's colours from the chunks of a chunk shader (shade_chunks): the varyings
// interpolated from the barycentrics it is given.
struct ChunkColor : VaryingColorShader<4> {
  template <typename V>
  FACET_LANE_INLINE void shade_chunks(const TriangleSetup<4>& t, const ChunkLanes<V>* chunks,
                                      int count, ColorLanes<V>* colors) const {
    for (int c = 0; c < count; ++c) {
      const ChunkLanes<V>& k = chunks[c];
      FragmentLanes<4, V> f{};
      const V w = 1.0f / t.inv_w.at(k.l1, k.l2);
      for (std::size_t u = 0; u < 4; ++u) f.varyings[u] = varying_at(t, u, k.l1, k.l2, w);
      shade_lanes(f, colors[c]);
    }
  }
};
static_assert(ChunkFragmentShader<ChunkColor, 4>);
static_assert(!ChunkFragmentShader<VaryingColorShader<4>, 4>);

TEST(LaneRaster, ChunkShaderMatchesTheReference) {
  expect_identical_everywhere(ChunkColor{});
}

// A texture with every texel different, its mipmaps generated: w × h in `format`.
Texture make_texture(TextureFormat format, int w, int h,
                     TextureTarget target = TextureTarget::k2d) {
  Texture t(target, format);
  const int channels = channels_of(format);
  std::vector<std::uint8_t> data(static_cast<std::size_t>(w * h * channels));
  for (std::size_t i = 0; i < data.size(); ++i)
    data[i] = static_cast<std::uint8_t>((i * 37 + i / 5 * 11) % 256);
  t.set_image(0, w, h, 1, data);
  t.generate_mipmaps();
  return t;
}

struct TextureCase {
  const char* what;
  TextureFormat format;
  int width, height;
  TextureFilter min, mag;
  TextureWrap wrap_s, wrap_t;
  TextureFunction function = TextureFunction::kModulate;
  LodLog2 log2 = LodLog2::kPiecewiseLinear;
  TextureTarget target = TextureTarget::k2d;
};

// The textured lane shader (derivatives across the chunks' quads, λ, levels, filters, wraps
// and the texture function in lanes) against the reference, which shades fragment by fragment.
TEST(LaneRaster, TexturedShaderMatchesTheReference) {
  using F = TextureFilter;
  using W = TextureWrap;
  const TextureCase cases[] = {
      {"trilinear, repeat", TextureFormat::kRgba8, 64, 64, F::kLinearMipmapLinear, F::kLinear,
       W::kRepeat, W::kRepeat},
      {"bilinear, mirrored, exact log2", TextureFormat::kRgba8, 32, 16, F::kLinear, F::kLinear,
       W::kMirroredRepeat, W::kMirroredRepeat, TextureFunction::kDecal, LodLog2::kExact},
      {"nearest, border", TextureFormat::kRgb8, 16, 32, F::kNearest, F::kNearest, W::kClampToBorder,
       W::kClampToBorder, TextureFunction::kReplace},
      {"linear-mipmap-nearest, not a power of two", TextureFormat::kL8, 37, 23,
       F::kLinearMipmapNearest, F::kLinear, W::kRepeat, W::kMirroredRepeat,
       TextureFunction::kBlend},
      {"nearest-mipmap-linear, linear magnification (switch-over)", TextureFormat::kLa8, 40, 40,
       F::kNearestMipmapLinear, F::kLinear, W::kClampToEdge, W::kRepeat, TextureFunction::kAdd},
      {"nearest-mipmap-nearest, edge and border", TextureFormat::kRgba8, 8, 64,
       F::kNearestMipmapNearest, F::kNearest, W::kClampToEdge, W::kClampToBorder},
      {"1D (fragment by fragment)", TextureFormat::kRgba8, 64, 1, F::kLinearMipmapLinear,
       F::kLinear, W::kRepeat, W::kRepeat, TextureFunction::kModulate, LodLog2::kExact,
       TextureTarget::k1d},
  };
  VaryingLayout<5> layout;
  layout.derivatives = true;
  for (const TextureCase& c : cases) {
    const Texture texture = make_texture(c.format, c.width, c.height, c.target);
    TextureUnit unit;
    unit.texture = &texture;
    unit.sampler.min_filter = c.min;
    unit.sampler.mag_filter = c.mag;
    unit.sampler.wrap_s = c.wrap_s;
    unit.sampler.wrap_t = c.wrap_t;
    unit.sampler.border_color = {0.2f, 0.9f, 0.4f, 0.6f};
    unit.sampler.lod_log2 = c.log2;
    unit.function = c.function;
    unit.env_color = {0.3f, 0.5f, 0.7f, 0.9f};
    const TexturedColorShader shader(unit);
    static_assert(LaneFragmentShader<TexturedColorShader, 5>);
    expect_identical(RasterSetup{}, shader, c.what, &textured_vertex, layout);
    RasterSetup blended;
    blended.blend = true;
    blended.scissor = ScissorRect{13, 7, 131, 77};
    expect_identical(blended, shader, c.what, &textured_vertex, layout);
  }
}

// The textured scene shows the texture.
TEST(LaneRaster, TheTexturedSceneShowsTheTexture) {
  const Texture texture = make_texture(TextureFormat::kRgba8, 64, 64);
  TextureUnit unit;
  unit.texture = &texture;
  unit.sampler = *sampler_for_filtering("trilinear");
  unit.function = TextureFunction::kReplace;
  VaryingLayout<5> layout;
  layout.derivatives = true;
  const auto colours = [](const Framebuffer& fb) {
    std::set<std::uint32_t> seen;
    for (const Rgba8& p : fb.color().pixels())
      seen.insert(std::uint32_t{p.r} | std::uint32_t{p.g} << 8 | std::uint32_t{p.b} << 16);
    return seen.size();
  };
  const Framebuffer textured = render(scene(7), RasterSetup{}, Path::kLanes8, 0, &textured_vertex,
                                      TexturedColorShader(unit), layout);
  EXPECT_GT(colours(textured), 2000u);
  // A texture of one texel replaces every colour by its own (and the background's).
  const Texture one_texel = make_texture(TextureFormat::kRgba8, 1, 1);
  unit.texture = &one_texel;
  const Framebuffer constant = render(scene(7), RasterSetup{}, Path::kLanes8, 0, &textured_vertex,
                                      TexturedColorShader(unit), layout);
  EXPECT_EQ(colours(constant), 2u);
}

// The scene draws something under each setup (the comparisons above are not of empty images).
TEST(LaneRaster, TheSceneCoversMostOfTheImage) {
  const Framebuffer fb = render(scene(7), RasterSetup{}, Path::kLanes8, 2, VaryingColorShader<4>{});
  int drawn = 0;
  for (const Rgba8& p : fb.color().pixels()) drawn += p != Rgba8{26, 51, 77, 255};
  EXPECT_GT(drawn, fb.width() * fb.height() * 9 / 10);
}

// A compact triangle's edges fit 32 bits over all that the lane paths may evaluate for a tile
// (within 30 columns of its pixel box, in its rows and the one below and above), so they skip
// the check: for triangles of all shapes and sizes around the bound, at any
// sub-pixel offset, the exact check over that whole domain agrees wherever the flag is set, and the
// flag is set on the small triangles the path is for.
TEST(LaneRaster, CompactTrianglesEdgesFit32Bits) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> at(0, 2000), unit(0, 1);
  const PixelRect anywhere{-(1 << 30), -(1 << 30), 1 << 30, 1 << 30};
  int compact = 0;
  for (int i = 0; i < 20000; ++i) {
    // Extents from under a pixel to some hundreds of pixels (the bound is crossed near 100).
    const double size = std::exp2(-2 + 11 * unit(rng));
    WindowVertex<0> v[3];
    const double x = at(rng), y = at(rng);
    for (WindowVertex<0>& w : v) {
      w.x = x + size * (unit(rng) - 0.5);
      w.y = y + size * (unit(rng) - 0.5);
    }
    TriangleSetup<0> t;
    if (!setup_triangle(v[0], v[1], v[2], 0, VaryingLayout<0>{}, true, anywhere, t)) continue;
    if (size < 16) {
      EXPECT_TRUE(t.compact) << size;
    }
    if (!t.compact) continue;
    ++compact;
    const PixelRect& b = t.bounds;
    EXPECT_TRUE(detail::edges_fit_int32(t, b.x0 - 30, b.x1 + 30, b.y0 - 1, b.y1 + 1)) << size;
  }
  EXPECT_GT(compact, 5000);
}

// (Eight lanes only inside AVX2 code, where their helpers are compiled: lanes.hpp.)
FACET_TARGET_AVX2 std::array<std::int32_t, 8> packed_lanes(const simd::F8& v) {
  const ColorLanes<simd::F8> c{v, v, v, v};
  const auto p = detail::pack_rgba8(c);
  std::array<std::int32_t, 8> out{};
  for (int i = 0; i < 8; ++i) out[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(p[i]);
  return out;
}

TEST(LaneRaster, PacksColoursAsTheScalarConversion) {
  if (!simd::avx2()) GTEST_SKIP() << "eight lanes run only with AVX2";
  const simd::F8 v = {-1.0f, 0.0f, 0.001f, 0.5f, 0.998f, 1.0f, 7.0f, std::nanf("")};
  const auto packed = packed_lanes(v);
  for (int i = 0; i < 8; ++i) {
    const Rgba8 expected = to_rgba8(glm::vec4(v[i]));
    const auto u = static_cast<std::uint32_t>(packed[static_cast<std::size_t>(i)]);
    EXPECT_EQ(u & 0xFF, expected.r) << i;
    EXPECT_EQ(u >> 24, expected.a) << i;
  }
}

}  // namespace
}  // namespace facet::pipeline
