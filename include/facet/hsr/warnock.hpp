// Warnock's area subdivision: look at a window area and decide it if it is simple enough, else
// split it in four. Each polygon is, against the area, disjoint (covers none of its pixel
// centres), contained, intersecting, or surrounding (covers the whole area). The decisions:
//
//   (a) every polygon disjoint: the background;
//   (b) one polygon contained or intersecting, the rest disjoint: the background, then that
//       polygon's pixels;
//   (c) one surrounding polygon, the rest disjoint: that polygon everywhere;
//   (d) a surrounding polygon nearer than every other over the whole area: that polygon;
//   (e) otherwise subdivide; an area of one pixel takes the polygon nearest at its centre.
//
// The subdivision is a quadtree over the window, kept when asked for (traces and the
// --show-subdivision drawing).
#pragma once

#include <cstdint>
#include <vector>

#include "facet/core/image.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

enum class WarnockDecision {
  kEmpty,        // (a)
  kSingle,       // (b)
  kSurrounding,  // (c)
  kNearest,      // (d)
  kSubdivided,   // (e): its four children follow
  kPixel,        // (e) at one pixel
};
std::string_view to_string(WarnockDecision decision);

struct WarnockArea {
  int x0, y0, x1, y1;  // pixels [x0, x1) × [y0, y1)
  WarnockDecision decision;
  int polygon = -1;  // the deciding polygon for kSingle, kSurrounding, kNearest, kPixel
  int depth = 0;     // in the quadtree
};

struct WarnockResult {
  ImageRgba8 image;
  std::vector<WarnockArea> areas;  // in visiting order (depth first), when kept
};

WarnockResult render_warnock(const HsrScene& scene, const PolygonSet& set, bool keep_areas = false);

// The subdivision drawn over an image: each decided area's outline, coloured by its decision.
void draw_subdivision(ImageRgba8& image, const std::vector<WarnockArea>& areas);

}  // namespace facet::hsr
