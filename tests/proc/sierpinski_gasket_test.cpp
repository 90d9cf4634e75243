#include "facet/proc/sierpinski_gasket.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::proc {
namespace {

TEST(SierpinskiGasket, FourTimesThreeToTheLevelTriangles) {
  for (int levels : {0, 1, 3}) {
    const geom::Mesh m = sierpinski_gasket(levels);
    m.validate();
    int n = 4;
    for (int i = 0; i < levels; ++i) n *= 3;
    EXPECT_EQ(m.triangle_count(), static_cast<std::size_t>(n));
  }
  EXPECT_THROW(sierpinski_gasket(-1), Error);
  EXPECT_THROW(sierpinski_gasket(9), Error);
}

// Each level keeps three quarters of the area: the corner triangles are half the size.
TEST(SierpinskiGasket, AreaShrinksByThreeQuarters) {
  auto area = [](const geom::Mesh& m) {
    double a = 0;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const glm::vec3 p = m.positions[m.indices[3 * t]], q = m.positions[m.indices[3 * t + 1]],
                      r = m.positions[m.indices[3 * t + 2]];
      a += 0.5 * glm::length(glm::cross(q - p, r - p));
    }
    return a;
  };
  EXPECT_NEAR(area(sierpinski_gasket(2)), area(sierpinski_gasket(0)) * 9 / 16, 1e-5);
}

}  // namespace
}  // namespace facet::proc
