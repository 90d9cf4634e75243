// Face and vertex normals.
#include "facet/geom/normals.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace facet::geom {

glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) noexcept {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  return length > 0 ? n / length : glm::vec3(0);
}

namespace {

// The angle of triangle (a, b, c) at a.
float corner_angle(glm::vec3 a, glm::vec3 b, glm::vec3 c) noexcept {
  const glm::vec3 u = b - a, v = c - a;
  const float lu = glm::length(u), lv = glm::length(v);
  if (lu == 0 || lv == 0) return 0;
  return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

}  // namespace

Mesh with_vertex_normals(const Mesh& mesh, NormalWeighting weighting, float crease_degrees) {
  mesh.validate();
  const std::size_t faces = mesh.triangle_count();
  // Each face's unit normal and, per corner, its weight.
  std::vector<glm::vec3> normal(faces);
  std::vector<float> weight(3 * faces);
  // The faces around each vertex.
  std::vector<std::vector<std::uint32_t>> around(mesh.positions.size());
  for (std::size_t f = 0; f < faces; ++f) {
    const std::uint32_t* i = &mesh.indices[3 * f];
    const glm::vec3 a = mesh.positions[i[0]], b = mesh.positions[i[1]], c = mesh.positions[i[2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    normal[f] = face_normal(a, b, c);
    const glm::vec3 p[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      weight[3 * f + k] = weighting == NormalWeighting::kArea
                              ? 0.5f * glm::length(cross)
                              : corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      around[i[k]].push_back(static_cast<std::uint32_t>(f));
    }
  }
  const float crease_cos = std::cos(glm::radians(std::clamp(crease_degrees, 0.0f, 180.0f)));
  Mesh out;
  out.indices.resize(mesh.indices.size());
  // One output vertex per (input vertex, normal) pair.
  std::map<std::tuple<std::uint32_t, float, float, float>, std::uint32_t> made;
  for (std::size_t f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[3 * f + k];
      glm::vec3 sum(0);
      for (std::uint32_t g : around[v]) {
        if (g != f && glm::dot(normal[g], normal[f]) < crease_cos) continue;
        // The weight of face g's corner at v.
        int corner = 0;
        while (mesh.indices[3 * g + corner] != v) ++corner;
        sum += weight[3 * g + corner] * normal[g];
      }
      const float length = glm::length(sum);
      const glm::vec3 n = length > 0 ? sum / length : normal[f];
      const auto key = std::make_tuple(v, n.x, n.y, n.z);
      auto [it, inserted] = made.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
      if (inserted) {
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(n);
        if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
        if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[v]);
      }
      out.indices[3 * f + k] = it->second;
    }
  }
  return out;
}

}  // namespace facet::geom
