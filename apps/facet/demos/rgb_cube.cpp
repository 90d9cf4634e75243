// The RGB colour cube in isometric parallel projection, looking down the grey diagonal at the
// white corner. Each sample is mapped back onto the visible face it lies on.
#include <cmath>

#include "demos/color_panels.hpp"

namespace facet::demos {
namespace {

// Screen images of the unit vectors along R, G and B: 30° below the horizontal for R and G,
// straight up for B, so that (1, 1, 1) projects onto the origin (the view direction).
const glm::dvec2 kAxisR{std::sqrt(3.0) / 2, -0.5};
const glm::dvec2 kAxisG{-std::sqrt(3.0) / 2, -0.5};
const glm::dvec2 kAxisB{0.0, 1.0};

// Solves s = a·u + b·w for (u, w).
glm::dvec2 solve(glm::dvec2 s, glm::dvec2 a, glm::dvec2 b) {
  const double det = a.x * b.y - a.y * b.x;
  return {(s.x * b.y - s.y * b.x) / det, (a.x * s.y - a.y * s.x) / det};
}

bool in_unit_square(glm::dvec2 p) {
  return p.x >= 0 && p.y >= 0 && p.x <= 1 && p.y <= 1;
}

}  // namespace

std::optional<glm::dvec3> rgb_cube(glm::dvec2 uv, double pixel) {
  // The hexagon has circumradius 1 in screen units; fit it into the panel with a small margin.
  constexpr double kScale = 1.05;
  const glm::dvec2 s = (uv - 0.5) * 2.0 * kScale;
  const double edge = 1.5 * pixel * 2.0 * kScale;  // line width in cube units
  // The white corner is at the origin; a face with one coordinate at 1 spans the other two
  // axes from there: s = (1,1,1) image + (c1 − 1)·axis1 + (c2 − 1)·axis2.
  struct Face {
    glm::dvec2 a, b;
    int fixed;
  };
  const Face faces[3] = {{kAxisR, kAxisG, 2}, {kAxisG, kAxisB, 0}, {kAxisR, kAxisB, 1}};
  for (const Face& f : faces) {
    const glm::dvec2 t = solve(s, f.a, f.b) + 1.0;  // coordinates in [0, 1] on the face
    if (!in_unit_square(t)) continue;
    glm::dvec3 c;
    c[f.fixed] = 1.0;
    c[(f.fixed + 1) % 3] = f.fixed == 1 ? t.y : t.x;
    c[(f.fixed + 2) % 3] = f.fixed == 1 ? t.x : t.y;
    // Draw the cube's edges: where a face coordinate reaches 0 or 1.
    const bool on_edge = t.x < edge || t.y < edge || t.x > 1 - edge || t.y > 1 - edge;
    return on_edge ? c * 0.35 : c;
  }
  return std::nullopt;
}

}  // namespace facet::demos
