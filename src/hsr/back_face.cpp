// Back-face culling (back_face.hpp).
#include "facet/hsr/back_face.hpp"

#include <glm/geometric.hpp>

namespace facet::hsr {

bool front_facing(const std::array<glm::dvec3, 3>& t, glm::dvec3 eye) noexcept {
  const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
  return glm::dot(eye - t[0], n) >= 0;
}

bool front_facing(const ScreenTriangle& t) noexcept {
  const glm::dvec3 &a = t.window[0], &b = t.window[1], &c = t.window[2];
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) > 0;
}

HsrScene cull_back_faces(const HsrScene& scene) {
  HsrScene out = scene;
  out.triangles.clear();
  for (const ScreenTriangle& t : scene.triangles)
    if (front_facing(t)) out.triangles.push_back(t);
  return out;
}

}  // namespace facet::hsr
