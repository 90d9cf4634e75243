// The quadric surfaces of GLU (sphere, cylinder and cone, disk, partial disk) and GLUT's torus as
// indexed triangle meshes with normals and texture coordinates, laid out exactly as GLU lays them
// out, so that a GL layer can draw gluSphere & co. from them:
//
//   sphere:   slice i, stack j at θ = 2πi/slices, φ = πj/stacks, the point
//             r (sin φ sin θ, sin φ cos θ, cos φ) (stack 0 at +z), texture (1 − i/slices,
//             1 − j/stacks), normal the unit point;
//   cylinder: base radius at z = 0, top radius at z = height, the point (ρ sin θ, ρ cos θ, z),
//             normal (h sin θ, h cos θ, base − top)/L with L the side's slant length, texture
//             (1 − i/slices, j/stacks); a cone is a cylinder with top radius 0;
//   disk:     loops from the outer radius (loop 0) to the inner one in the plane z = 0, the point
//             (ρ sin θ, ρ cos θ, 0) with θ from `start_degrees` (measured from +y towards +x, as
//             GLU does) over `sweep_degrees`, normal +z, texture (½ + ρ/(2R) sin θ, ½ + ρ/(2R) cos
//             θ);
//   torus:    ring i at θ = 2πi/rings around z, side j at φ = 2πj/sides around the tube, the
//             point ((R + r cos φ) cos θ, (R + r cos φ) sin θ, r sin φ), texture (i/rings,
//             j/sides).
//
// The seam is a column of duplicated vertices (texture s 0 and 1); triangles that collapse (at
// the poles, a cone's apex, a disk's centre) are left out, their vertices kept for the texture
// coordinates. Triangles are counter-clockwise seen from outside, or, `kInside`, from inside,
// with the normals reversed (gluQuadricOrientation).
#pragma once

#include "facet/geom/mesh.hpp"

namespace facet::geom {

enum class QuadricOrientation { kOutside, kInside };

// Each throws kInvalidArgument as GLU reports GLU_INVALID_VALUE: slices < 2, stacks or loops < 1
// (slices < 3, sides < 3 for the torus), a negative radius or height, a zero-length cylinder side,
// inner radius > outer; also more than 4096 slices, stacks, loops, rings or sides.
Mesh quadric_sphere(double radius, int slices, int stacks,
                    QuadricOrientation orientation = QuadricOrientation::kOutside);
Mesh quadric_cylinder(double base_radius, double top_radius, double height, int slices, int stacks,
                      QuadricOrientation orientation = QuadricOrientation::kOutside);
Mesh quadric_disk(double inner_radius, double outer_radius, int slices, int loops,
                  QuadricOrientation orientation = QuadricOrientation::kOutside);
// A sweep outside [−360, 360] is taken as 360, as GLU does; a negative one runs the other way.
Mesh quadric_partial_disk(double inner_radius, double outer_radius, int slices, int loops,
                          double start_degrees, double sweep_degrees,
                          QuadricOrientation orientation = QuadricOrientation::kOutside);
// glutSolidTorus(tube_radius, ring_radius, sides, rings).
Mesh torus(double tube_radius, double ring_radius, int sides, int rings);

}  // namespace facet::geom
