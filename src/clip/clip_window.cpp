// Validation of clip windows and segments.
#include "facet/clip/clip_window.hpp"

#include <cmath>

#include "facet/core/error.hpp"

namespace facet::clip {

ClipWindow ClipWindow::make(double xmin, double ymin, double xmax, double ymax) {
  const std::string text = str_cat(xmin, ",", ymin, ",", xmax, ",", ymax);
  for (double v : {xmin, ymin, xmax, ymax}) {
    if (!std::isfinite(v)) throw_invalid_argument("window", text, "coordinates must be finite");
  }
  if (!(xmin < xmax) || !(ymin < ymax)) {
    throw_invalid_argument("window", text,
                           "needs xmin < xmax and ymin < ymax (it is empty or inverted)");
  }
  return {xmin, ymin, xmax, ymax};
}

void check_segment(glm::dvec2 p0, glm::dvec2 p1) {
  for (double v : {p0.x, p0.y, p1.x, p1.y}) {
    if (!std::isfinite(v)) {
      throw_invalid_argument("segment",
                             str_cat("(", p0.x, ", ", p0.y, ") - (", p1.x, ", ", p1.y, ")"),
                             "coordinates must be finite");
    }
  }
}

}  // namespace facet::clip
