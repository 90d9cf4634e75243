// The picture every hidden-surface method paints: the background, then polygons shaded from their
// source triangles at pixel centres. Object-order methods paint whole polygons in an order
// (farthest first); image-order methods set each pixel to its visible polygon.
#pragma once

#include <span>

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

class Frame {
 public:
  Frame(const HsrScene& scene, const PolygonSet& set);

  // The polygon's colour at the centre of pixel (x, y).
  void shade(const ScreenPolygon& polygon, int x, int y);
  // Every covered pixel of each polygon, in order: the painter's drawing.
  void paint(std::span<const ScreenPolygon> polygons);
  ImageRgba8 take() { return std::move(image_); }

 private:
  const PolygonSet& set_;
  ImageRgba8 image_;
};

// A colour in [0, 1] to 8 bits, rounded.
Rgba8 to_rgba8(const glm::dvec4& c) noexcept;

}  // namespace facet::hsr
