// Supersampled image-order painting of panel functions, one row per thread-pool task.
#include "demos/painter.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/transfer.hpp"

namespace facet::demos {

std::vector<Panel> layout_row(int width, int height, std::vector<PanelFunction> functions) {
  const int n = static_cast<int>(functions.size());
  // n panels of side s with n + 1 gaps of s/16 across, and 2 gaps vertically.
  const double s = std::min(width / (n + (n + 1) / 16.0), height / (1 + 2 / 16.0));
  const double gap = s / 16.0;
  const double total = n * s + (n - 1) * gap;
  std::vector<Panel> panels;
  for (int i = 0; i < n; ++i) {
    panels.push_back(
        {(width - total) / 2 + i * (s + gap), (height - s) / 2, s, std::move(functions[i])});
  }
  return panels;
}

ImageRgba8 paint(int width, int height, glm::dvec3 background, std::span<const Panel> panels,
                 ThreadPool& pool) {
  constexpr int kGrid = 4;  // 4×4 samples per pixel
  ImageRgba8 image(width, height);
  const auto linear = [](glm::dvec3 c) {
    return glm::dvec3(srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b));
  };
  const glm::dvec3 background_linear = linear(background);
  pool.parallel_for(0, static_cast<std::size_t>(height), 1, [&](std::size_t lo, std::size_t hi) {
    for (int y = static_cast<int>(lo); y < static_cast<int>(hi); ++y) {
      for (int x = 0; x < width; ++x) {
        glm::dvec3 sum(0);
        for (int j = 0; j < kGrid; ++j) {
          for (int i = 0; i < kGrid; ++i) {
            const glm::dvec2 p(x + (i + 0.5) / kGrid, y + (j + 0.5) / kGrid);
            glm::dvec3 c = background_linear;
            for (const Panel& panel : panels) {
              const glm::dvec2 uv = (p - glm::dvec2(panel.x, panel.y)) / panel.size;
              if (uv.x < 0 || uv.y < 0 || uv.x > 1 || uv.y > 1) continue;
              if (auto color = panel.color(uv, 1.0 / panel.size)) c = linear(*color);
            }
            sum += c;
          }
        }
        const glm::dvec3 mean = sum / double(kGrid * kGrid);
        image(x, y) = {srgb_encode_8(float(mean.r)), srgb_encode_8(float(mean.g)),
                       srgb_encode_8(float(mean.b)), 255};
      }
    }
  });
  return image;
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) noexcept {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

bool on_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double half_width) noexcept {
  return distance_to_segment(p, a, b) <= half_width;
}

}  // namespace facet::demos
