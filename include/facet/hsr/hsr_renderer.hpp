// The hidden-surface methods as interchangeable renderers of one HsrScene, so the same polygons
// can be drawn every way and compared: the z-buffer (the reference), the plain painter's
// algorithm, depth sort (Newell–Newell–Sancha), a BSP tree traversed back to front for the viewer,
// and ray casting through a bounding-volume hierarchy. All shade pixels the same way (frame.hpp,
// polygon_fill.hpp), so they differ only where their visibility decisions do.
#pragma once

#include <optional>
#include <string_view>

#include "facet/core/image.hpp"
#include "facet/hsr/bsp_tree.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

enum class HsrMethod { kZBuffer, kPainter, kDepthSort, kBsp, kWarnock, kScanline, kRayCast };

// "zbuffer", "painter", "depth-sort", "bsp", "warnock", "scanline", "raycast".
std::optional<HsrMethod> parse_hsr_method(std::string_view name);
std::string_view to_string(HsrMethod method);

struct HsrOptions {
  bool cull_back_faces = false;  // drop clockwise (back-facing) triangles first
  BspHeuristic bsp = BspHeuristic::kFewestSplits;
};

ImageRgba8 render_hsr(const HsrScene& scene, HsrMethod method, const HsrOptions& options = {});

}  // namespace facet::hsr
