// Surface normals of triangle meshes: face normals by the cross product (counter-clockwise
// triangles face outward), and vertex normals averaged from the faces around each vertex —
// weighted by face area or by the angle the face makes at the vertex — with a crease angle:
// faces meeting at a sharper angle keep separate normals, so the vertex is split in two.
#pragma once

#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

// The unit normal of the counter-clockwise triangle a, b, c; zero for a degenerate one.
glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) noexcept;

enum class NormalWeighting { kArea, kAngle };

// The mesh with one normal per vertex. At each vertex, a face's normal averages the normals of
// the faces around the vertex within `crease_degrees` of it (180: all of them, a smooth
// surface); vertices whose faces end up with different normals are duplicated, with their
// colours; vertices no face uses are dropped. Degenerate faces contribute nothing. Throws as
// Mesh::validate does.
Mesh with_vertex_normals(const Mesh& mesh, NormalWeighting weighting = NormalWeighting::kAngle,
                         float crease_degrees = 180);

}  // namespace facet::geom
