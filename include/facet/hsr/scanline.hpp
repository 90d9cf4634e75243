// Scan-line hidden-surface removal (Watkins): one scan line at a time, across the whole scene.
// A polygon table (bucketed by the first row each polygon covers) feeds an active list; on each
// row every active polygon's covered span is found from its edges, its entry and exit become
// events along the row, and a sweep keeps each polygon's in/out flag. A span where one polygon
// is in takes its colour outright; depths are compared only where spans overlap, pixel by pixel.
#pragma once

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

struct ScanlineStats {
  std::size_t spans = 0;           // runs with at least one polygon in
  std::size_t depth_compares = 0;  // pixels where two or more were in
};

ImageRgba8 render_scanline(const HsrScene& scene, const PolygonSet& set,
                           ScanlineStats* stats = nullptr);

}  // namespace facet::hsr
