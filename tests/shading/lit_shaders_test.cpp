// The built-in lit shaders. Gouraud shading against Mesa's fixed-function lighting (OSMesa): a
// sphere and a floor under a directional light, a point light with attenuation and a spot
// light, in several materials, agree within 2/255 per channel on at least 99% of the pixels
// either renderer covers; the rest lie on silhouettes, where the two rasterizers' sub-pixel
// rounding differs. Flat and Phong shading by their properties.
#include "facet/shading/lit_shaders.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/geom/builtin_meshes.hpp"
#include "facet/xform/normal_matrix.hpp"
#include "reference/osmesa_reference.hpp"
#include "support/isa_limit.hpp"
#include "support/lit_scenes.hpp"

namespace facet::shading {
namespace {

using testing::agreement;
using testing::Case;
using testing::cases;
using testing::kSize;
using testing::mesa_scene;
using testing::sphere_and_floor;
using testing::uniforms_for;

ImageRgba8 facet_image(const geom::Mesh& mesh, const LitUniforms& u, ShadingMode mode) {
  pipeline::Framebuffer fb(kSize, kSize,
                           pipeline::FramebufferFormat{.depth = pipeline::DepthFormat::kD24});
  fb.clear_color({0, 0, 0, 1});
  pipeline::Renderer r(2);
  r.state().depth_test = true;
  draw_lit(r, fb, mesh, u, mode);
  return fb.color();
}

ImageRgba8 mesa_image(const geom::Mesh& mesh, const LitUniforms& u, bool flat) {
  return reference::osmesa_lit(kSize, kSize, mesa_scene(mesh, u, flat), {0, 0, 0, 1});
}

TEST(LitShaders, GouraudMatchesMesaFixedFunctionLighting) {
  const geom::Mesh mesh = sphere_and_floor();
  int index = 0;
  for (const Case& c : cases()) {
    const LitUniforms u = uniforms_for(c);
    const ImageRgba8 ours = facet_image(mesh, u, ShadingMode::kGouraud);
    const ImageRgba8 mesa = mesa_image(mesh, u, false);
    int covered = 0;
    const double share = agreement(ours, mesa, 2, &covered);
    EXPECT_GT(covered, kSize * kSize / 4) << "case " << index;
    // Shaded, not flat: many distinct colours.
    std::set<std::uint32_t> colours;
    for (const Rgba8& p : ours.pixels())
      colours.insert(std::uint32_t(p.r) << 16 | std::uint32_t(p.g) << 8 | p.b);
    EXPECT_GT(colours.size(), 100u) << "case " << index;
    EXPECT_GE(share, 0.99) << "case " << index;
    ++index;
  }
}

TEST(LitShaders, FlatMatchesMesaToo) {
  // GL's flat shading takes the provoking (last) vertex's lit colour.
  const geom::Mesh mesh = sphere_and_floor();
  const LitUniforms u = uniforms_for(cases()[0]);
  int covered = 0;
  EXPECT_GE(
      agreement(facet_image(mesh, u, ShadingMode::kFlat), mesa_image(mesh, u, true), 2, &covered),
      0.99);
}

TEST(LitShaders, FogMatchesMesaInEveryMode) {
  // The camera is about 7.4 from the sphere's centre: the fog varies across the scene in each
  // mode, towards a fog colour unlike the lit colours.
  const geom::Mesh mesh = sphere_and_floor();
  Fog linear{FogMode::kLinear, {0.5f, 0.6f, 0.7f}, 1, 5, 10};
  Fog exp{FogMode::kExponential, {0.5f, 0.6f, 0.7f}, 0.15f};
  Fog exp2{FogMode::kExponentialSquared, {0.5f, 0.6f, 0.7f}, 0.12f};
  for (const Fog& fog : {linear, exp, exp2}) {
    LitUniforms u = uniforms_for(cases()[0]);
    u.fog = fog;
    const ImageRgba8 ours = facet_image(mesh, u, ShadingMode::kGouraud);
    u.fog.reset();
    const ImageRgba8 clear = facet_image(mesh, u, ShadingMode::kGouraud);
    u.fog = fog;
    int covered = 0;
    EXPECT_GE(agreement(ours, mesa_image(mesh, u, false), 2, &covered), 0.99)
        << "mode " << static_cast<int>(fog.mode);
    // The fog is there: most covered pixels changed.
    int changed = 0;
    for (std::size_t i = 0; i < ours.pixel_count(); ++i)
      changed += std::abs(ours.pixels()[i].b - clear.pixels()[i].b) > 8;
    EXPECT_GT(changed, covered / 2) << "mode " << static_cast<int>(fog.mode);
  }
}

TEST(LitShaders, PhongFogsByTheFragmentsEyeDepth) {
  // Full fog beyond the scene: every lit pixel takes the fog colour, in Phong as in Gouraud.
  const geom::Mesh mesh = sphere_and_floor();
  LitUniforms u = uniforms_for(cases()[0]);
  u.fog = Fog{FogMode::kLinear, {0.2f, 0.4f, 0.6f}, 1, 0, 1};
  for (ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    const ImageRgba8 image = facet_image(mesh, u, mode);
    int fogged = 0, other = 0;
    for (const Rgba8& p : image.pixels()) {
      if (p == Rgba8{0, 0, 0, 255}) continue;
      (p == Rgba8{51, 102, 153, 255} ? fogged : other)++;
    }
    EXPECT_GT(fogged, kSize * kSize / 4);
    EXPECT_EQ(other, 0);
  }
}

TEST(LitShaders, PhongGivesTheSameImageInFourAndEightLanes) {
  // Eight lanes as AVX-512 and as AVX2 where the processor has them, four as SSE: the same
  // operations in every lane, so the same pixels. (Without them the images come from fewer
  // forms.)
  const geom::Mesh mesh = sphere_and_floor();
  for (const Case& c : cases()) {
    const LitUniforms u = uniforms_for(c);
    const ImageRgba8 narrow = [&] {
      const testing::ScopedIsaLimit sse(simd::Isa::kSse);
      return facet_image(mesh, u, ShadingMode::kPhong);
    }();
    for (simd::Isa isa : {simd::Isa::kAvx2, simd::Isa::kAvx512}) {
      const testing::ScopedIsaLimit limit(isa);
      const ImageRgba8 wide = facet_image(mesh, u, ShadingMode::kPhong);
      ASSERT_EQ(wide.pixel_count(), narrow.pixel_count());
      for (std::size_t i = 0; i < wide.pixel_count(); ++i)
        ASSERT_EQ(wide.pixels()[i], narrow.pixels()[i]) << i << ", ISA " << int(isa);
    }
  }
}

TEST(LitShaders, PhongMatchesTheSameEquationInGlslThroughMesa) {
  // The reference evaluates lighting.hpp's equation per fragment in a GLSL program on llvmpipe:
  // within 2/255 per channel on at least 99% of the covered pixels, for every case (directional,
  // attenuated point with a local viewer, spot and fill) and with Phong's reflection model too.
  const geom::Mesh mesh = sphere_and_floor();
  std::vector<Case> all = cases();
  Case phong = all[1];
  phong.model.reflection = ReflectionModel::kPhong;
  all.push_back(phong);
  int index = 0;
  for (const Case& c : all) {
    const LitUniforms u = uniforms_for(c);
    const ImageRgba8 mesa =
        reference::osmesa_phong(kSize, kSize, mesa_scene(mesh, u, false), {0, 0, 0, 1});
    int covered = 0;
    EXPECT_GE(agreement(facet_image(mesh, u, ShadingMode::kPhong), mesa, 2, &covered), 0.99)
        << "case " << index;
    EXPECT_GT(covered, kSize * kSize / 4) << "case " << index;
    ++index;
  }
}

TEST(LitShaders, PhongPutsHighlightsInsideLargeTriangles) {
  // One large square lit by a point light just above its centre, seen head-on: Gouraud shading
  // of its four corners misses the highlight in the middle; Phong shading has it there.
  geom::Mesh square;
  square.positions = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  square.normals.assign(4, {0, 0, 1});
  square.indices = {0, 1, 2, 0, 2, 3};
  LitUniforms u;
  u.projection = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 20.0f);
  u.modelview = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  u.normal_matrix = xform::normal_matrix(u.modelview);
  u.model = {.global_ambient = glm::vec3(0), .local_viewer = true};
  u.lights = {to_eye(Light::at_point({0, 0, 1}), u.modelview)};
  u.front.ambient = glm::vec3(0);
  u.front.diffuse = glm::vec3(0.2f);
  u.front.specular = glm::vec3(0.8f);
  u.front.shininess = 40;
  u.back = u.front;
  const ImageRgba8 phong = facet_image(square, u, ShadingMode::kPhong);
  const ImageRgba8 gouraud = facet_image(square, u, ShadingMode::kGouraud);
  const int c = kSize / 2;
  EXPECT_GT(phong(c, c).r, 240);  // diffuse 0.2 + specular 0.8 at the mirror point
  EXPECT_LT(gouraud(c, c).r, 60);
  // Away from the highlight both fall to the dim diffuse level.
  EXPECT_NEAR(phong(c + 60, c).r, gouraud(c + 60, c).r, 25);
}

TEST(LitShaders, TwoSidedLightingUsesTheBackMaterial) {
  // A square facing away from the camera: with two-sided lighting its back material shows, lit
  // through the reversed normal; without, the front material lit from behind (ambient only).
  geom::Mesh square;
  square.positions = {{-2, -2, 0}, {-2, 2, 0}, {2, 2, 0}, {2, -2, 0}};  // clockwise from +z
  square.normals.assign(4, {0, 0, -1});
  square.indices = {0, 1, 2, 0, 2, 3};
  LitUniforms u;
  u.projection = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 20.0f);
  u.modelview = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  u.normal_matrix = xform::normal_matrix(u.modelview);
  u.model.global_ambient = glm::vec3(0);
  u.lights = {Light::from_direction({0, 0, 1})};  // eye coordinates: towards the viewer
  u.front.ambient = u.back.ambient = glm::vec3(0);
  u.front.diffuse = {1, 0, 0};
  u.back.diffuse = {0, 1, 0};
  for (ShadingMode mode : {ShadingMode::kGouraud, ShadingMode::kPhong}) {
    u.two_sided = true;
    EXPECT_EQ(facet_image(square, u, mode)(kSize / 2, kSize / 2), (Rgba8{0, 255, 0, 255}));
    u.two_sided = false;
    EXPECT_EQ(facet_image(square, u, mode)(kSize / 2, kSize / 2), (Rgba8{0, 0, 0, 255}));
  }
}

}  // namespace
}  // namespace facet::shading
