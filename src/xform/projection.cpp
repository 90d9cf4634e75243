// Ortho, frustum, perspective, the simple perspective, and view normalization.
#include "facet/xform/projection.hpp"

#include <cmath>
#include <numbers>

#include "facet/core/error.hpp"
#include "facet/xform/matrix_rows.hpp"

namespace facet::xform {
namespace {

void check_finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) throw_invalid_argument("projection parameter", v, "must be finite");
  }
}

void check_extent(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (lo == hi) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat(lo_name, " = ", hi_name, " = ", lo, ": the view volume has no extent"));
  }
}

void check_depths(double near, double far) {
  if (!(near > 0)) throw_invalid_argument("near", near, "must be > 0 for a perspective projection");
  if (!(far > near)) throw_invalid_argument("far", far, str_cat("must be > near = ", near));
}

}  // namespace

glm::dmat4 ortho(double l, double r, double b, double t, double n, double f) {
  check_finite({l, r, b, t, n, f});
  check_extent("left", l, "right", r);
  check_extent("bottom", b, "top", t);
  check_extent("near", n, "far", f);
  return rows4({2 / (r - l), 0, 0, -(r + l) / (r - l)},   //
               {0, 2 / (t - b), 0, -(t + b) / (t - b)},   //
               {0, 0, -2 / (f - n), -(f + n) / (f - n)},  //
               {0, 0, 0, 1});
}

glm::dmat4 frustum(double l, double r, double b, double t, double n, double f) {
  check_finite({l, r, b, t, n, f});
  check_extent("left", l, "right", r);
  check_extent("bottom", b, "top", t);
  check_depths(n, f);
  return rows4({2 * n / (r - l), 0, (r + l) / (r - l), 0},        //
               {0, 2 * n / (t - b), (t + b) / (t - b), 0},        //
               {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)},  //
               {0, 0, -1, 0});
}

glm::dmat4 perspective(double fovy, double aspect, double n, double f) {
  check_finite({fovy, aspect, n, f});
  if (!(fovy > 0 && fovy < std::numbers::pi)) {
    throw_invalid_argument("fovy", fovy * 180 / std::numbers::pi, "must be in (0, 180) degrees");
  }
  if (!(aspect > 0)) throw_invalid_argument("aspect", aspect, "must be > 0");
  check_depths(n, f);
  const double top = n * std::tan(fovy / 2);
  const double right = top * aspect;
  return frustum(-right, right, -top, top, n, f);
}

glm::dmat4 simple_perspective(double d) {
  if (d == 0 || !std::isfinite(d))
    throw_invalid_argument("d", d,
                           "the projection plane must not pass through the centre of projection");
  return rows4({1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 1 / d, 0});
}

ViewNormalization normalize_frustum(double l, double r, double b, double t, double n, double f) {
  check_finite({l, r, b, t, n, f});
  check_extent("left", l, "right", r);
  check_extent("bottom", b, "top", t);
  check_depths(n, f);
  ViewNormalization v;
  // Shear so that the centre line of the frustum, through ((l+r)/2, (b+t)/2, −n), becomes the z
  // axis.
  v.shear =
      rows4({1, 0, (r + l) / (2 * n), 0}, {0, 1, (t + b) / (2 * n), 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
  // Scale the now symmetric sides x = ±z·(r−l)/(2n) to x = ±z.
  v.scale =
      rows4({2 * n / (r - l), 0, 0, 0}, {0, 2 * n / (t - b), 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
  // Perspective normalization: z' = (α z + β)/(−z) with α, β chosen so that −n ↦ −1, −f ↦ +1;
  // it is increasing in the distance −z, so depth order survives.
  const double alpha = -(f + n) / (f - n), beta = -2 * f * n / (f - n);
  v.perspective = rows4({1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, alpha, beta}, {0, 0, -1, 0});
  return v;
}

}  // namespace facet::xform
