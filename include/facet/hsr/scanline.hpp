// Scan-line hidden-surface removal (Watkins): one scan line at a time, across the whole scene.
// An edge table (edges bucketed by the first row whose centre line they reach, each knowing its
// polygon) feeds the active edge list; on each row the active edges' crossings are sorted by x,
// and walking them flips each polygon's in/out flag: in at its first crossing, out at its second,
// the stretch between being its span (its end pixels settled by the fill rule). Along the row the
// spans' ends are events; a run where one polygon is in takes its colour outright, and depths are
// compared only where spans overlap, pixel by pixel.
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
