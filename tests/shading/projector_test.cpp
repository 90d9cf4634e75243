// The slide projector: its matrix carries the aim to the slide's centre and the frustum's edges
// to the slide's edges, perspective-divided; points behind it get no light; bad frusta are
// refused. (SceneRenderer.AProjectorThrowsItsSlideIntoTheFrustum draws one.)
#include "facet/shading/projector.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::shading {
namespace {

glm::vec2 slide_point(const glm::mat4& m, glm::vec3 p) {
  const glm::vec4 c = m * glm::vec4(p, 1);
  return {c.s / c.q, c.t / c.q};
}

TEST(Projector, TheAimIsTheSlidesCentreAndTheFrustumItsEdges) {
  // From (1, 2, 3) along −z, 90° high, twice as wide as high: at distance 4 the frustum spans
  // ±8 in x and ±4 in y.
  const glm::mat4 m = projector_matrix({1, 2, 3}, {1, 2, -1}, {0, 1, 0}, 90, 2);
  const auto near2 = [](glm::vec2 a, glm::vec2 b) {
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.y, b.y, 1e-6f);
  };
  near2(slide_point(m, {1, 2, -1}), {0.5f, 0.5f});
  near2(slide_point(m, {1, 2, -101}), {0.5f, 0.5f});
  near2(slide_point(m, {9, 2, -1}), {1, 0.5f});
  near2(slide_point(m, {-7, -2, -1}), {0, 0});
  near2(slide_point(m, {1, 6, -1}), {0.5f, 1});
  near2(slide_point(m, {9, 6, -5}), {0.75f, 0.75f});  // distance 8: ±16 by ±8
  EXPECT_GT((m * glm::vec4(1, 2, -1, 1)).q, 0);
  EXPECT_LT((m * glm::vec4(1, 2, 7, 1)).q, 0);  // behind
}

TEST(Projector, PointsBehindItAreDarkAndTheSlideColoursTheRest) {
  Projector p;
  auto slide = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::k2d,
                                                   pipeline::TextureFormat::kRgba32f);
  const float texels[] = {0.25f, 0.5f, 0.75f, 1};
  slide->set_image(0, 1, 1, 1, texels);
  p.slide = slide;
  p.world_to_slide = projector_matrix({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60, 1);
  const glm::vec4 zero(0);
  const glm::vec3 lit =
      projected_color(p, p.world_to_slide * glm::vec4(0.1f, 0, -1, 1), zero, zero);
  EXPECT_EQ(lit, glm::vec3(0.25f, 0.5f, 0.75f));
  // Behind (q < 0) the perspective division would turn the slide upside down onto the scene.
  EXPECT_EQ(projected_color(p, p.world_to_slide * glm::vec4(0.1f, 0, 1, 1), zero, zero),
            glm::vec3(0));
  EXPECT_EQ(projected_color(p, {0.5f, 0.5f, 0, 0}, zero, zero), glm::vec3(0));
}

TEST(Projector, RefusesFrustaItCannotMake) {
  EXPECT_THROW(projector_matrix({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0, 1), Error);
  EXPECT_THROW(projector_matrix({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 180, 1), Error);
  EXPECT_THROW(projector_matrix({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 40, 0), Error);
  EXPECT_THROW(projector_matrix({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 40, 1), Error);
  EXPECT_THROW(projector_matrix({0, 0, 0}, {0, 0, -1}, {0, 0, 2}, 40, 1), Error);
}

}  // namespace
}  // namespace facet::shading
