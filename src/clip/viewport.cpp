// Window-to-viewport matrices and the 3D viewport transform.
#include "facet/clip/viewport.hpp"

#include <algorithm>

namespace facet::clip {
namespace {

glm::dmat3 affine(double sx, double sy, double tx, double ty) {
  return glm::dmat3(glm::dvec3(sx, 0, 0), glm::dvec3(0, sy, 0), glm::dvec3(tx, ty, 1));
}

}  // namespace

glm::dmat3 window_to_viewport(const ClipWindow& w, const ClipWindow& v) {
  const double sx = (v.xmax - v.xmin) / (w.xmax - w.xmin);
  const double sy = (v.ymax - v.ymin) / (w.ymax - w.ymin);
  return affine(sx, sy, v.xmin - w.xmin * sx, v.ymin - w.ymin * sy);
}

glm::dmat3 window_to_viewport_uniform(const ClipWindow& w, const ClipWindow& v) {
  const double s =
      std::min((v.xmax - v.xmin) / (w.xmax - w.xmin), (v.ymax - v.ymin) / (w.ymax - w.ymin));
  // Centre: the window's centre goes to the viewport's centre.
  const double cx = (v.xmin + v.xmax) / 2 - s * (w.xmin + w.xmax) / 2;
  const double cy = (v.ymin + v.ymax) / 2 - s * (w.ymin + w.ymax) / 2;
  return affine(s, s, cx, cy);
}

glm::dvec3 ndc_to_window(glm::dvec3 n, const Viewport3d& v) noexcept {
  return {v.x + (n.x + 1) * v.width / 2, v.y + (n.y + 1) * v.height / 2,
          v.depth_near + (n.z + 1) * (v.depth_far - v.depth_near) / 2};
}

}  // namespace facet::clip
