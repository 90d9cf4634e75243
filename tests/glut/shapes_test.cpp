// GLUT's geometric objects (glut/shapes.hpp) as data: the counts freeglut's layouts give, every
// index in range, every solid triangle counter-clockwise seen from the side its normals face,
// the vertices on the surfaces they sample (the teapot's on Newell's patches, as geom's own
// evaluator computes them) and the normals unit (the icosahedron's its faces' cross products,
// as freeglut's are). The pictures, against freeglut's, are glut_programs_test.cpp's.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "facet/core/file_io.hpp"
#include "facet/geom/bezier_patch.hpp"
#include "facet/geom/teapot.hpp"
#include "facet/glut/shapes.hpp"
#include "support/paths.hpp"

namespace facet::glut {
namespace {

glm::dvec3 at(const std::vector<float>& v, int i) {
  const auto k = static_cast<std::size_t>(i) * 3;
  return {v[k], v[k + 1], v[k + 2]};
}

// The vertex indices of every triangle a solid's draws make (strips alternate their winding as
// GL alternates it).
std::vector<std::array<int, 3>> triangles(const Shape& s) {
  std::vector<std::array<int, 3>> out;
  for (const ShapeDraw& d : s.draws) {
    for (int p = 0; p < d.parts; ++p) {
      auto vertex = [&](int i) {
        const int k = p * d.per_part + i;
        return d.indices.empty() ? k : static_cast<int>(d.indices[static_cast<std::size_t>(k)]);
      };
      if (d.mode == GL_TRIANGLES) {
        for (int i = 0; i + 2 < d.per_part; i += 3)
          out.push_back({vertex(i), vertex(i + 1), vertex(i + 2)});
      } else if (d.mode == GL_TRIANGLE_STRIP) {
        for (int i = 0; i + 2 < d.per_part; ++i) {
          if (i % 2 == 0)
            out.push_back({vertex(i), vertex(i + 1), vertex(i + 2)});
          else
            out.push_back({vertex(i + 1), vertex(i), vertex(i + 2)});
        }
      } else {
        ADD_FAILURE() << "a solid draws mode " << d.mode;
      }
    }
  }
  return out;
}

void expect_indices_in_range(const Shape& s) {
  for (const ShapeDraw& d : s.draws) {
    const std::size_t used =
        static_cast<std::size_t>(d.parts) * static_cast<std::size_t>(d.per_part);
    if (d.indices.empty()) {
      EXPECT_LE(used, static_cast<std::size_t>(s.vertex_count()));
    } else {
      ASSERT_EQ(d.indices.size(), used);
      for (std::uint16_t i : d.indices) ASSERT_LT(i, s.vertex_count());
    }
  }
  EXPECT_EQ(s.normals.size(), s.vertices.size());
}

// Every triangle of positive area winds counter-clockwise seen from where its vertices'
// normals point; returns how many have positive area.
int expect_facing_its_normals(const Shape& s) {
  int counted = 0;
  for (const auto& t : triangles(s)) {
    const glm::dvec3 a = at(s.vertices, t[0]), b = at(s.vertices, t[1]), c = at(s.vertices, t[2]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-9) continue;
    ++counted;
    const glm::dvec3 n = at(s.normals, t[0]) + at(s.normals, t[1]) + at(s.normals, t[2]);
    EXPECT_GT(glm::dot(face, n), 0) << "triangle " << t[0] << " " << t[1] << " " << t[2];
  }
  return counted;
}

void expect_unit_normals(const Shape& s) {
  for (int i = 0; i < s.vertex_count(); ++i)
    ASSERT_NEAR(glm::length(at(s.normals, i)), 1.0, 1e-6) << "normal " << i;
}

TEST(GlutShapes, TheSphereIsFreeglutsStripsAndLoops) {
  const Shape solid = sphere(2.0f, 16, 12, Style::kSolid);
  EXPECT_EQ(solid.vertex_count(), 16 * 11 + 2);
  ASSERT_EQ(solid.draws.size(), 1u);
  EXPECT_EQ(solid.draws[0].mode, static_cast<unsigned>(GL_TRIANGLE_STRIP));
  EXPECT_EQ(solid.draws[0].parts, 12);
  EXPECT_EQ(solid.draws[0].per_part, 34);
  expect_indices_in_range(solid);
  EXPECT_EQ(expect_facing_its_normals(solid), 16 * 10 * 2 + 2 * 16);
  expect_unit_normals(solid);
  for (int i = 0; i < solid.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(at(solid.vertices, i)), 2.0, 1e-6);
    EXPECT_NEAR(glm::distance(at(solid.vertices, i) / 2.0, at(solid.normals, i)), 0, 1e-6);
  }
  // Wire: a strip down each slice, a loop round each stack.
  const Shape wire = sphere(2.0f, 16, 12, Style::kWire);
  ASSERT_EQ(wire.draws.size(), 2u);
  EXPECT_EQ(wire.draws[0].mode, static_cast<unsigned>(GL_LINE_STRIP));
  EXPECT_EQ(wire.draws[0].parts, 16);
  EXPECT_EQ(wire.draws[0].per_part, 13);
  EXPECT_EQ(wire.draws[1].mode, static_cast<unsigned>(GL_LINE_LOOP));
  EXPECT_EQ(wire.draws[1].parts, 11);
  expect_indices_in_range(wire);
  // freeglut draws nothing for no slices or one stack.
  EXPECT_TRUE(sphere(1.0f, 0, 5, Style::kSolid).empty());
  EXPECT_TRUE(sphere(1.0f, 5, 1, Style::kWire).empty());
}

TEST(GlutShapes, TheConeAndCylinderStandOnTheirBases) {
  const Shape c = cone(1.5f, 3.0f, 10, 4, Style::kSolid);
  EXPECT_EQ(c.vertex_count(), 10 * (4 + 2) + 1);
  expect_indices_in_range(c);
  EXPECT_GT(expect_facing_its_normals(c), 0);
  expect_unit_normals(c);
  for (int i = 0; i < c.vertex_count(); ++i) {
    const glm::dvec3 p = at(c.vertices, i);
    EXPECT_GE(p.z, -1e-6);
    EXPECT_LE(p.z, 3.0 + 1e-5);
    // On the base or the side: ρ = 1.5 (1 − z/3).
    if (i > 10) {
      EXPECT_NEAR(std::hypot(p.x, p.y), 1.5 * (1 - p.z / 3), 1e-5);
    }
  }
  const Shape y = cylinder(0.5f, 2.0f, 9, 3, Style::kSolid);
  EXPECT_EQ(y.vertex_count(), 9 * (3 + 3) + 2);
  expect_indices_in_range(y);
  EXPECT_GT(expect_facing_its_normals(y), 0);
  expect_unit_normals(y);
  const Shape wire = cylinder(0.5f, 2.0f, 9, 3, Style::kWire);
  ASSERT_EQ(wire.draws.size(), 2u);
  EXPECT_EQ(wire.draws[0].mode, static_cast<unsigned>(GL_LINES));
  EXPECT_EQ(wire.draws[1].parts, 4);  // a loop round each of the stacks + 1 side rings
  expect_indices_in_range(wire);
  EXPECT_TRUE(cone(1.0f, 1.0f, 5, 0, Style::kSolid).empty());
}

TEST(GlutShapes, TheTorusIsOnItsTube) {
  const Shape t = torus(0.25f, 1.0f, 8, 20, Style::kSolid);
  EXPECT_EQ(t.vertex_count(), 160);
  expect_indices_in_range(t);
  EXPECT_EQ(expect_facing_its_normals(t), 8 * 20 * 2);
  expect_unit_normals(t);
  for (int i = 0; i < t.vertex_count(); ++i) {
    const glm::dvec3 p = at(t.vertices, i);
    EXPECT_NEAR(std::hypot(std::hypot(p.x, p.y) - 1.0, p.z), 0.25, 1e-6);
  }
  EXPECT_TRUE(torus(0.25f, 1.0f, 1, 20, Style::kWire).empty());
}

TEST(GlutShapes, ThePolyhedraAreConvexWithTheirCornersOnASphere) {
  struct Case {
    Polyhedron which;
    int faces, corners_per_face;
    double radius;
  };
  const Case cases[] = {{Polyhedron::kTetrahedron, 4, 3, 1},
                        {Polyhedron::kOctahedron, 8, 3, 1},
                        {Polyhedron::kIcosahedron, 20, 3, 1},
                        {Polyhedron::kDodecahedron, 12, 5, std::sqrt(3.0)},
                        {Polyhedron::kRhombicDodecahedron, 12, 4, 1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(static_cast<int>(c.which));
    const Shape solid = polyhedron(c.which, Style::kSolid);
    EXPECT_EQ(solid.vertex_count(), c.faces * c.corners_per_face);
    expect_indices_in_range(solid);
    EXPECT_EQ(expect_facing_its_normals(solid), c.faces * (c.corners_per_face - 2));
    // (The rhombic dodecahedron's are not all on one sphere: its cube corners are nearer.)
    if (c.which != Polyhedron::kRhombicDodecahedron) {
      for (int i = 0; i < solid.vertex_count(); ++i)
        EXPECT_NEAR(glm::length(at(solid.vertices, i)), c.radius, 1e-6);
    }
    // Every face's normal is perpendicular to its edges and points away from the centre.
    for (int f = 0; f < c.faces; ++f) {
      const int first = f * c.corners_per_face;
      const glm::dvec3 n = at(solid.normals, first);
      for (int j = 1; j < c.corners_per_face; ++j) {
        EXPECT_NEAR(glm::dot(n, at(solid.vertices, first + j) - at(solid.vertices, first)), 0,
                    1e-6);
      }
      EXPECT_GT(glm::dot(n, at(solid.vertices, first)), 0);
    }
    if (c.which == Polyhedron::kIcosahedron) {
      // Cross products of two edges, as freeglut's: length a²·√3/2 for the edge a.
      const double a = glm::distance(at(solid.vertices, 0), at(solid.vertices, 1));
      for (int i = 0; i < solid.vertex_count(); ++i)
        EXPECT_NEAR(glm::length(at(solid.normals, i)), a * a * std::sqrt(3.0) / 2, 1e-6);
    } else if (c.which == Polyhedron::kRhombicDodecahedron) {
      // freeglut's: unit for the four faces round the equator, √½ for the eight slanted ones.
      for (int i = 0; i < solid.vertex_count(); ++i) {
        const double length = glm::length(at(solid.normals, i));
        EXPECT_TRUE(std::abs(length - 1) < 1e-6 || std::abs(length - std::sqrt(0.5)) < 1e-6)
            << length;
      }
    } else {
      expect_unit_normals(solid);
    }
    const Shape wire = polyhedron(c.which, Style::kWire);
    ASSERT_EQ(wire.draws.size(), 1u);
    EXPECT_EQ(wire.draws[0].mode, static_cast<unsigned>(GL_LINE_LOOP));
    EXPECT_EQ(wire.draws[0].parts, c.faces);
  }
  const Shape cube2 = cube(2.0f, Style::kSolid);
  EXPECT_EQ(expect_facing_its_normals(cube2), 12);
  for (float v : cube2.vertices) EXPECT_EQ(std::abs(v), 1.0f);
}

TEST(GlutShapes, TheSpongeIsFourHalfSizeSpongesAtTheCorners) {
  const Shape level0 = sierpinski_sponge(0, {0, 0, 0}, 1.0f, Style::kSolid);
  const Shape tetra = polyhedron(Polyhedron::kTetrahedron, Style::kSolid);
  EXPECT_EQ(level0.vertices, tetra.vertices);
  EXPECT_EQ(level0.normals, tetra.normals);
  const Shape level3 = sierpinski_sponge(3, {1, 2, 3}, 2.0f, Style::kSolid);
  EXPECT_EQ(level3.vertex_count(), 64 * 12);
  EXPECT_EQ(expect_facing_its_normals(level3), 64 * 4);
  for (int i = 0; i < level3.vertex_count(); ++i)
    EXPECT_LE(glm::distance(at(level3.vertices, i), glm::dvec3(1, 2, 3)), 2.0 + 1e-6);
  EXPECT_TRUE(sierpinski_sponge(-1, {0, 0, 0}, 1.0f, Style::kWire).empty());
}

// GLUT's teapot is Newell's: every vertex of glutSolidTeapot(2) is a point of Newell's patches
// turned y up (x, z, −y) and lowered by 1.575, as geom's evaluator computes it (in double), the
// turned copies the patch turned, the mirrored ones mirrored with their rows reversed.
TEST(GlutShapes, TheTeapotIsNewellsPatchesAsGlutArrangesThem) {
  for (const Style style : {Style::kSolid, Style::kWire}) {
    const int n = style == Style::kSolid ? 8 : 10;
    const Shape t = teapot(2.0f, style);
    ASSERT_EQ(t.vertex_count(), 32 * n * n);
    expect_indices_in_range(t);
    const std::vector<geom::BezierPatch> newell = geom::newell_patches();
    const int glut_patches[] = {0, 4, 8, 20, 24, 31, 12, 14, 16, 18};
    int vertex = 0;
    for (int k = 0; k < 10; ++k) {
      geom::BezierPatch p = newell[static_cast<std::size_t>(glut_patches[k])];
      if (k == 3) {  // GLUT opens the lid's pole row a little
        p.points[1] = {0, -0.002, 3.15};
        p.points[2] = {0.002, 0, 3.15};
      }
      const int copies = k < 6 ? 4 : 2;
      for (int copy = 0; copy < copies; ++copy) {
        for (int r = 0; r < n; ++r) {
          for (int c = 0; c < n; ++c, ++vertex) {
            const bool mirrored = k >= 6 && copy == 1;
            const double u = static_cast<double>(mirrored ? n - 1 - r : r) / (n - 1);
            const glm::dvec3 q = geom::patch_point(p, u, static_cast<double>(c) / (n - 1));
            glm::dvec3 e = {q.x, q.z - 1.575, -q.y};
            for (int turn = 0; turn < (k < 6 ? copy : 0); ++turn) e = {e.z, e.y, -e.x};
            if (mirrored) e.z = -e.z;
            ASSERT_NEAR(glm::distance(at(t.vertices, vertex), e), 0, 2e-6)
                << "patch " << k << " copy " << copy << " point " << r << "," << c;
          }
        }
      }
    }
    if (style == Style::kSolid) {
      EXPECT_EQ(t.texcoords.size(), static_cast<std::size_t>(t.vertex_count()) * 2);
      // Clockwise seen from outside, as the original GLUT's teapot is — but for a few triangles
      // next to the lid's and the bottom's poles (patches 12–15 and 20–23), whose vertices on
      // the pole carry the axis as their normal.
      for (const auto& tri : triangles(t)) {
        const glm::dvec3 a = at(t.vertices, tri[0]), b = at(t.vertices, tri[1]);
        const glm::dvec3 face = glm::cross(b - a, at(t.vertices, tri[2]) - a);
        const glm::dvec3 normal =
            at(t.normals, tri[0]) + at(t.normals, tri[1]) + at(t.normals, tri[2]);
        if (glm::length(face) < 1e-9 || glm::dot(face, normal) < 0) continue;
        const int patch = tri[0] / 64, row = tri[0] % 64 / 8;
        EXPECT_TRUE(((patch >= 12 && patch < 16) || (patch >= 20 && patch < 24)) && row == 0)
            << "triangle " << tri[0] << " " << tri[1] << " " << tri[2];
      }
      // (Unit, but for the pole rows' neighbours GLUT leaves as they come.)
      int unit = 0;
      for (int i = 0; i < t.vertex_count(); ++i)
        unit += std::abs(glm::length(at(t.normals, i)) - 1) < 1e-6 ? 1 : 0;
      EXPECT_EQ(unit, t.vertex_count());
    }
  }
}

// The teapot's control points are read as doubles and rounded to float; freeglut's are float
// literals. The two roundings agree for every number of the data.
TEST(GlutShapes, TheTeapotDataRoundsToFloatAsFreeglutsLiteralsDo) {
  const std::vector<std::uint8_t> bytes =
      read_file(testing::examples_dir() + "/../data/teapot.bpt");
  const std::string text(bytes.begin(), bytes.end());
  int numbers = 0;
  const char* p = text.c_str();
  while (*p != '\0') {
    if (*p == '-' || *p == '.' || (*p >= '0' && *p <= '9')) {
      char* end = nullptr;
      const float direct = std::strtof(p, &end);
      const auto via_double = static_cast<float>(std::strtod(p, nullptr));
      ASSERT_EQ(direct, via_double) << std::string(p, static_cast<std::size_t>(end - p));
      p = end;
      ++numbers;
    } else {
      ++p;
    }
  }
  EXPECT_GT(numbers, 306 * 3);
}

}  // namespace
}  // namespace facet::glut
