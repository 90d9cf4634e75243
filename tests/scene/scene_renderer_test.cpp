// The scene renderer's ordering of translucent objects, fog on unlit objects, output encodings
// and lights attached to nodes. Every scene uses an orthographic camera on [0, 64]² looking
// down −z from the origin, so z = 0.5 lies in front of z = −0.5 and an object's fog depth is −z.
#include "facet/scene/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/any_image.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/core/transfer.hpp"
#include "facet/pipeline/cube_map.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/scene/scene_file.hpp"
#include "facet/shading/environment_mapping.hpp"
#include "support/temp_dir.hpp"

namespace facet::scene {
namespace {

// An axis-aligned square from (x0, y0) to (x1, y1) at depth z, as a scene object.
std::string square(float x0, float y0, float x1, float y1, float z, const std::string& color) {
  const auto p = [&](float x, float y) {
    return "[" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + "]";
  };
  return R"({"positions": [)" + p(x0, y0) + "," + p(x1, y0) + "," + p(x1, y1) + "," + p(x0, y1) +
         R"(], "indices": [0, 1, 2, 0, 2, 3], "color": )" + color + "}";
}

Scene scene_of(const std::string& objects, const std::string& extra = "") {
  const std::string text = R"({"size": [64, 64], "background": [0, 0, 0, 1],
    "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64,
               "near": -1, "far": 1}, )" +
                           extra + R"("objects": [)" + objects + "]}";
  return parse_scene(text, "s.json", ".");
}

std::string error_of_scene(const std::string& text) {
  try {
    parse_scene(text, "s.json", ".");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A pixel of the image in scene coordinates (images have row 0 at the bottom, as the window).
Rgba8 at(const ImageRgba8& image, int x, int y) {
  return image(x, y);
}

void expect_near(Rgba8 p, int r, int g, int b, const char* where) {
  EXPECT_NEAR(p.r, r, 1) << where;
  EXPECT_NEAR(p.g, g, 1) << where;
  EXPECT_NEAR(p.b, b, 1) << where;
}

TEST(SceneRenderer, TranslucentObjectsBlendOverOpaqueOnesAndHideNothing) {
  // Listed translucent first: the renderer still draws the opaque blue square first. The red
  // half-transparent square in front tints it; the green one behind it is hidden by it but seen
  // beside it.
  const Scene s = scene_of(square(4, 4, 40, 40, 0.5f, "[1, 0, 0, 0.5]") + "," +
                           square(24, 24, 60, 60, -0.8f, "[0, 1, 0, 0.5]") + "," +
                           square(16, 16, 48, 48, -0.5f, "[0, 0, 1, 1]"));
  ASSERT_TRUE(s.objects[0].translucent());
  ASSERT_FALSE(s.objects[2].translucent());
  const ImageRgba8 image = render_scene(s, {0});
  expect_near(at(image, 8, 8), 128, 0, 0, "red over the background");
  expect_near(at(image, 30, 30), 128, 0, 128, "red over blue (green hidden behind blue)");
  expect_near(at(image, 44, 44), 0, 0, 255, "blue, green hidden");
  expect_near(at(image, 56, 56), 0, 128, 0, "green over the background");
  expect_near(at(image, 20, 20), 128, 0, 128, "red over blue");
}

// A texture whose texels' alpha is below 1 makes its object translucent: drawn after the opaque
// ones and blended, so the opaque square behind it shows through — except with DECAL, which
// keeps the fragment's own alpha.
TEST(SceneRenderer, TextureAlphaMakesAnObjectTranslucent) {
  const facet::testing::TempDir dir;
  ImageRgba8 glass(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) glass(x, y) = {255, 255, 255, 64};
  write_image(dir.file("glass.png"), ByteImageView(glass));
  auto scene = [&](const char* function) {
    const std::string text = std::string(R"({"size": [64, 64], "background": [0, 0, 0, 1],
      "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64,
                 "near": -1, "far": 1},
      "objects": [
        {"positions": [[0, 0, 0.5], [64, 0, 0.5], [64, 64, 0.5], [0, 64, 0.5]],
         "indices": [0, 1, 2, 0, 2, 3], "mapping": "plane",
         "texture": {"image": "glass.png", "function": ")") +
                             function + R"("}},
        )" + square(16, 16, 48, 48, -0.5f, "[0, 0, 1, 1]") +
                             "]}";
    return parse_scene(text, dir.file("s.json"), dir.path());
  };
  const Scene modulated = scene("modulate");
  ASSERT_TRUE(modulated.objects[0].textures[0].translucent_texels);
  EXPECT_TRUE(modulated.objects[0].translucent());
  const ImageRgba8 image = render_scene(modulated, {0});
  // 64/255 of white over blue, and over the black background.
  expect_near(at(image, 32, 32), 64, 64, 255, "white glass over the blue square");
  expect_near(at(image, 4, 4), 64, 64, 64, "white glass over the background");
  const Scene decal = scene("decal");
  EXPECT_FALSE(decal.objects[0].translucent());
  expect_near(at(render_scene(decal, {0}), 32, 32), 255, 255, 255, "decal: opaque, hides blue");
}

TEST(SceneRenderer, TranslucentObjectsAreDrawnFarthestFirst) {
  // Over white: far green then near red gives red·½ + (green·½ + white·½)·½ = (¾, ½, ¼).
  const std::string near = square(8, 8, 40, 40, 0.5f, "[1, 0, 0, 0.5]");
  const std::string far = square(24, 24, 56, 56, -0.5f, "[0, 1, 0, 0.5]");
  const std::string white = square(0, 0, 64, 64, -0.9f, "[1, 1, 1, 1]");
  const ImageRgba8 a = render_scene(scene_of(near + "," + far + "," + white), {0});
  const ImageRgba8 b = render_scene(scene_of(white + "," + far + "," + near), {0});
  expect_near(at(a, 32, 32), 191, 128, 64, "overlap");
  EXPECT_EQ(a.pixels()[0], b.pixels()[0]);
  for (std::size_t i = 0; i < a.pixel_count(); ++i) ASSERT_EQ(a.pixels()[i], b.pixels()[i]) << i;
}

TEST(SceneRenderer, ATranslucentMeshsOwnTrianglesAreSortedBackToFront) {
  // One object: a near red square listed before a far green one, each half transparent.
  Scene s = scene_of(square(8, 8, 40, 40, 0.5f, "[1, 1, 1, 0.5]"));
  geom::Mesh mesh = *s.objects[0].mesh;
  mesh.colors.assign(4, {1, 0, 0, 1});
  const glm::vec3 far[4] = {{24, 24, -0.5f}, {56, 24, -0.5f}, {56, 56, -0.5f}, {24, 56, -0.5f}};
  for (const glm::vec3& p : far) {
    mesh.positions.push_back(p);
    mesh.colors.push_back({0, 1, 0, 1});
  }
  for (std::uint32_t i : {4u, 5u, 6u, 4u, 6u, 7u}) mesh.indices.push_back(i);
  s.objects[0].mesh = std::make_shared<const geom::Mesh>(mesh);
  const ImageRgba8 image = render_scene(s, {0});
  // Green first, then red over it: (½, ¼, 0).
  expect_near(at(image, 32, 32), 128, 64, 0, "overlap");
}

TEST(SceneRenderer, FogReachesUnlitObjects) {
  // Linear fog from 0 to 1: at depth 0.5 half the fog colour; the background keeps its colour.
  const Scene s =
      scene_of(square(8, 8, 56, 56, -0.5f, "[1, 0, 0, 1]"),
               R"("fog": {"mode": "linear", "color": [0, 0, 1], "start": 0, "end": 1},)");
  ASSERT_TRUE(s.fog.has_value());
  const ImageRgba8 image = render_scene(s, {0});
  expect_near(at(image, 32, 32), 128, 0, 128, "fogged");
  expect_near(at(image, 2, 2), 0, 0, 0, "background");
}

TEST(SceneRenderer, EncodesLinearColoursForDisplay) {
  const Scene s = scene_of(square(0, 0, 64, 64, 0, "[0.5, 0.25, 0.0, 1]"));
  RenderOptions options{0};
  const Rgba8 linear = at(render_scene(s, options), 32, 32);
  expect_near(linear, 128, 64, 0, "linear");
  options.encoding = OutputEncoding::kSrgb;
  const Rgba8 srgb = at(render_scene(s, options), 32, 32);
  EXPECT_EQ(srgb.r, srgb_encode_8(0.5f));
  EXPECT_EQ(srgb.g, srgb_encode_8(0.25f));
  EXPECT_EQ(srgb.b, 0);
  options.encoding = OutputEncoding::kGamma;
  options.gamma = 2.2;
  const Rgba8 gamma = at(render_scene(s, options), 32, 32);
  EXPECT_EQ(gamma.r, std::lround(255 * std::pow(0.5, 1 / 2.2)));
  EXPECT_EQ(gamma.g, std::lround(255 * std::pow(0.25, 1 / 2.2)));
  options.gamma = 0;
  EXPECT_THROW(render_scene(s, options), Error);
}

TEST(SceneRenderer, ANodesLightsMoveWithIt) {
  // A point light at the origin of a node translated to (1, 2, 3) and turned 90° about z: the
  // light sits at (1, 2, 3) and its spot direction +x turns to +y.
  const Scene s = scene_of(R"({"transform": [{"translate": [1, 2, 3]}, {"rotate": [90, 0, 0, 1]}],
      "lights": [{"type": "spot", "position": [0, 0, 0], "spot_direction": [1, 0, 0]}]})");
  ASSERT_EQ(s.lights.size(), 1u);
  const shading::Light& l = s.lights[0].light;
  EXPECT_FLOAT_EQ(l.position.x, 1);
  EXPECT_FLOAT_EQ(l.position.y, 2);
  EXPECT_FLOAT_EQ(l.position.z, 3);
  EXPECT_FLOAT_EQ(l.position.w, 1);
  EXPECT_NEAR(l.spot_direction.x, 0, 1e-6);
  EXPECT_NEAR(l.spot_direction.y, 1, 1e-6);
  EXPECT_FALSE(s.lights[0].in_eye_space);
}

}  // namespace
}  // namespace facet::scene

namespace facet::scene {
namespace {

// Jittered antialiasing: with 16 passes on a 4 × 4 grid of offsets, a pixel cut by a vertical
// edge at x = 20.3 takes the share of the grid's columns inside: one of four (0.125 < 0.3 <
// 0.375), where its exact area is 0.3; pixels away from the edge stay exact.
TEST(SceneRenderer, JitteredPassesAntialiasEdges) {
  const Scene s = scene_of(square(0, 0, 20.3f, 64, 0, "[1, 1, 1, 1]"));
  RenderOptions options{0};
  options.accumulation = {.passes = 16, .jitter = true};
  const ImageRgba8 image = render_scene(s, options);
  EXPECT_EQ(at(image, 19, 30).r, 255);
  EXPECT_EQ(at(image, 21, 30).r, 0);
  EXPECT_NEAR(at(image, 20, 30).r, 255 / 4.0, 1);
  // A slanted edge: every pixel within 1/4 (a column of the grid) of its exact coverage.
  const Scene t = parse_scene(R"({"size": [64, 64], "background": [0, 0, 0, 1],
    "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64, "near": -1, "far": 1},
    "objects": [{"positions": [[0, 0, 0], [64, 0, 0], [0, 48, 0]], "color": [1, 1, 1, 1]}]})",
                              "t.json", ".");
  const ImageRgba8 slanted = render_scene(t, options);
  for (int x = 0; x < 64; ++x)
    for (int y = 0; y < 64; ++y) {
      // Exact coverage of the pixel under the edge y = 48 − 0.75x, by fine sampling.
      int inside = 0;
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i)
          inside += (y + (j + 0.5) / 32) < 48 - 0.75 * (x + (i + 0.5) / 32);
      EXPECT_NEAR(at(slanted, x, y).r / 255.0, inside / 1024.0, 0.25 + 1 / 255.0) << x << "," << y;
    }
}

// Motion blur: a white 8 × 8 square moving 16 pixels right over the shutter leaves a trail whose
// total brightness is the still square's, spread over 24 columns.
TEST(SceneRenderer, MotionBlurSpreadsAMovingObjectOverItsPath) {
  Scene s = scene_of(square(8, 28, 16, 36, 0, "[1, 1, 1, 1]"));
  s.objects[0].motion = Motion{.translate = {16, 0, 0}};
  RenderOptions options{0};
  options.accumulation = {.passes = 32, .motion_blur = true};
  const ImageRgba8 image = render_scene(s, options);
  double total = 0;
  int lit_columns = 0;
  for (int x = 0; x < 64; ++x) {
    total += at(image, x, 32).r / 255.0;
    lit_columns += at(image, x, 32).r > 0;
  }
  EXPECT_NEAR(total, 8, 0.1);
  EXPECT_EQ(lit_columns, 24);
  EXPECT_LT(at(image, 8, 32).r, at(image, 16, 32).r);  // the ends of the trail are fainter
  // Without --motion-blur the passes draw it in place.
  options.accumulation.motion_blur = false;
  options.accumulation.jitter = true;
  EXPECT_EQ(at(render_scene(s, options), 12, 32).r, 255);
}

// Depth of field: with the lens open, what lies on the focal plane stays sharp and what lies far
// behind it blurs.
TEST(SceneRenderer, DepthOfFieldBlursAwayFromTheFocalPlane) {
  const std::string sharp = R"({"positions": [[-1, -1, -5], [0, -1, -5], [0, 1, -5], [-1, 1, -5]],
      "indices": [0, 1, 2, 0, 2, 3], "color": [1, 1, 1, 1]})";
  const std::string far =
      R"({"positions": [[0.5, -4, -20], [8, -4, -20], [8, 4, -20], [0.5, 4, -20]],
      "indices": [0, 1, 2, 0, 2, 3], "color": [1, 1, 1, 1]})";
  const Scene s = parse_scene(R"({"size": [64, 64], "background": [0, 0, 0, 1],
    "camera": {"type": "perspective", "eye": [0, 0, 0], "at": [0, 0, -1], "fovy": 40, "near": 1,
               "far": 50},
    "objects": [)" + sharp + "," + far +
                                  "]}",
                              "s.json", ".");
  RenderOptions pinhole{0}, lens{0};
  lens.accumulation = {.passes = 32, .aperture = 0.6f, .focal_distance = 5};
  const ImageRgba8 a = render_scene(s, pinhole), b = render_scene(s, lens);
  // A row through both: the near square's edges keep their pixels; the far one's edge spreads.
  auto edge_width = [](const ImageRgba8& image, int x0, int x1) {
    int partial = 0;
    for (int x = x0; x < x1; ++x) {
      const int v = image(x, 32).r;
      partial += v > 8 && v < 247;
    }
    return partial;
  };
  EXPECT_LE(edge_width(b, 0, 34), edge_width(a, 0, 34) + 2);
  EXPECT_GE(edge_width(b, 33, 64), edge_width(a, 33, 64) + 3);
}

TEST(SceneRenderer, AccumulationRefusesBadPasses) {
  const Scene s = scene_of(square(0, 0, 8, 8, 0, "[1, 1, 1, 1]"));
  RenderOptions options{0};
  options.accumulation.passes = 0;
  EXPECT_THROW(render_scene(s, options), Error);
  options.accumulation = {.passes = 4, .aperture = 1, .focal_distance = 0};
  EXPECT_THROW(render_scene(s, options), Error);
}

}  // namespace
}  // namespace facet::scene

namespace facet::scene {
namespace {

// Shadow mapping in a scene: a Phong-shaded floor under a small square, lit by one directional
// light from +z tilted to +x. On the floor, the square's shadow falls 20 pixels to its left
// (depth difference 80, tangent 0.25): there the floor has only the global ambient; beside it the
// light's full diffuse term.
TEST(SceneRenderer, ShadowMapsDarkenTheOccludedFloor) {
  for (const char* shading : {"phong", "gouraud", "flat"}) {
    SCOPED_TRACE(shading);
    const std::string text = std::string(R"({"size": [64, 64], "background": [0, 0, 0, 1],
    "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64,
               "near": -100, "far": 100},
    "lights": [{"type": "directional", "direction": [0.25, 0, 1], "color": [1, 1, 1]}],
    "lighting": {"ambient": [0.2, 0.2, 0.2]},
    "shadows": {"light": 0, "size": 512, "filter": "nearest"},
    "objects": [
      {"positions": [[0, 0, -40], [64, 0, -40], [64, 64, -40], [0, 64, -40]],
       "indices": [0, 1, 2, 0, 2, 3], "shading": ")") +
                             shading + R"(", "casts_shadow": false,
       "material": {"ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [0, 0, 0]}},
      {"positions": [[20, 24, 40], [36, 24, 40], [36, 40, 40], [20, 40, 40]],
       "indices": [0, 1, 2, 0, 2, 3], "color": [0, 0, 1, 1]}]})";
    const Scene s = parse_scene(text, "s.json", ".");
    const ImageRgba8 image = render_scene(s, {0});
    // Lit: 0.2 ambient + cos(angle) = 1/|(0.25, 0, 1)| ≈ 0.970 diffuse, clamped to 1.
    expect_near(at(image, 50, 32), 255, 255, 255, "lit floor");
    expect_near(at(image, 8, 32), 51, 51, 51, "floor in the square's shadow");
    expect_near(at(image, 8, 10), 255, 255, 255, "below the shadow");
    expect_near(at(image, 28, 32), 0, 0, 255, "the square itself");
    // Without shadows the whole floor is lit.
    Scene bright = s;
    bright.shadows.reset();
    expect_near(at(render_scene(bright, {0}), 8, 32), 255, 255, 255, "no shadows");
    EXPECT_NE(error_of_scene(R"({"lights": [{"type": "directional", "direction": [0, 0, 1]}],
                               "shadows": {"light": 1}})")
                  .find("shadows.light"),
              std::string::npos);
  }
}

// A slide projector straight above a floor (eye = world coordinates) throws a 2×2 slide onto the
// square its frustum meets the floor in, each quadrant the colour of its texel and the right way
// round, lit as its light lights (the cosine of each point's angle to the light); outside the
// frustum, and on every object type that is lit, the projector's light does not fall.
TEST(SceneRenderer, AProjectorThrowsItsSlideIntoTheFrustum) {
  // Distance 100 to the floor, tan(fovy/2) = 0.16: the slide covers [16, 48]².
  const float fovy = static_cast<float>(2 * std::atan(0.16) * 180 / 3.14159265358979323846);
  for (const char* shading : {"phong", "gouraud", "flat"}) {
    SCOPED_TRACE(shading);
    const std::string text = std::string(R"({"size": [64, 64], "background": [0, 0, 0, 1],
      "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64,
                 "near": -100, "far": 100},
      "lights": [{"type": "point", "position": [32, 32, 60], "color": [1, 1, 1]}],
      "lighting": {"ambient": [0, 0, 0]},
      "projector": {"light": 0, "at": [32, 32, -40], "fovy": )") +
                             std::to_string(fovy) + R"(,
                    "texture": {"checkerboard": true, "filter": "nearest"}},
      "objects": [
        {"positions": [[0, 0, -40], [64, 0, -40], [64, 64, -40], [0, 64, -40]],
         "indices": [0, 1, 2, 0, 2, 3], "shading": ")" +
                             shading + R"(",
         "material": {"diffuse": [1, 1, 1], "specular": [0, 0, 0]}}]})";
    Scene s = parse_scene(text, "s.json", ".");
    ASSERT_TRUE(s.projector.has_value());
    EXPECT_EQ(s.projector->slide.sampler.wrap_s, pipeline::TextureWrap::kClampToBorder);
    // The slide: red, green along s (x); blue, white along t (y).
    ImageRgba8 slide(2, 2);
    slide(0, 0) = {255, 0, 0, 255};
    slide(1, 0) = {0, 255, 0, 255};
    slide(0, 1) = {0, 0, 255, 255};
    slide(1, 1) = {255, 255, 255, 255};
    s.projector->slide.texture = std::make_shared<const pipeline::Texture>(
        pipeline::texture_from_image(ByteImageView(slide)));
    const ImageRgba8 image = render_scene(s, {0});
    // Gouraud lights the floor's corners: the cosine there, interpolated.
    const bool per_vertex = std::string(shading) != "phong";
    auto lit = [&](int x, int y) {
      const double dx = 32 - (x + 0.5), dy = 32 - (y + 0.5);
      if (!per_vertex) return 255 * 100 / std::sqrt(dx * dx + dy * dy + 100 * 100);
      return 255 * 100 / std::sqrt(2 * 32.0 * 32.0 + 100 * 100);  // corners, all alike
    };
    const int a = static_cast<int>(std::lround(lit(24, 24)));
    expect_near(at(image, 24, 24), a, 0, 0, "lower left: red");
    expect_near(at(image, 40, 24), 0, static_cast<int>(std::lround(lit(40, 24))), 0,
                "lower right: green");
    expect_near(at(image, 24, 40), 0, 0, static_cast<int>(std::lround(lit(24, 40))),
                "upper left: blue");
    const int w = static_cast<int>(std::lround(lit(40, 40)));
    expect_near(at(image, 40, 40), w, w, w, "upper right: white");
    for (const auto& [x, y] : {std::pair{8, 32}, {56, 32}, {32, 8}, {32, 56}, {15, 15}})
      expect_near(at(image, x, y), 0, 0, 0, "outside the frustum");
  }
  // The projector's light must have a position, and the named light must exist.
  EXPECT_NE(error_of_scene(R"({"lights": [{"type": "directional", "direction": [0, 0, 1]}],
                               "projector": {"at": [0, 0, 0], "texture": {"checkerboard": true}}})")
                .find("projector.light"),
            std::string::npos);
  EXPECT_NE(error_of_scene(R"({"lights": [{"type": "point", "position": [0, 0, 1]}],
                               "projector": {"light": 1, "at": [0, 0, 0],
                                             "texture": {"checkerboard": true}}})")
                .find("projector.light"),
            std::string::npos);
  EXPECT_NE(error_of_scene(R"({"lights": [{"type": "point", "position": [0, 0, 1]}],
                               "projector": {"at": [0, 0, 0]}})")
                .find("projector"),
            std::string::npos);
  EXPECT_NE(error_of_scene(R"({"lights": [{"type": "point", "position": [0, 1, 0]}],
                               "projector": {"at": [0, 0, 0], "texture": {"checkerboard": true}}})")
                .find("projector.up"),
            std::string::npos);
}

}  // namespace
}  // namespace facet::scene

namespace facet::scene {
namespace {

// A cube map rendered from the origin of a room of six coloured walls, two of them split in
// halves, reads back each wall in its direction: the faces are picked and oriented as GL's
// cube-map table reads them.
// A room of six coloured walls at ±2 about the origin, two of them split in halves.
std::string room_walls() {
  auto wall = [](glm::vec3 c, glm::vec3 u, glm::vec3 v, const std::string& color) {
    auto p = [&](float a, float b) {
      const glm::vec3 q = c + a * u + b * v;
      return "[" + std::to_string(q.x) + "," + std::to_string(q.y) + "," + std::to_string(q.z) +
             "]";
    };
    return R"({"positions": [)" + p(-1, -1) + "," + p(1, -1) + "," + p(1, 1) + "," + p(-1, 1) +
           R"(], "indices": [0, 1, 2, 0, 2, 3], "color": )" + color + "}";
  };
  return
      // +x: z > 0 red, z < 0 orange.
      wall({2, 0, 1}, {0, 2, 0}, {0, 0, 1}, "[1, 0, 0, 1]") + "," +
      wall({2, 0, -1}, {0, 2, 0}, {0, 0, 1}, "[1, 0.5, 0, 1]") + "," +
      wall({-2, 0, 0}, {0, 2, 0}, {0, 0, 2}, "[0, 1, 0, 1]") + "," +
      wall({0, 2, 0}, {2, 0, 0}, {0, 0, 2}, "[0, 0, 1, 1]") + "," +
      wall({0, -2, 0}, {2, 0, 0}, {0, 0, 2}, "[1, 1, 0, 1]") + "," +
      // +z: y > 0 cyan, y < 0 white.
      wall({0, 1, 2}, {2, 0, 0}, {0, 1, 0}, "[0, 1, 1, 1]") + "," +
      wall({0, -1, 2}, {2, 0, 0}, {0, 1, 0}, "[1, 1, 1, 1]") + "," +
      wall({0, 0, -2}, {2, 0, 0}, {0, 2, 0}, "[1, 0, 1, 1]");
}

TEST(SceneRenderer, RenderedCubeMapsSeeEachDirection) {
  const std::string walls = room_walls();
  const Scene s = scene_of(walls);
  const auto cube = render_cube_map(s, glm::vec3(0), 16, nullptr, 0);
  pipeline::Sampler sampler;
  sampler.min_filter = sampler.mag_filter = pipeline::TextureFilter::kNearest;
  auto seen = [&](glm::vec3 d) {
    return glm::vec3(pipeline::texture_cube_lod(*cube, sampler, d, 0));
  };
  EXPECT_EQ(seen({1, 0, 0.5f}), glm::vec3(1, 0, 0));
  EXPECT_EQ(seen({1, 0.3f, -0.5f}), glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(seen({-1, 0.2f, 0.1f}), glm::vec3(0, 1, 0));
  EXPECT_EQ(seen({0.1f, 1, -0.2f}), glm::vec3(0, 0, 1));
  EXPECT_EQ(seen({0.2f, -1, 0.3f}), glm::vec3(1, 1, 0));
  EXPECT_EQ(seen({0.4f, 0.5f, 1}), glm::vec3(0, 1, 1));
  EXPECT_EQ(seen({-0.4f, -0.5f, 1}), glm::vec3(1, 1, 1));
  EXPECT_EQ(seen({0.3f, 0.1f, -1}), glm::vec3(1, 0, 1));

  // The sphere map made from it: the mirror ball seen along −z in eye coordinates, each point
  // of the disc showing the wall its reflection meets; a camera turned 90° about y sees
  // another wall at the same point.
  const pipeline::Texture sphere = shading::sphere_map_from_cube(*cube, glm::mat3(1), 64);
  auto on_ball = [&](const pipeline::Texture& map, glm::vec2 st) {
    return glm::vec3(pipeline::texture_lod(map, sampler, {st, 0}, 0));
  };
  EXPECT_EQ(on_ball(sphere, {0.5f, 0.6f}), glm::vec3(0, 1, 1));   // +z, above: cyan
  EXPECT_EQ(on_ball(sphere, {0.5f, 0.4f}), glm::vec3(1, 1, 1));   // +z, below: white
  EXPECT_EQ(on_ball(sphere, {0.84f, 0.5f}), glm::vec3(1, 0, 0));  // +x, in front: red
  EXPECT_EQ(on_ball(sphere, {0.15f, 0.5f}), glm::vec3(0, 1, 0));  // −x
  EXPECT_EQ(on_ball(sphere, {0.5f, 0.85f}), glm::vec3(0, 0, 1));  // +y
  EXPECT_EQ(on_ball(sphere, {0.5f, 0.15f}), glm::vec3(1, 1, 0));  // −y
  EXPECT_EQ(on_ball(sphere, {0.99f, 0.5f}), glm::vec3(1, 0, 1));  // near the rim: behind, −z
  const glm::mat3 turned = glm::mat3(glm::rotate(glm::mat4(1), glm::radians(90.0f), {0, 1, 0}));
  const pipeline::Texture side = shading::sphere_map_from_cube(*cube, turned, 64);
  EXPECT_EQ(on_ball(side, {0.6f, 0.5f}), glm::vec3(1, 0.5f, 0));  // eye +z is world +x
  EXPECT_THROW(shading::sphere_map_from_cube(sphere, turned, 64), Error);
  EXPECT_THROW(shading::sphere_map_from_cube(*cube, turned, 2), Error);
}

// A mirror ball in the middle of the room shows the same walls through a sphere map as through
// the cube map it is made from, away from its silhouette (where a sphere map's rim squeezes the
// whole back hemisphere into a ring): within 16/255 on 86% of the pixels whose normal is within
// 45° of the view (measured; the rest lie on the walls' edges, which the sphere map's second
// resampling softens), and the room around the ball identical.
TEST(SceneRenderer, ASphereMappedMirrorShowsWhatTheCubeMappedOneDoes) {
  auto render = [](const char* map) {
    const std::string text = std::string(R"({"size": [96, 96], "background": [0, 0, 0, 1],
      "camera": {"type": "perspective", "eye": [0, 0, 1.9], "at": [0, 0, 0], "fovy": 60,
                 "near": 0.05, "far": 10},
      "lights": [{"type": "directional", "direction": [0, 0, 1], "color": [0, 0, 0]}],
      "lighting": {"ambient": [0, 0, 0]},
      "objects": [)") + room_walls() +
                             R"(, {"mesh": "sphere", "transform": [{"scale": [0.5, 0.5, 0.5]}],
          "material": {"diffuse": [0, 0, 0], "specular": [0, 0, 0]},
          "environment": {"map": ")" +
                             map + R"(", "reflectivity": 1, "size": 64}}]})";
    return render_scene(parse_scene(text, "s.json", "."), {0});
  };
  const ImageRgba8 cube = render("cube"), sphere = render("sphere");
  // The ball covers 22.7 pixels' radius around the centre (asin(0.5 / 1.9) against 30°); inside
  // 16 of them its normal is within 45° of the view.
  int inside = 0, close = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const double r = std::hypot(x + 0.5 - 48, y + 0.5 - 48);
      const Rgba8 a = cube(x, y), b = sphere(x, y);
      const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
      if (r > 24) {
        EXPECT_EQ(d, 0) << "the room itself at " << x << ", " << y;
      } else if (r < 16) {
        ++inside;
        close += d <= 16;
      }
    }
  EXPECT_GT(inside, 700);
  EXPECT_GE(close, inside * 80 / 100);
  EXPECT_NE(error_of_scene(R"({"objects": [{"mesh": "sphere",
      "environment": {"map": "sphere", "faces": ["a", "b", "c", "d", "e", "f"]}}]})")
                .find("environment.faces"),
            std::string::npos);
  EXPECT_NE(error_of_scene(R"({"objects": [{"mesh": "sphere",
      "environment": {"image": "ball.png"}}]})")
                .find("environment.image"),
            std::string::npos);
}

}  // namespace
}  // namespace facet::scene

namespace facet::scene {
namespace {

// Render to texture: a screen showing the scene through a second camera. The second camera
// looks at the red square alone (the screen itself is left out of its view), so the screen's
// middle shows red and its rim the background.
TEST(SceneRenderer, RenderedViewsTextureAScreen) {
  const std::string text = R"({"size": [64, 64], "background": [0, 0, 0, 1],
    "camera": {"type": "ortho", "left": 0, "right": 64, "bottom": 0, "top": 64, "near": -1, "far": 1},
    "objects": [
      {"positions": [[100, 100, 0], [104, 100, 0], [104, 104, 0], [100, 104, 0]],
       "indices": [0, 1, 2, 0, 2, 3], "color": [1, 0, 0, 1]},
      {"positions": [[0, 0, 0], [64, 0, 0], [64, 64, 0], [0, 64, 0]],
       "indices": [0, 1, 2, 0, 2, 3], "mapping": "plane",
       "texture": {"render": {"camera": {"type": "ortho", "left": 98, "right": 106, "bottom": 98,
                                         "top": 106, "near": -1, "far": 1}, "size": [32, 32]},
                   "filter": "nearest", "function": "replace"}}]})";
  const Scene s = parse_scene(text, "s.json", ".");
  ASSERT_TRUE(s.objects[1].textures[0].rendered.has_value());
  const ImageRgba8 image = render_scene(s, {0});
  expect_near(at(image, 32, 32), 255, 0, 0, "the red square, seen through the second camera");
  expect_near(at(image, 4, 4), 0, 0, 0, "the second view's background");
  expect_near(at(image, 60, 32), 0, 0, 0, "the second view's background");
}

}  // namespace
}  // namespace facet::scene
