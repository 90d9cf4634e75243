// GLUT's polyhedra (shapes.hpp): the cube, the five Platonic solids' four that GLUT has
// (tetrahedron, octahedron, icosahedron, dodecahedron), the rhombic dodecahedron and the
// Sierpiński sponge, laid out as freeglut 3 lays them out: each face's corners in turn with the
// face's normal (so every corner is repeated once per face it belongs to); a solid with
// triangular faces drawn as one run of triangles, one with square or pentagonal faces as
// triangles fanned from each face's first corner in freeglut's order (0 1 2, 0 2 3 for a
// square; 0 1 2, 0 2 4, 4 2 3 for a pentagon); a wire one as a line loop round each face.
//
// The corners are the solids' usual coordinates, computed in double and rounded to float; the
// order of each face's corners is freeglut's (it decides the diagonals and where each loop
// starts). Two solids' normals are, as freeglut's, not unit: the icosahedron's are its faces'
// cross products (v1 − v0) × (v2 − v0), of length 0.96, and the rhombic dodecahedron's eight
// slanted faces have normals of length √½; lit without GL_NORMALIZE, those faces are darker
// than unit normals would make them.
#include <GL/gl.h>

#include <cmath>
#include <span>

#include "facet/glut/shapes.hpp"

namespace facet::glut {
namespace {

using Vec = std::array<double, 3>;

struct Solid {
  std::vector<Vec> corners;
  std::vector<Vec> normals;  // one a face
  int corners_per_face = 3;
  std::vector<int> faces;  // corners_per_face corner indices a face
};

Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec minus(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Radius 1: a corner on +x, one in the x–y plane, two off it.
Solid tetrahedron() {
  const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
  Solid s;
  s.corners = {{1, 0, 0},
               {-1.0 / 3, 2 * r2 / 3, 0},
               {-1.0 / 3, -r2 / 3, r6 / 3},
               {-1.0 / 3, -r2 / 3, -r6 / 3}};
  s.faces = {1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2};
  // Face k is the one opposite corner k: its unit normal is −corner k.
  for (const Vec& c : s.corners) s.normals.push_back({-c[0], -c[1], -c[2]});
  return s;
}

Solid octahedron() {
  const double n = 1 / std::sqrt(3.0);
  Solid s;
  s.corners = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  s.faces = {0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4};
  s.normals = {{n, n, n},  {n, n, -n},  {n, -n, n},  {n, -n, -n},
               {-n, n, n}, {-n, n, -n}, {-n, -n, n}, {-n, -n, -n}};
  return s;
}

// Radius 1, a corner on each side of the x axis and two rings of five at x = ±1/√5.
Solid icosahedron() {
  const double c = 1 / std::sqrt(5.0);
  const double lo = (1 - c) / 2, hi = (1 + c) / 2;
  const double e = std::sqrt((5 + std::sqrt(5.0)) / 10), g = std::sqrt((5 - std::sqrt(5.0)) / 10);
  Solid s;
  s.corners = {{1, 0, 0},    {c, 2 * c, 0}, {c, lo, e},      {c, -hi, g},
               {c, -hi, -g}, {c, lo, -e},   {-c, -2 * c, 0}, {-c, -lo, e},
               {-c, hi, g},  {-c, hi, -g},  {-c, -lo, -e},   {-1, 0, 0}};
  s.faces = {0, 1,  2, 0,  2, 3,  0, 3,  4,  0, 4, 5,  0, 5, 1,  1, 8, 2,  2,  7,
             3, 3,  6, 4,  4, 10, 5, 5,  9,  1, 1, 9,  8, 2, 8,  7, 3, 7,  6,  4,
             6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6};
  for (std::size_t f = 0; f < 20; ++f) {
    const Vec& v0 = s.corners[static_cast<std::size_t>(s.faces[3 * f])];
    const Vec& v1 = s.corners[static_cast<std::size_t>(s.faces[3 * f + 1])];
    const Vec& v2 = s.corners[static_cast<std::size_t>(s.faces[3 * f + 2])];
    s.normals.push_back(cross(minus(v1, v0), minus(v2, v0)));
  }
  return s;
}

// The cube (±1)³ with two pentagons on each face: corners (0, ±φ, ±1/φ), (±1/φ, 0, ±φ) and
// (±φ, ±1/φ, 0) besides the cube's, φ the golden ratio; radius √3.
Solid dodecahedron() {
  const double p = (1 + std::sqrt(5.0)) / 2, q = p - 1;
  // The face normals are (0, ±a, ±b) and their cyclic turns: a = 1/√(1 + φ²), b = φ a.
  const double a = 1 / std::sqrt(1 + p * p), b = p * a;
  Solid s;
  s.corners = {{0, p, q},   {-1, 1, 1}, {-q, 0, p},  {q, 0, p},   {1, 1, 1},
               {0, p, -q},  {1, 1, -1}, {q, 0, -p},  {-q, 0, -p}, {-1, 1, -1},
               {0, -p, q},  {1, -1, 1}, {-1, -1, 1}, {0, -p, -q}, {-1, -1, -1},
               {1, -1, -1}, {p, -q, 0}, {p, q, 0},   {-p, q, 0},  {-p, -q, 0}};
  s.normals = {{0, a, b},  {0, a, -b},  {0, -a, b}, {0, -a, -b}, {b, 0, a},  {-b, 0, a},
               {b, 0, -a}, {-b, 0, -a}, {a, b, 0},  {a, -b, 0},  {-a, b, 0}, {-a, -b, 0}};
  s.corners_per_face = 5;
  s.faces = {0,  1,  2,  3,  4, 5,  6,  7,  8,  9,  10, 11, 3,  2,  12, 13, 14, 8,  7,  15,
             3,  11, 16, 17, 4, 2,  1,  18, 19, 12, 7,  6,  17, 16, 15, 8,  14, 19, 18, 9,
             17, 6,  5,  0,  4, 16, 11, 10, 13, 15, 18, 1,  0,  5,  9,  19, 14, 13, 10, 12};
  return s;
}

// Twelve rhombi: corners (0, 0, ±1), (±√½, 0, ±½), (0, ±√½, ±½) and (±√½, ±√½, 0).
Solid rhombic_dodecahedron() {
  const double h = std::sqrt(0.5), t = h / 2;
  Solid s;
  s.corners = {{0, 0, 1},    {h, 0, 0.5},   {0, h, 0.5},   {-h, 0, 0.5}, {0, -h, 0.5},
               {h, h, 0},    {-h, h, 0},    {-h, -h, 0},   {h, -h, 0},   {h, 0, -0.5},
               {0, h, -0.5}, {-h, 0, -0.5}, {0, -h, -0.5}, {0, 0, -1}};
  s.normals = {{t, t, 0.5},  {-t, t, 0.5},  {-t, -t, 0.5},  {t, -t, 0.5},
               {0, 1, 0},    {-1, 0, 0},    {0, -1, 0},     {1, 0, 0},
               {t, t, -0.5}, {-t, t, -0.5}, {-t, -t, -0.5}, {t, -t, -0.5}};
  s.corners_per_face = 4;
  s.faces = {0, 1,  5, 2, 0, 2, 6, 3, 0, 3, 7,  4,  0, 4,  8,  1,  5, 10, 6,  2,  6, 11, 7,  3,
             7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9};
  return s;
}

// The cube of edge 1.
Solid unit_cube() {
  Solid s;
  s.corners = {{0.5, 0.5, 0.5},   {-0.5, 0.5, 0.5}, {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5},
               {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5}, {-0.5, -0.5, -0.5}};
  s.normals = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  s.corners_per_face = 4;
  s.faces = {0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5};
  return s;
}

void add(std::vector<float>& out, const Vec& v) {
  for (double x : v) out.push_back(static_cast<float>(x));
}

// Each face's corners with its normal; the draws for `style`.
Shape shape_of(const Solid& solid, Style style) {
  Shape s;
  const int n = solid.corners_per_face;
  const int faces = static_cast<int>(solid.faces.size()) / n;
  for (int f = 0; f < faces; ++f) {
    for (int j = 0; j < n; ++j) {
      add(s.vertices, solid.corners[static_cast<std::size_t>(solid.faces[f * n + j])]);
      add(s.normals, solid.normals[static_cast<std::size_t>(f)]);
    }
  }
  if (style == Style::kWire) {
    s.draws.push_back({GL_LINE_LOOP, faces, n, {}});
  } else if (n == 3) {
    s.draws.push_back({GL_TRIANGLES, 1, s.vertex_count(), {}});
  } else {
    static constexpr int kSquare[] = {0, 1, 2, 0, 2, 3};
    static constexpr int kPentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
    const std::span<const int> fan = n == 4 ? std::span<const int>(kSquare) : kPentagon;
    ShapeDraw d{GL_TRIANGLES, 1, faces * static_cast<int>(fan.size()), {}};
    for (int f = 0; f < faces; ++f) {
      for (int k : fan) d.indices.push_back(static_cast<std::uint16_t>(f * n + k));
    }
    s.draws.push_back(std::move(d));
  }
  return s;
}

// Level 0: the tetrahedron of radius `scale` at `offset`, its corners offset + scale·corner in
// float; above, four copies of half the scale at offset + (scale/2)·corner k, in double.
void add_sponge(int levels, const Vec& offset, float scale, const Solid& tetra, Shape& out) {
  if (levels == 0) {
    for (std::size_t f = 0; f < 4; ++f) {
      for (std::size_t j = 0; j < 3; ++j) {
        const Vec& c = tetra.corners[static_cast<std::size_t>(tetra.faces[f * 3 + j])];
        for (std::size_t k = 0; k < 3; ++k) {
          out.vertices.push_back(static_cast<float>(offset[k]) + scale * static_cast<float>(c[k]));
        }
        add(out.normals, tetra.normals[f]);
      }
    }
    return;
  }
  const float half = scale / 2.0f;
  for (const Vec& c : tetra.corners) {
    Vec at;
    for (std::size_t k = 0; k < 3; ++k)
      at[k] = offset[k] + static_cast<double>(half * static_cast<float>(c[k]));
    add_sponge(levels - 1, at, half, tetra, out);
  }
}

}  // namespace

Shape polyhedron(Polyhedron which, Style style) {
  switch (which) {
    case Polyhedron::kTetrahedron:
      return shape_of(tetrahedron(), style);
    case Polyhedron::kOctahedron:
      return shape_of(octahedron(), style);
    case Polyhedron::kIcosahedron:
      return shape_of(icosahedron(), style);
    case Polyhedron::kDodecahedron:
      return shape_of(dodecahedron(), style);
    case Polyhedron::kRhombicDodecahedron:
      return shape_of(rhombic_dodecahedron(), style);
  }
  return {};
}

Shape cube(float size, Style style) {
  Shape s = shape_of(unit_cube(), style);
  if (size != 1.0f) {
    for (float& v : s.vertices) v *= size;
  }
  return s;
}

Shape sierpinski_sponge(int levels, const std::array<double, 3>& offset, float scale, Style style) {
  Shape s;
  if (levels < 0) return s;
  add_sponge(levels, offset, scale, tetrahedron(), s);
  const int faces = s.vertex_count() / 3;
  if (style == Style::kWire) {
    s.draws.push_back({GL_LINE_LOOP, faces, 3, {}});
  } else {
    s.draws.push_back({GL_TRIANGLES, 1, s.vertex_count(), {}});
  }
  return s;
}

}  // namespace facet::glut
