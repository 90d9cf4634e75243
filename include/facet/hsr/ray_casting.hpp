// Ray casting, the image-order method: for each pixel a ray from the eye through its centre, and
// the nearest polygon it meets. In window space the rays run parallel to z, so a ray meets a
// polygon where the polygon covers the pixel centre (the same rule as every fill here) and at the
// depth of its plane there. A bounding-volume hierarchy over the polygons' window rectangles,
// each node knowing its nearest depth, lets a ray skip what it cannot meet or what lies behind
// the nearest hit so far.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

class PolygonBvh {
 public:
  struct Node {
    double x0, y0, x1, y1, z0;   // window rectangle and nearest depth of everything below
    std::uint32_t first, count;  // a leaf's polygons in order(); count 0 for an inner node
    std::int32_t left = -1, right = -1;
  };

  explicit PolygonBvh(const PolygonSet& set);

  // The nearest polygon covering (x, y), the lower index among equal depths; nullopt for none.
  std::optional<std::uint32_t> cast(double x, double y) const;
  const std::vector<Node>& nodes() const noexcept { return nodes_; }

 private:
  const PolygonSet& set_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

ImageRgba8 render_ray_cast(const HsrScene& scene, const PolygonSet& set);

}  // namespace facet::hsr
