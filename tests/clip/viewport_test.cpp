#include "facet/clip/viewport.hpp"

#include <gtest/gtest.h>

#include "support/matrix_near.hpp"

namespace facet::clip {
namespace {

using facet::testing::vectors_near;

glm::dvec2 map(const glm::dmat3& m, glm::dvec2 p) {
  return glm::dvec2(m * glm::dvec3(p, 1));
}

TEST(Viewport, WindowCornersGoToViewportCorners) {
  const ClipWindow w = ClipWindow::make(-2, -1, 2, 1), v = ClipWindow::make(100, 50, 500, 250);
  const glm::dmat3 m = window_to_viewport(w, v);
  EXPECT_TRUE(vectors_near(map(m, {-2, -1}), {100, 50}, 1e-12));
  EXPECT_TRUE(vectors_near(map(m, {2, 1}), {500, 250}, 1e-12));
  EXPECT_TRUE(vectors_near(map(m, {0, 0}), {300, 150}, 1e-12));
}

TEST(Viewport, UniformScaleKeepsProportionsAndCentres) {
  const ClipWindow w = ClipWindow::make(0, 0, 1, 1), v = ClipWindow::make(0, 0, 400, 200);
  const glm::dmat3 m = window_to_viewport_uniform(w, v);
  EXPECT_TRUE(vectors_near(map(m, {0, 0}), {100, 0}, 1e-12));  // a 200×200 square, centred
  EXPECT_TRUE(vectors_near(map(m, {1, 1}), {300, 200}, 1e-12));
}

TEST(Viewport, NdcToWindowWithDepthRange) {
  const Viewport3d v{10, 20, 640, 480, 0, 1};
  EXPECT_TRUE(vectors_near(ndc_to_window({-1, -1, -1}, v), {10, 20, 0}, 1e-12));
  EXPECT_TRUE(vectors_near(ndc_to_window({1, 1, 1}, v), {650, 500, 1}, 1e-12));
  EXPECT_TRUE(vectors_near(ndc_to_window({0, 0, 0}, {0, 0, 2, 2, 0.25, 0.75}), {1, 1, 0.5}, 1e-12));
}

}  // namespace
}  // namespace facet::clip
