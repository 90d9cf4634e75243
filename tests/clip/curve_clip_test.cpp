#include "facet/clip/curve_clip.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::clip {
namespace {

TEST(CurveClip, CircleInsideOutsideAndHalved) {
  const ClipWindow w = ClipWindow::make(-10, -10, 10, 10);
  auto all = clip_circle({0, 0}, 5, w);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_DOUBLE_EQ(all[0].t1 - all[0].t0, 2 * std::numbers::pi);
  EXPECT_TRUE(clip_circle({50, 0}, 5, w).empty());
  EXPECT_TRUE(clip_circle({0, 0}, 50, w).empty());  // the window is inside the circle
  // A circle centred on the right edge: its left half, from 90° to 270°.
  auto half = clip_circle({10, 0}, 5, w);
  ASSERT_EQ(half.size(), 1u);
  EXPECT_NEAR(half[0].t0, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(half[0].t1, 3 * std::numbers::pi / 2, 1e-12);
}

TEST(CurveClip, ArcAcrossZeroIsOneInterval) {
  // Centred on the left edge: the right half, from 270° through 0° to 90°.
  auto half = clip_circle({-10, 0}, 5, ClipWindow::make(-10, -10, 10, 10));
  ASSERT_EQ(half.size(), 1u);
  EXPECT_NEAR(half[0].t0, 3 * std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(half[0].t1, 5 * std::numbers::pi / 2, 1e-12);
}

TEST(CurveClip, EllipseCornersGiveSeveralArcsMatchingSampling) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-8, 8), r(1, 12);
  for (int n = 0; n < 300; ++n) {
    const ClipWindow w = ClipWindow::make(-5, -4, 6, 3);
    const glm::dvec2 c{u(rng), u(rng)};
    const double rx = r(rng), ry = r(rng);
    const auto arcs = clip_ellipse(c, rx, ry, w);
    for (int k = 0; k < 720; ++k) {
      const double t = (k + 0.37) * std::numbers::pi / 360;
      const glm::dvec2 p = c + glm::dvec2(rx * std::cos(t), ry * std::sin(t));
      bool in_arc = false;
      for (const ArcInterval& a : arcs) {
        for (double tt : {t, t + 2 * std::numbers::pi})
          in_arc = in_arc || (tt >= a.t0 && tt <= a.t1);
      }
      const double margin = std::min({p.x - w.xmin, w.xmax - p.x, p.y - w.ymin, w.ymax - p.y});
      if (std::abs(margin) < 1e-9) continue;
      ASSERT_EQ(in_arc, margin > 0) << "case " << n << " t " << t;
    }
  }
}

TEST(CurveClip, BadRadii) {
  EXPECT_THROW(clip_circle({0, 0}, 0, ClipWindow::make(0, 0, 1, 1)), Error);
  EXPECT_THROW(clip_ellipse({0, 0}, 1, -1, ClipWindow::make(0, 0, 1, 1)), Error);
  EXPECT_THROW(clip_circle({NAN, 0}, 1, ClipWindow::make(0, 0, 1, 1)), Error);
}

}  // namespace
}  // namespace facet::clip
