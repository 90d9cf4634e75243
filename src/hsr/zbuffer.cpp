// The z-buffer (zbuffer.hpp).
#include "facet/hsr/zbuffer.hpp"

#include <limits>
#include <vector>

#include "facet/hsr/frame.hpp"
#include "facet/hsr/polygon_fill.hpp"

namespace facet::hsr {

ImageRgba8 render_zbuffer(const HsrScene& scene, const PolygonSet& set) {
  Frame frame(scene, set);
  std::vector<double> depth(
      static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height),
      std::numeric_limits<double>::infinity());
  for (const ScreenPolygon& p : set.polygons) {
    const Plane2& z = set.shades[p.source]->depth;
    fill_polygon(p, scene.width, scene.height, [&](int x, int y) {
      double& d = depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(scene.width) +
                        static_cast<std::size_t>(x)];
      const double here = z.at(x + 0.5, y + 0.5);
      if (here < d) {
        d = here;
        frame.shade(p, x, y);
      }
    });
  }
  return frame.take();
}

}  // namespace facet::hsr
