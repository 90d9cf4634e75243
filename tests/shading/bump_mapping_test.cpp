// Bump and normal mapping: Blinn's perturbed normal is the displaced surface's true normal; the
// parametric derivatives of a mesh; a height ramp shades a plane as the tilted plane would; and
// a normal map made from a height map shades like bump mapping with it.
#include "facet/shading/bump_mapping.hpp"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/tangents.hpp"
#include "facet/xform/normal_matrix.hpp"

namespace facet::shading {
namespace {

TEST(BumpMapping, BlinnsNormalIsTheDisplacedSurfacesNormal) {
  // x = 2s, y = 3t, z = d(s, t): the true normal is (−∂z/∂x, −∂z/∂y, 1) = (−du/2, −dv/3, 1).
  const float du = 0.7f, dv = -0.4f;
  const glm::vec3 n = glm::normalize(blinn_normal({0, 0, 1}, {2, 0, 0}, {0, 3, 0}, du, dv));
  const glm::vec3 want = glm::normalize(glm::vec3(-du / 2, -dv / 3, 1));
  EXPECT_NEAR(n.x, want.x, 1e-6f);
  EXPECT_NEAR(n.y, want.y, 1e-6f);
  EXPECT_NEAR(n.z, want.z, 1e-6f);
}

geom::Mesh plane(float width, float height) {
  geom::Mesh m;
  m.positions = {{-width / 2, -height / 2, 0},
                 {width / 2, -height / 2, 0},
                 {width / 2, height / 2, 0},
                 {-width / 2, height / 2, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(BumpMapping, SurfaceTangentsAreTheParametricDerivatives) {
  const auto t = geom::surface_tangents(plane(2, 3));
  for (const auto& v : t) {
    EXPECT_EQ(v.pu, glm::vec3(2, 0, 0));
    EXPECT_EQ(v.pv, glm::vec3(0, 3, 0));
  }
  geom::Mesh bare = plane(1, 1);
  bare.texcoords.clear();
  EXPECT_THROW(geom::surface_tangents(bare), Error);
}

constexpr int kImageSize = 96;

LitUniforms lighting() {
  LitUniforms u;
  u.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -1.0f, 1.0f);
  u.normal_matrix = xform::normal_matrix(u.modelview);
  u.lights = {Light::from_direction({0.3f, 0.2f, 1})};
  u.front.diffuse = glm::vec3(0.9f);
  u.front.specular = glm::vec3(0);
  u.front.ambient = glm::vec3(0);
  u.model.global_ambient = glm::vec3(0);
  return u;
}

ImageRgba8 render(const geom::Mesh& mesh, const BumpMap* bump) {
  pipeline::Framebuffer fb(kImageSize, kImageSize);
  fb.clear_color({0, 0, 0, 1});
  pipeline::Renderer r(2);
  const LitProgram program(lighting());
  if (bump)
    draw_bump_mapped(r, fb, mesh, program, *bump);
  else
    draw_lit(r, fb, mesh, program, ShadingMode::kPhong);
  return fb.color();
}

// A 64×64 height map rising linearly along s: h = (x + ½)/64.
std::shared_ptr<pipeline::Texture> ramp() {
  std::vector<float> data;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float h = (static_cast<float>(x) + 0.5f) / 64;
      data.insert(data.end(), {h, h, h, 1});
    }
  auto t = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::k2d,
                                               pipeline::TextureFormat::kRgba32f);
  t->set_image(0, 64, 64, 1, std::span<const float>(data));
  return t;
}

// The ramp as bumps of d = 0.5·h, read bilinearly and clamped to its edges.
BumpMap ramp_bumps() {
  BumpMap bump;
  bump.texture = ramp();
  bump.sampler.min_filter = bump.sampler.mag_filter = pipeline::TextureFilter::kLinear;
  bump.sampler.wrap_s = bump.sampler.wrap_t = pipeline::TextureWrap::kClampToEdge;
  bump.scale = 0.5f;
  return bump;
}

TEST(BumpMapping, AHeightRampShadesThePlaneAsATiltedOne) {
  // d = 0.5·s on a plane 2 wide (x = 2s − 1): the surface rises by ∂z/∂x = 0.25; its normal is
  // (−0.25, 0, 1) everywhere a texel away from the ramp's ends.
  const BumpMap bump = ramp_bumps();
  const ImageRgba8 bumped = render(plane(2, 2), &bump);
  geom::Mesh tilted = plane(2, 2);
  tilted.normals.assign(4, glm::normalize(glm::vec3(-0.25f, 0, 1)));
  const ImageRgba8 want = render(tilted, nullptr);
  for (int y = 4; y < kImageSize - 4; ++y)
    for (int x = 4; x < kImageSize - 4; ++x)
      ASSERT_NEAR(bumped.at(x, y).r, want.at(x, y).r, 1) << x << "," << y;
  // Without bumps it would be lit head-on: brighter on this side of the light.
  EXPECT_NE(render(plane(2, 2), nullptr).at(48, 48).r, want.at(48, 48).r);
}

TEST(BumpMapping, TextureUnitsColourTheBumpedLighting) {
  // The ramp's bumped lighting, then a one-texel colour MODULATEd into it: each channel the
  // lighting times the texel's (within rounding).
  const BumpMap bump = ramp_bumps();
  pipeline::Texture tint(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba32f);
  const float texel[] = {1, 0.5f, 0.25f, 1};
  tint.set_image(0, 1, 1, 1, texel);
  const pipeline::TextureUnit units[] = {{&tint, {}}};
  pipeline::Framebuffer fb(kImageSize, kImageSize);
  fb.clear_color({0, 0, 0, 1});
  pipeline::Renderer r(2);
  draw_bump_mapped(r, fb, plane(2, 2), LitProgram(lighting()), bump, units);
  const ImageRgba8 plain = render(plane(2, 2), &bump);
  for (const auto& [x, y] : {std::pair{20, 20}, {40, 30}, {50, 50}}) {
    const Rgba8 lit = plain.at(x, y), textured = fb.color().at(x, y);
    EXPECT_NEAR(textured.r, lit.r, 1);
    EXPECT_NEAR(textured.g, lit.g * 0.5, 1);
    EXPECT_NEAR(textured.b, lit.b * 0.25, 1);
  }
  const pipeline::TextureUnit empty[] = {{nullptr, {}}};
  EXPECT_THROW(draw_bump_mapped(r, fb, plane(2, 2), LitProgram(lighting()), bump, empty), Error);
}

TEST(BumpMapping, ANormalMapFromTheHeightsShadesLikeTheHeights) {
  // Round bumps: h = sin²(2πs)·sin²(2πt), wrapping.
  std::vector<float> data;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float s = (static_cast<float>(x) + 0.5f) / 128,
                  t = (static_cast<float>(y) + 0.5f) / 128;
      const float h = std::pow(std::sin(6.2831853f * s) * std::sin(6.2831853f * t), 2.0f);
      data.insert(data.end(), {h, h, h, 1});
    }
  auto heights = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::k2d,
                                                     pipeline::TextureFormat::kRgba32f);
  heights->set_image(0, 128, 128, 1, std::span<const float>(data));
  BumpMap bump;
  bump.texture = heights;
  bump.sampler.min_filter = bump.sampler.mag_filter = pipeline::TextureFilter::kLinear;
  bump.scale = 0.08f;
  BumpMap normals;
  normals.texture = std::make_shared<pipeline::Texture>(normal_map_from_height(*heights, 0.08f));
  normals.method = BumpMethod::kNormalMap;
  normals.sampler = bump.sampler;
  // A normal map lives in a unit tangent frame: on a plane whose (s, t) run one unit per unit of
  // length (|pᵤ| = |pᵥ| = 1) both methods describe the same surface.
  const ImageRgba8 a = render(plane(1, 1), &bump), b = render(plane(1, 1), &normals);
  int covered = 0, close = 0, varied = 0;
  const int centre = a.at(kImageSize / 2, kImageSize / 2).r;
  for (int y = 0; y < kImageSize; ++y)
    for (int x = 0; x < kImageSize; ++x) {
      if (a.at(x, y).r == 0 && b.at(x, y).r == 0) continue;
      ++covered;
      close += std::abs(a.at(x, y).r - b.at(x, y).r) <= 3;
      varied += std::abs(a.at(x, y).r - centre) > 20;
    }
  // 8-bit normals and texel-centred differences: within 3/255 on nearly every pixel.
  EXPECT_GT(covered, kImageSize * kImageSize / 5);
  EXPECT_GE(close, covered * 99 / 100);
  EXPECT_GT(varied, covered / 10);  // the bumps show
}

}  // namespace
}  // namespace facet::shading
