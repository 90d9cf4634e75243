// The hidden-surface renderers (hsr_renderer.hpp).
#include "facet/hsr/hsr_renderer.hpp"

#include "facet/hsr/back_face.hpp"
#include "facet/hsr/depth_sort.hpp"
#include "facet/hsr/frame.hpp"
#include "facet/hsr/painter.hpp"
#include "facet/hsr/ray_casting.hpp"
#include "facet/hsr/scanline.hpp"
#include "facet/hsr/warnock.hpp"
#include "facet/hsr/zbuffer.hpp"

namespace facet::hsr {

std::optional<HsrMethod> parse_hsr_method(std::string_view name) {
  if (name == "zbuffer") return HsrMethod::kZBuffer;
  if (name == "painter") return HsrMethod::kPainter;
  if (name == "depth-sort") return HsrMethod::kDepthSort;
  if (name == "bsp") return HsrMethod::kBsp;
  if (name == "warnock") return HsrMethod::kWarnock;
  if (name == "scanline") return HsrMethod::kScanline;
  if (name == "raycast") return HsrMethod::kRayCast;
  return std::nullopt;
}

std::string_view to_string(HsrMethod method) {
  switch (method) {
    case HsrMethod::kZBuffer:
      return "zbuffer";
    case HsrMethod::kPainter:
      return "painter";
    case HsrMethod::kDepthSort:
      return "depth-sort";
    case HsrMethod::kBsp:
      return "bsp";
    case HsrMethod::kWarnock:
      return "warnock";
    case HsrMethod::kScanline:
      return "scanline";
    case HsrMethod::kRayCast:
      return "raycast";
  }
  return "";
}

ImageRgba8 render_hsr(const HsrScene& input, HsrMethod method, const HsrOptions& options) {
  const HsrScene culled = options.cull_back_faces ? cull_back_faces(input) : HsrScene{};
  const HsrScene& scene = options.cull_back_faces ? culled : input;
  const PolygonSet set = polygons_of(scene);
  switch (method) {
    case HsrMethod::kZBuffer:
      return render_zbuffer(scene, set);
    case HsrMethod::kPainter:
      return render_painter(scene, set);
    case HsrMethod::kRayCast:
      return render_ray_cast(scene, set);
    case HsrMethod::kWarnock:
      return render_warnock(scene, set).image;
    case HsrMethod::kScanline:
      return render_scanline(scene, set);
    case HsrMethod::kDepthSort: {
      const DepthSortResult sorted = depth_sort(set.polygons);
      std::vector<ScreenPolygon> ordered;
      for (std::uint32_t i : sorted.order) ordered.push_back(sorted.polygons[i]);
      Frame frame(scene, set);
      frame.paint(ordered);
      return frame.take();
    }
    case HsrMethod::kBsp: {
      const BspTree tree(set.polygons, options.bsp);
      std::vector<ScreenPolygon> ordered;
      for (std::uint32_t i : tree.back_to_front({0, 0, -1, 0})) ordered.push_back(tree.pieces()[i]);
      Frame frame(scene, set);
      frame.paint(ordered);
      return frame.take();
    }
  }
  return render_zbuffer(scene, set);
}

}  // namespace facet::hsr
