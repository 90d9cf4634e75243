// Which pixels a convex screen polygon covers, shared by every hidden-surface method so that they
// differ only in visibility: pixel (x, y) is covered when its centre (x + ½, y + ½) is inside, or
// on an edge that is a left edge or a top edge of the polygon (the top-left rule), so polygons that
// share an edge — a triangle's neighbours, or the two pieces of a split — cover each pixel along
// it once. Edge functions are evaluated from the edge's lexicographically smaller end, so the two
// polygons on either side of an edge compute exactly opposite values.
#pragma once

#include <algorithm>
#include <cmath>

#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

// Whether the point (px, py) is covered by the polygon (either orientation).
bool covers(const ScreenPolygon& polygon, double px, double py) noexcept;

// Calls covered(x, y) for each covered pixel inside [0, width) × [0, height), rows bottom up.
template <typename F>
void fill_polygon(const ScreenPolygon& polygon, int width, int height, F&& covered) {
  const PolygonBounds box = bounds_of(polygon);
  // Pixels whose centres may lie in the box.
  const int xa = std::max(0, static_cast<int>(std::floor(box.x0 - 0.5))),
            xb = std::min(width - 1, static_cast<int>(std::ceil(box.x1 - 0.5)));
  const int ya = std::max(0, static_cast<int>(std::floor(box.y0 - 0.5))),
            yb = std::min(height - 1, static_cast<int>(std::ceil(box.y1 - 0.5)));
  for (int y = ya; y <= yb; ++y) {
    for (int x = xa; x <= xb; ++x) {
      if (covers(polygon, x + 0.5, y + 0.5)) covered(x, y);
    }
  }
}

}  // namespace facet::hsr
