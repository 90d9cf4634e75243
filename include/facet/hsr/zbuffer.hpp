// The z-buffer, the reference every other method is compared with: each covered pixel keeps the
// polygon whose depth plane is nearest at its centre (LESS: of equal depths the first drawn
// stays). Depth across a polygon is its plane z = a·x + b·y + c, which the texts compute
// incrementally along a scan line as Δz = −(A/C)·Δx; here it is evaluated at each centre.
#pragma once

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

ImageRgba8 render_zbuffer(const HsrScene& scene, const PolygonSet& set);

}  // namespace facet::hsr
