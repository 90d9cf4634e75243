// Meshes into window-space triangles (screen_scene.hpp).
#include "facet/hsr/screen_scene.hpp"

#include "facet/clip/homogeneous_clip.hpp"
#include "facet/core/error.hpp"

namespace facet::hsr {
namespace {

struct ClipVertex {
  glm::dvec4 clip;
  glm::dvec4 color;
};

}  // namespace

void add_mesh(HsrScene& scene, const geom::Mesh& mesh, const glm::dmat4& mvp,
              std::span<const glm::dvec4> colors) {
  mesh.validate();
  if (!colors.empty() && colors.size() != mesh.positions.size())
    throw_invalid_argument("colours", colors.size(), "must be one per vertex");
  const auto color_of = [&](std::uint32_t i) {
    if (!colors.empty()) return colors[i];
    return mesh.colors.empty() ? glm::dvec4(1) : glm::dvec4(mesh.colors[i]);
  };
  const auto position = [](const ClipVertex& v) { return v.clip; };
  const auto lerp = [](const ClipVertex& a, const ClipVertex& b, double t) {
    return ClipVertex{a.clip + t * (b.clip - a.clip), a.color + t * (b.color - a.color)};
  };
  clip::ClipPolygon<ClipVertex, 10> poly, scratch;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    poly.count = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[t + k];
      poly.push({mvp * glm::dvec4(glm::dvec3(mesh.positions[i]), 1), color_of(i)});
    }
    const int n = clip::clip_polygon(poly, scratch, clip::kClipAllPlanes, position, lerp);
    if (n < 3) continue;
    const auto window = [&](const ClipVertex& v) {
      const glm::dvec3 ndc = glm::dvec3(v.clip) / v.clip.w;
      return glm::dvec3((ndc.x + 1) * 0.5 * scene.width, (ndc.y + 1) * 0.5 * scene.height,
                        (ndc.z + 1) * 0.5);
    };
    for (int k = 1; k + 1 < n; ++k) {
      ScreenTriangle s;
      for (int c = 0; c < 3; ++c) {
        const ClipVertex& v = poly.vertices[static_cast<std::size_t>(c == 0 ? 0 : k + c - 1)];
        s.window[static_cast<std::size_t>(c)] = window(v);
        s.inv_w[static_cast<std::size_t>(c)] = 1 / v.clip.w;
        s.color[static_cast<std::size_t>(c)] = v.color;
      }
      scene.triangles.push_back(s);
    }
  }
}

}  // namespace facet::hsr
