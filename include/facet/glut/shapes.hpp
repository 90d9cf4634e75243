// GLUT's geometric objects — sphere, cone, cylinder, torus, cube, the Platonic solids, the
// rhombic dodecahedron, the Sierpiński sponge and the teapot — as the vertex, normal and index
// arrays freeglut 3 builds for them, and the draws it makes from them. The pictures a program
// gets depend on more than the surface: on the exact float vertices (freeglut computes them in
// float, its circles from sin and cos in double of float angles), on each solid's triangles and
// strips (which diagonal splits a face, which vertex provokes), on where each line loop starts,
// and on the normals, which for the icosahedron are its faces' unnormalised cross products and
// for the teapot those of the first size drawn. So these are computed as freeglut computes them,
// operation for operation, and drawn by the same GL calls (geometry.cpp), so that a program's
// frames on Facet are the ones it gets on freeglut.
//
// Every shape is centred on the origin; the round ones have their axis along z (the cone's and
// the cylinder's base at z = 0), the teapot's is y, its spout along +x.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace facet::glut {

// `parts` draws of `per_part` vertices: the k-th from vertex k·per_part of the arrays, or, where
// there are indices, from index k·per_part of `indices`.
struct ShapeDraw {
  unsigned mode = 0;  // GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_LINES, GL_LINE_STRIP or GL_LINE_LOOP
  int parts = 0;
  int per_part = 0;
  std::vector<std::uint16_t> indices;  // (freeglut's indices are 16-bit: past 65,535 vertices
                                       // they wrap, as freeglut warns)
};

struct Shape {
  std::vector<float> vertices;   // x, y, z of each vertex
  std::vector<float> normals;    // one per vertex
  std::vector<float> texcoords;  // s, t of each vertex: the solid teapot's only
  std::vector<ShapeDraw> draws;  // in order

  int vertex_count() const noexcept { return static_cast<int>(vertices.size() / 3); }
  bool empty() const noexcept { return draws.empty(); }
};

enum class Style { kSolid, kWire };

// Nothing (an empty shape) where freeglut draws nothing: fewer than 1 slice or 2 stacks for the
// sphere, 1 slice or 1 stack for the cone and cylinder, 2 sides or rings for the torus.
Shape sphere(float radius, int slices, int stacks, Style style);
Shape cone(float base, float height, int slices, int stacks, Style style);
Shape cylinder(float radius, float height, int slices, int stacks, Style style);
Shape torus(float inner_radius, float outer_radius, int sides, int rings, Style style);

enum class Polyhedron {
  kTetrahedron,          // radius 1
  kOctahedron,           // radius 1
  kIcosahedron,          // radius 1
  kDodecahedron,         // radius √3
  kRhombicDodecahedron,  // radius 1
};
Shape polyhedron(Polyhedron which, Style style);
// Edge `size`.
Shape cube(float size, Style style);
// The tetrahedron subdivided `levels` times into four half-size copies at its corners, centred
// on `offset`, of radius `scale`; nothing for levels < 0.
Shape sierpinski_sponge(int levels, const std::array<double, 3>& offset, float scale, Style style);

// The teapot of glutSolidTeapot(size) and glutWireTeapot(size): Newell's patches (geom's
// teapot data) as GLUT arranges them — one quadrant of the rim, body, lid and bottom turned to
// the other three, one side of the handle and spout mirrored — evaluated on 8 × 8 points a patch
// (solid, as triangles, with texture coordinates) or 10 × 10 (wire, as line strips both ways).
Shape teapot(float size, Style style);

}  // namespace facet::glut
