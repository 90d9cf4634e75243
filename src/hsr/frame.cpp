// The picture of a hidden-surface method (frame.hpp).
#include "facet/hsr/frame.hpp"

#include <algorithm>
#include <cmath>

#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {

Rgba8 to_rgba8(const glm::dvec4& c) noexcept {
  const auto byte = [](double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
}

Frame::Frame(const HsrScene& scene, const PolygonSet& set)
    : set_(set), image_(scene.width, scene.height, to_rgba8(scene.background)) {}

void Frame::shade(const ScreenPolygon& polygon, int x, int y) {
  image_(x, y) = to_rgba8(set_.shades[polygon.source]->color_at(x + 0.5, y + 0.5));
}

void Frame::paint(std::span<const ScreenPolygon> polygons) {
  for (const ScreenPolygon& p : polygons)
    fill_polygon(p, image_.width(), image_.height(), [&](int x, int y) { shade(p, x, y); });
}

}  // namespace facet::hsr
