// The painter's algorithm in its plain form: sort the polygons by their farthest depth and paint
// them farthest first, so nearer ones paint over. Without the depth-sort tests and splitting it
// fails where polygons overlap cyclically or pass through one another; the tests show that.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

// Indices into set.polygons, farthest maximum depth first; of equal depths the higher index
// first, so that the lower one ends on top, as the z-buffer keeps the first drawn.
std::vector<std::uint32_t> painter_order(const PolygonSet& set);

ImageRgba8 render_painter(const HsrScene& scene, const PolygonSet& set);

}  // namespace facet::hsr
