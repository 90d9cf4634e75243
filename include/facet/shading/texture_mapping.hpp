// Two-part texture mapping (the texts' answer to finding s(x, y, z), t(x, y, z) for an arbitrary
// object): the texture is first put on a simple intermediate surface — a plane, a cylinder, a
// sphere or a box — whose own parameters give (s, t), and each point of the object is then sent
// to a point of that surface by one of three second mappings:
//
//   - the intermediate's normal: the point's projection along the surface's normal (straight out
//     from a cylinder's axis, from a sphere's centre, across a plane or a box face);
//   - the object's normal: where the ray from the point along its normal meets the surface;
//   - the centroid: where the ray from the intermediate's centre through the point meets it.
//
// The intermediates, in the mapping's frame (origin at `center`, `axis` up, the seam, where s = 0
// and 1 meet, towards `seam`; x to the right of a viewer facing the front, opposite the seam):
//   plane:    s, t from the coordinates across the axis, over the extent;
//   cylinder: s = θ/2π around the axis from the seam, t = height along the axis / `height` + ½
//             (the texts' x = r cos 2πu, y = r sin 2πu, z = v·h, read backwards);
//   sphere:   s = θ/2π as for the cylinder, t = latitude φ/π + ½ (0 at the bottom pole);
//   box:      the face the point's direction (or normal) leans furthest towards, then that face's
//             planar mapping, the six faces laid out like GL's cube-map faces.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::shading {

enum class IntermediateSurface { kPlane, kCylinder, kSphere, kBox };
enum class SecondMapping { kIntermediateNormal, kObjectNormal, kCentroid };

struct TextureMapping {
  IntermediateSurface surface = IntermediateSurface::kSphere;
  SecondMapping second = SecondMapping::kIntermediateNormal;
  glm::vec3 center{0};
  glm::vec3 axis{0, 1, 0};   // unit
  glm::vec3 seam{0, 0, -1};  // perpendicular to the axis (its component along it is ignored)
  float radius = 1;          // cylinder and sphere
  float height = 2;          // cylinder: t spans [−height/2, height/2] along the axis
  glm::vec3 extent{2};       // plane and box: the sides along x, the axis and z
};

// The mapping of `surface` fitted around a box in the frame of `axis` and `seam`: centred on the
// box, the radius reaching its farthest corner (a sphere) or its farthest corner across the axis
// (a cylinder), the height and extents those of the box's corners in the frame.
TextureMapping fit_mapping(IntermediateSurface surface, SecondMapping second,
                           const geom::Bounds3& box, glm::vec3 axis = {0, 1, 0},
                           glm::vec3 seam = {0, 0, -1});

// (s, t) for the object point p with unit normal n (n is only read by kObjectNormal; where its
// ray misses the surface, or n is zero, the intermediate's normal is used).
glm::vec2 map_point(const TextureMapping& mapping, glm::vec3 p, glm::vec3 n) noexcept;

// The mesh with texture coordinates from the mapping (normals averaged from the faces first when
// kObjectNormal needs them and the mesh has none). Triangles that straddle the seam of a
// cylinder or sphere, and box triangles whose corners would fall on different faces, get
// vertices of their own, so that no triangle interpolates across a jump in s or t: a seam
// triangle's small s values are raised by 1 (with REPEAT wrapping they read the same texels),
// and a box triangle takes the face of its centroid (or its face normal) for all three corners.
geom::Mesh with_texture_coordinates(const geom::Mesh& mesh, const TextureMapping& mapping);

}  // namespace facet::shading
