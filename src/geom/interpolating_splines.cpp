// Interpolating splines and Lagrange interpolation (interpolating_splines.hpp).
#include "facet/geom/interpolating_splines.hpp"

#include <algorithm>

#include "facet/core/error.hpp"

namespace facet::geom {

std::vector<std::array<glm::dvec3, 4>> kochanek_bartels(std::span<const glm::dvec3> p,
                                                        const KochanekBartels& k) {
  if (p.size() < 2) throw Error(ErrorKind::kInvalidArgument, "spline: needs at least two points");
  for (double v : {k.tension, k.continuity, k.bias}) {
    if (!(v >= -1 && v <= 1)) throw_invalid_argument("spline parameter", v, "must be in [-1, 1]");
  }
  const double t = k.tension, c = k.continuity, b = k.bias;
  const std::size_t n = p.size();
  // The neighbours, the end points standing in for the missing ones.
  const auto at = [&](std::ptrdiff_t i) {
    return p[static_cast<std::size_t>(
        std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(n) - 1))];
  };
  std::vector<glm::dvec3> out(n), in(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::ptrdiff_t>(i);
    const glm::dvec3 back = at(s) - at(s - 1), ahead = at(s + 1) - at(s);
    out[i] = ((1 - t) * (1 + b) * (1 + c) / 2) * back + ((1 - t) * (1 - b) * (1 - c) / 2) * ahead;
    in[i] = ((1 - t) * (1 + b) * (1 - c) / 2) * back + ((1 - t) * (1 - b) * (1 + c) / 2) * ahead;
  }
  std::vector<std::array<glm::dvec3, 4>> segments;
  for (std::size_t i = 0; i + 1 < n; ++i)
    segments.push_back({p[i], p[i] + out[i] / 3.0, p[i + 1] - in[i + 1] / 3.0, p[i + 1]});
  return segments;
}

std::vector<std::array<glm::dvec3, 4>> cardinal_spline(std::span<const glm::dvec3> p,
                                                       double tension) {
  return kochanek_bartels(p, {tension, 0, 0});
}

std::vector<std::array<glm::dvec3, 4>> catmull_rom(std::span<const glm::dvec3> p) {
  return kochanek_bartels(p, {});
}

double lagrange_basis(std::span<const double> u, std::size_t k, double t) {
  double l = 1;
  for (std::size_t j = 0; j < u.size(); ++j) {
    if (j != k) l *= (t - u[j]) / (u[k] - u[j]);
  }
  return l;
}

glm::dvec3 lagrange_point(std::span<const glm::dvec3> p, std::span<const double> u, double t) {
  if (p.empty()) throw Error(ErrorKind::kInvalidArgument, "lagrange: no points");
  std::vector<double> params(u.begin(), u.end());
  if (params.empty()) {
    for (std::size_t k = 0; k < p.size(); ++k)
      params.push_back(p.size() == 1 ? 0.0
                                     : static_cast<double>(k) / static_cast<double>(p.size() - 1));
  }
  if (params.size() != p.size())
    throw Error(ErrorKind::kInvalidArgument, "lagrange: one parameter per point");
  for (std::size_t k = 1; k < params.size(); ++k) {
    if (!(params[k] > params[k - 1]))
      throw Error(ErrorKind::kInvalidArgument, "lagrange: parameters must increase");
  }
  glm::dvec3 sum(0);
  for (std::size_t k = 0; k < p.size(); ++k) sum += lagrange_basis(params, k, t) * p[k];
  return sum;
}

}  // namespace facet::geom
