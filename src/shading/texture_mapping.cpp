// Two-part texture mapping: intermediate surfaces and the second mappings onto them.
#include "facet/shading/texture_mapping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <tuple>

#include <glm/geometric.hpp>

#include "facet/geom/normals.hpp"
#include "facet/pipeline/cube_map.hpp"

namespace facet::shading {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The mapping's frame: x to the right of a viewer facing the front, y up the axis, z out of the
// front (the seam is behind, at −z).
struct Frame {
  glm::vec3 right, up, front;
  glm::vec3 point(const TextureMapping& m, glm::vec3 p) const noexcept {
    return direction(p - m.center);
  }
  glm::vec3 direction(glm::vec3 v) const noexcept {
    return {glm::dot(v, right), glm::dot(v, up), glm::dot(v, front)};
  }
};

Frame frame_of(const TextureMapping& m) noexcept {
  const glm::vec3 up = glm::normalize(m.axis);
  const glm::vec3 front = -glm::normalize(m.seam - glm::dot(m.seam, up) * up);
  return {glm::cross(up, front), up, front};
}

// s around the axis: 0 at the seam (−z), ¼ at −x, ½ at the front (+z), ¾ at +x, so that it
// increases to the right seen from the front.
float around(glm::vec3 l) noexcept {
  const float s = std::atan2(-l.x, -l.z) / (2 * kPi);
  return s < 0 ? s + 1 : s;
}

// The smallest λ ≥ 0 with |o + λd| = r, measured across the axis (a cylinder) or in space (a
// sphere); −1 when the ray misses.
float ray_hit(glm::vec3 o, glm::vec3 d, float r, bool across_axis) noexcept {
  if (across_axis) o.y = d.y = 0;
  const float a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - r * r;
  if (a < 1e-12f) return -1;
  const float disc = b * b - a * c;
  if (disc < 0) return -1;
  const float root = std::sqrt(disc);
  const float near = (-b - root) / a, far = (-b + root) / a;
  if (near >= 0) return near;
  return far >= 0 ? far : -1;
}

glm::vec2 cylinder_st(const TextureMapping& m, glm::vec3 l) noexcept {
  return {around(l), l.y / m.height + 0.5f};
}

glm::vec2 sphere_st(glm::vec3 l) noexcept {
  const float length = glm::length(l);
  if (length == 0) return {0.5f, 0.5f};
  return {around(l), std::asin(std::clamp(l.y / length, -1.0f, 1.0f)) / kPi + 0.5f};
}

// The face of the box a local vector leans furthest towards, in the box scaled to a unit cube.
pipeline::CubeFace box_face(const TextureMapping& m, glm::vec3 v) noexcept {
  return pipeline::cube_coordinates(v / (0.5f * m.extent)).face;
}

// A box face's (s, t), oriented as GL's cube-map faces: the point projected straight onto the
// face (the intermediate's normal) or pushed onto it along the ray from the centre (centroid).
glm::vec2 box_st(const TextureMapping& m, glm::vec3 l, pipeline::CubeFace face,
                 bool from_centre) noexcept {
  glm::vec3 unit = l / (0.5f * m.extent);
  const int axis = static_cast<int>(face) / 2;
  const float sign = static_cast<int>(face) % 2 == 0 ? 1.0f : -1.0f;
  if (!from_centre || unit[axis] * sign <= 0) unit[axis] = sign;
  return pipeline::cube_face_coordinates(face, unit).st;
}

glm::vec2 plane_st(const TextureMapping& m, glm::vec3 l) noexcept {
  return {l.x / m.extent.x + 0.5f, l.y / m.extent.y + 0.5f};
}

// The local point on the intermediate that the object's normal ray reaches, if it does.
bool normal_ray_point(const TextureMapping& m, glm::vec3 l, glm::vec3 n, glm::vec3& hit) noexcept {
  if (m.surface != IntermediateSurface::kCylinder && m.surface != IntermediateSurface::kSphere)
    return false;
  const float lambda = ray_hit(l, n, m.radius, m.surface == IntermediateSurface::kCylinder);
  if (lambda < 0) return false;
  hit = l + lambda * n;
  return true;
}

}  // namespace

TextureMapping fit_mapping(IntermediateSurface surface, SecondMapping second,
                           const geom::Bounds3& box, glm::vec3 axis, glm::vec3 seam) {
  TextureMapping m;
  m.surface = surface;
  m.second = second;
  m.axis = glm::normalize(axis);
  m.seam = seam;
  m.center = 0.5f * (box.min + box.max);
  const Frame f = frame_of(m);
  glm::vec3 lo{INFINITY}, hi{-INFINITY};
  float across = 0, farthest = 0;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner{c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y,
                           c & 4 ? box.max.z : box.min.z};
    const glm::vec3 l = f.point(m, corner);
    lo = glm::min(lo, l);
    hi = glm::max(hi, l);
    across = std::max(across, std::hypot(l.x, l.z));
    farthest = std::max(farthest, glm::length(l));
  }
  m.extent = glm::max(hi - lo, glm::vec3(1e-6f));
  m.height = m.extent.y;
  m.radius = std::max(surface == IntermediateSurface::kSphere ? farthest : across, 1e-6f);
  return m;
}

glm::vec2 map_point(const TextureMapping& m, glm::vec3 p, glm::vec3 n) noexcept {
  const Frame f = frame_of(m);
  glm::vec3 l = f.point(m, p);
  const glm::vec3 ln = f.direction(n);
  const bool by_normal = m.second == SecondMapping::kObjectNormal && glm::dot(ln, ln) > 0;
  switch (m.surface) {
    case IntermediateSurface::kPlane:
      return plane_st(m, l);
    case IntermediateSurface::kBox: {
      const pipeline::CubeFace face = box_face(m, by_normal ? ln * (0.5f * m.extent) : l);
      return box_st(m, l, face, m.second == SecondMapping::kCentroid);
    }
    case IntermediateSurface::kCylinder:
    case IntermediateSurface::kSphere:
      break;
  }
  glm::vec3 hit{0};
  if (by_normal && normal_ray_point(m, l, ln, hit)) l = hit;
  if (m.surface == IntermediateSurface::kSphere) return sphere_st(l);
  if (m.second == SecondMapping::kCentroid) {
    // The ray from the centre meets the side at radius r: scale the point out to it.
    const float across = std::hypot(l.x, l.z);
    if (across > 0) l *= m.radius / across;
  }
  return cylinder_st(m, l);
}

geom::Mesh with_texture_coordinates(const geom::Mesh& input, const TextureMapping& m) {
  const bool need_normals = m.second == SecondMapping::kObjectNormal && input.normals.empty();
  const geom::Mesh source = need_normals ? geom::with_vertex_normals(input) : input;
  source.validate();
  const Frame f = frame_of(m);
  const bool wraps =
      m.surface == IntermediateSurface::kCylinder || m.surface == IntermediateSurface::kSphere;

  geom::Mesh out;
  const bool has_normals = !source.normals.empty(), has_colors = !source.colors.empty();
  std::map<std::tuple<std::uint32_t, float, float>, std::uint32_t> made;
  auto vertex = [&](std::uint32_t i, glm::vec2 st) {
    const auto key = std::make_tuple(i, st.x, st.y);
    const auto found = made.find(key);
    if (found != made.end()) return found->second;
    const auto index = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(source.positions[i]);
    if (has_normals) out.normals.push_back(source.normals[i]);
    if (has_colors) out.colors.push_back(source.colors[i]);
    out.texcoords.push_back(st);
    made.emplace(key, index);
    return index;
  };
  const glm::vec3 zero{0};
  for (std::size_t t = 0; t + 2 < source.indices.size(); t += 3) {
    std::array<std::uint32_t, 3> v{source.indices[t], source.indices[t + 1], source.indices[t + 2]};
    std::array<glm::vec2, 3> st;
    if (m.surface == IntermediateSurface::kBox) {
      // One face for the whole triangle: its centroid's, or its face normal's.
      const glm::vec3 a = source.positions[v[0]], b = source.positions[v[1]],
                      c = source.positions[v[2]];
      const glm::vec3 chooser = m.second == SecondMapping::kObjectNormal
                                    ? f.direction(glm::cross(b - a, c - a)) * (0.5f * m.extent)
                                    : f.point(m, (a + b + c) / 3.0f);
      const pipeline::CubeFace face = box_face(m, chooser);
      for (int k = 0; k < 3; ++k)
        st[static_cast<std::size_t>(k)] =
            box_st(m, f.point(m, source.positions[v[static_cast<std::size_t>(k)]]), face,
                   m.second == SecondMapping::kCentroid);
    } else {
      for (std::size_t k = 0; k < 3; ++k)
        st[k] = map_point(m, source.positions[v[k]], has_normals ? source.normals[v[k]] : zero);
    }
    if (wraps) {
      // Across the seam: lift the small s values by one turn. A corner on the axis (a pole) has
      // no direction of its own: it takes the mean s of the other two.
      const float lo = std::min({st[0].x, st[1].x, st[2].x}),
                  hi = std::max({st[0].x, st[1].x, st[2].x});
      if (hi - lo > 0.5f)
        for (auto& c : st)
          if (c.x < 0.5f) c.x += 1;
      for (std::size_t k = 0; k < 3; ++k) {
        const glm::vec3 l = f.point(m, source.positions[v[k]]);
        if (std::hypot(l.x, l.z) <= 1e-6f * m.radius)
          st[k].x = 0.5f * (st[(k + 1) % 3].x + st[(k + 2) % 3].x);
      }
    }
    for (std::size_t k = 0; k < 3; ++k) out.indices.push_back(vertex(v[k], st[k]));
  }
  return out;
}

}  // namespace facet::shading
