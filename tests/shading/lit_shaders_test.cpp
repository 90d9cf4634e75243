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

namespace facet::shading {
namespace {

constexpr int kSize = 192;

// A sphere standing on a square floor.
geom::Mesh sphere_and_floor() {
  geom::Mesh m = geom::uv_sphere(40, 20);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (glm::vec3 p :
       {glm::vec3(-3, -3, -1), glm::vec3(3, -3, -1), glm::vec3(3, 3, -1), glm::vec3(-3, 3, -1)}) {
    m.positions.push_back(p);
    m.normals.push_back({0, 0, 1});
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  return m;
}

struct Case {
  std::vector<Light> lights;  // in world coordinates
  Material material;
  LightingModel model;
};

LitUniforms uniforms_for(const Case& c) {
  LitUniforms u;
  u.projection = glm::perspective(glm::radians(40.0f), 1.0f, 1.0f, 20.0f);
  u.modelview = glm::lookAt(glm::vec3(0, -6.5f, 3.5f), glm::vec3(0, 0, -0.3f), glm::vec3(0, 0, 1));
  u.normal_matrix = xform::normal_matrix(u.modelview);
  u.model = c.model;
  for (const Light& l : c.lights) u.lights.push_back(to_eye(l, u.modelview));
  u.front = u.back = c.material;
  return u;
}

ImageRgba8 facet_image(const geom::Mesh& mesh, const LitUniforms& u, ShadingMode mode) {
  pipeline::Framebuffer fb(kSize, kSize,
                           pipeline::FramebufferFormat{.depth = pipeline::DepthFormat::kD24});
  fb.clear_color({0, 0, 0, 1});
  pipeline::Renderer r(2);
  r.state().depth_test = true;
  draw_lit(r, fb, mesh, u, mode);
  return fb.color();
}

// The mesh under the uniforms, as Mesa's reference renderers take it (spans into mesh and u).
reference::OsmesaLitScene mesa_scene(const geom::Mesh& mesh, const LitUniforms& u, bool flat) {
  reference::OsmesaLitScene scene;
  scene.positions = mesh.positions;
  scene.normals = mesh.normals;
  scene.indices = mesh.indices;
  scene.projection = u.projection;
  scene.modelview = u.modelview;
  scene.lights = u.lights;
  scene.material = u.front;
  scene.model = u.model;
  scene.flat = flat;
  scene.fog = u.fog;
  return scene;
}

ImageRgba8 mesa_image(const geom::Mesh& mesh, const LitUniforms& u, bool flat) {
  return reference::osmesa_lit(kSize, kSize, mesa_scene(mesh, u, flat), {0, 0, 0, 1});
}

// The share of covered pixels (not black in either image) whose channels differ by at most
// `tolerance`.
double agreement(const ImageRgba8& a, const ImageRgba8& b, int tolerance, int* covered_out) {
  int covered = 0, close = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    const Rgba8 p = a.pixels()[i], q = b.pixels()[i];
    const Rgba8 black{0, 0, 0, 255};
    if (p == black && q == black) continue;
    ++covered;
    const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
    close += d <= tolerance;
  }
  *covered_out = covered;
  return covered ? double(close) / covered : 0;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  {  // White directional light, a matte red material with a soft highlight.
    Case c;
    Light sun = Light::from_direction({0.4f, -0.5f, 0.8f});
    sun.ambient = glm::vec3(0.1f);
    c.lights = {sun};
    c.material.ambient = {0.3f, 0.05f, 0.05f};
    c.material.diffuse = {0.8f, 0.15f, 0.1f};
    c.material.specular = glm::vec3(0.5f);
    c.material.shininess = 20;
    out.push_back(c);
  }
  {  // A point light with linear and quadratic attenuation, a shiny blue, local viewer.
    Case c;
    Light lamp = Light::at_point({-1.5f, -2, 2}, {1, 0.95f, 0.8f});
    lamp.constant_attenuation = 0.5f;
    lamp.linear_attenuation = 0.1f;
    lamp.quadratic_attenuation = 0.05f;
    c.lights = {lamp};
    c.material.diffuse = {0.2f, 0.3f, 0.9f};
    c.material.specular = glm::vec3(0.9f);
    c.material.shininess = 60;
    c.model.local_viewer = true;
    out.push_back(c);
  }
  {  // A spot light from above and a dim green fill light, a material with emission.
    Case c;
    Light spot = Light::at_point({0.5f, -1, 4}, {1, 1, 1});
    spot.spot_direction = {-0.1f, 0.2f, -1};
    spot.spot_cutoff = 25;
    spot.spot_exponent = 8;
    Light fill = Light::from_direction({-1, 0.3f, 0.2f}, {0.1f, 0.4f, 0.1f});
    c.lights = {spot, fill};
    c.material.diffuse = {0.7f, 0.7f, 0.6f};
    c.material.specular = {0.3f, 0.3f, 0.3f};
    c.material.emission = {0.05f, 0.02f, 0};
    c.material.shininess = 10;
    c.model.global_ambient = glm::vec3(0.1f);
    out.push_back(c);
  }
  return out;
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
  // Eight lanes where the processor has AVX2, four without: the same operations in every lane,
  // so the same pixels. (Without AVX2 both images come from four lanes.)
  const geom::Mesh mesh = sphere_and_floor();
  for (const Case& c : cases()) {
    const LitUniforms u = uniforms_for(c);
    const ImageRgba8 wide = facet_image(mesh, u, ShadingMode::kPhong);
    simd::avx2_disabled() = true;
    const ImageRgba8 narrow = facet_image(mesh, u, ShadingMode::kPhong);
    simd::avx2_disabled() = false;
    ASSERT_EQ(wide.pixel_count(), narrow.pixel_count());
    for (std::size_t i = 0; i < wide.pixel_count(); ++i)
      ASSERT_EQ(wide.pixels()[i], narrow.pixels()[i]) << i;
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
