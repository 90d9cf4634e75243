// What every hidden-surface method works on: the scene's triangles after viewing — window
// coordinates (x, y in pixels, GL's origin at the bottom left; z the depth in [0, 1], smaller is
// nearer), 1/w for perspective-correct colours, and a colour per vertex (flat or Gouraud
// shading done beforehand) — and the convex polygons the methods cut them into.
//
// A polygon keeps the index of the triangle it came from; its colour and depth at a pixel come
// from that triangle's planes, so a piece cut off by a splitting plane shades exactly as the
// whole triangle would there. Window space is where visibility is decided: the projection is
// done, so the eye looks along +z from z = −∞ and depth is an affine function of x and y on
// every polygon.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::hsr {

struct ScreenTriangle {
  std::array<glm::dvec3, 3> window{};
  std::array<double, 3> inv_w{1, 1, 1};
  std::array<glm::dvec4, 3> color{};  // RGBA in [0, 1]
};

struct HsrScene {
  int width = 0, height = 0;
  glm::dvec4 background{0, 0, 0, 1};
  std::vector<ScreenTriangle> triangles;
};

// a·x + b·y + c.
struct Plane2 {
  double a = 0, b = 0, c = 0;
  double at(double x, double y) const noexcept { return a * x + b * y + c; }
};

// A triangle's depth, 1/w and colour·(1/w) as planes over the window, so that colour at a point is
// (colour·(1/w))/(1/w): perspective-correct, as the pipeline interpolates.
struct TriangleShade {
  Plane2 depth, inv_w;
  std::array<Plane2, 4> color_w;
  glm::dvec4 color_at(double x, double y) const noexcept;
};

// nullopt for a triangle of zero area in the window.
std::optional<TriangleShade> shade_of(const ScreenTriangle& t);

struct ScreenPolygon {
  std::vector<glm::dvec3> vertices;  // convex, planar in window space
  std::uint32_t source = 0;          // the triangle it came from
};

// The triangles as polygons, with their shades; triangles of zero area in the window are left
// out (their shade is nullopt and no polygon refers to them).
struct PolygonSet {
  std::vector<ScreenPolygon> polygons;
  std::vector<std::optional<TriangleShade>> shades;  // per source triangle
};
PolygonSet polygons_of(const HsrScene& scene);

// The box around a polygon's vertices in window space.
struct PolygonBounds {
  double x0, x1, y0, y1, z0, z1;
};
PolygonBounds bounds_of(const ScreenPolygon& p) noexcept;

// Twice the signed area of the polygon's projection on the window: positive counter-clockwise.
double signed_area(const ScreenPolygon& p) noexcept;

}  // namespace facet::hsr
