// B-spline and NURBS surfaces (bspline_surface.hpp).
#include "facet/geom/bspline_surface.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/parametric_surface.hpp"

namespace facet::geom {
namespace {

// The basis functions of one direction at a parameter: the span, the p + 1 values and their
// derivatives.
struct DirectionBasis {
  int span = 0;
  std::vector<double> n, dn;
};

DirectionBasis basis_at(const std::vector<double>& knots, int degree, int count, double t) {
  DirectionBasis b;
  b.span = find_span(knots, degree, count, t);
  b.n = basis_functions(knots, degree, b.span, t);
  b.dn = basis_derivatives(knots, degree, b.span, t);
  return b;
}

double extent(const BSplineSurface& s) {
  return net_extent(s.points);
}

SurfaceDomain domain_of(const BSplineSurface& s) {
  return {s.u_start(), s.u_end(), s.v_start(), s.v_end()};
}

}  // namespace

void BSplineSurface::validate() const {
  if (count_u < 1 || count_v < 1 ||
      points.size() != static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v))
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("b-spline surface: ", points.size(), " points for a ", count_u, "×",
                        count_v, " net"));
  if (!weights.empty() && weights.size() != points.size())
    throw Error(ErrorKind::kInvalidArgument, str_cat("b-spline surface: ", weights.size(),
                                                     " weights for ", points.size(), " points"));
  // Each direction as a curve over one row or column (the checks on knots and degree).
  BSpline u{degree_u, knots_u, std::vector<glm::dvec3>(static_cast<std::size_t>(count_u)), {}};
  BSpline v{degree_v, knots_v, std::vector<glm::dvec3>(static_cast<std::size_t>(count_v)), {}};
  u.validate();
  v.validate();
  for (double w : weights) {
    if (!(w > 0) || !std::isfinite(w))
      throw Error(ErrorKind::kInvalidArgument, "b-spline surface: weights must be positive");
  }
}

std::vector<double> basis_derivatives(std::span<const double> knots, int p, int span, double u) {
  std::vector<double> d(static_cast<std::size_t>(p) + 1, 0.0);
  if (p == 0) return d;
  // N(span−p+1 … span, p−1): the p functions of one degree less.
  const std::vector<double> lower = basis_functions(knots, p - 1, span, u);
  const auto t = [&](int k) { return knots[static_cast<std::size_t>(k)]; };
  const auto ratio = [](double a, double b) { return b == 0 ? 0.0 : a / b; };
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    // N(i,p−1) is lower[j − 1] (absent for j = 0), N(i+1,p−1) is lower[j] (absent for j = p).
    double v = 0;
    if (j > 0) v += ratio(p, t(i + p) - t(i)) * lower[static_cast<std::size_t>(j) - 1];
    if (j < p) v -= ratio(p, t(i + p + 1) - t(i + 1)) * lower[static_cast<std::size_t>(j)];
    d[static_cast<std::size_t>(j)] = v;
  }
  return d;
}

SurfacePoint evaluate_surface(const BSplineSurface& s, double u, double v) {
  s.validate();
  u = std::clamp(u, s.u_start(), s.u_end());
  v = std::clamp(v, s.v_start(), s.v_end());
  const DirectionBasis bu = basis_at(s.knots_u, s.degree_u, s.count_u, u);
  const DirectionBasis bv = basis_at(s.knots_v, s.degree_v, s.count_v, v);
  // Homogeneous sums A = Σ N M w P (xyz) and W = Σ N M w (w), with their derivatives.
  glm::dvec4 a(0), au(0), av(0);
  for (int k = 0; k <= s.degree_u; ++k) {
    const int i = bu.span - s.degree_u + k;
    for (int l = 0; l <= s.degree_v; ++l) {
      const int j = bv.span - s.degree_v + l;
      const auto idx = static_cast<std::size_t>(i * s.count_v + j);
      const double w = s.weights.empty() ? 1.0 : s.weights[idx];
      const glm::dvec4 h(s.points[idx] * w, w);
      const double nu = bu.n[static_cast<std::size_t>(k)], du = bu.dn[static_cast<std::size_t>(k)];
      const double nv = bv.n[static_cast<std::size_t>(l)], dv = bv.dn[static_cast<std::size_t>(l)];
      a += nu * nv * h;
      au += du * nv * h;
      av += nu * dv * h;
    }
  }
  SurfacePoint out;
  out.point = glm::dvec3(a) / a.w;
  out.du = (glm::dvec3(au) - au.w * out.point) / a.w;
  out.dv = (glm::dvec3(av) - av.w * out.point) / a.w;
  return out;
}

glm::dvec3 surface_normal(const BSplineSurface& s, double u, double v) {
  return surface_normal(
      [&s](double uu, double vv) {
        const SurfacePoint p = evaluate_surface(s, uu, vv);
        return std::pair{p.du, p.dv};
      },
      u, v, domain_of(s), extent(s));
}

Mesh tessellate(const BSplineSurface& s, int nu, int nv) {
  s.validate();
  if (nu < 1 || nu > 1024) throw_invalid_argument("divisions in u", nu, "must be in [1, 1024]");
  if (nv < 1 || nv > 1024) throw_invalid_argument("divisions in v", nv, "must be in [1, 1024]");
  Mesh m;
  append_surface_grid(
      m, [&s](double u, double v) { return evaluate_surface(s, u, v).point; },
      [&s](double u, double v) {
        const SurfacePoint p = evaluate_surface(s, u, v);
        return std::pair{p.du, p.dv};
      },
      domain_of(s), extent(s), nu, nv);
  return m;
}

BSplineSurface extrusion(const BSpline& profile, glm::dvec3 offset) {
  profile.validate();
  BSplineSurface s;
  s.degree_u = profile.degree;
  s.knots_u = profile.knots;
  s.degree_v = 1;
  s.knots_v = {0, 0, 1, 1};
  s.count_u = static_cast<int>(profile.points.size());
  s.count_v = 2;
  for (std::size_t i = 0; i < profile.points.size(); ++i) {
    s.points.push_back(profile.points[i]);
    s.points.push_back(profile.points[i] + offset);
    if (!profile.weights.empty()) s.weights.insert(s.weights.end(), 2, profile.weights[i]);
  }
  return s;
}

BSplineSurface revolution(const BSpline& profile) {
  profile.validate();
  for (const glm::dvec3& p : profile.points) {
    if (p.y != 0 || p.x < 0)
      throw_invalid_argument("revolution profile", "", "must lie in the plane y = 0 with x ≥ 0");
  }
  const BSpline circle = nurbs_circle(1);
  BSplineSurface s;
  s.degree_u = circle.degree;
  s.knots_u = circle.knots;
  s.degree_v = profile.degree;
  s.knots_v = profile.knots;
  s.count_u = static_cast<int>(circle.points.size());
  s.count_v = static_cast<int>(profile.points.size());
  for (std::size_t i = 0; i < circle.points.size(); ++i) {
    for (std::size_t j = 0; j < profile.points.size(); ++j) {
      const glm::dvec3 p = profile.points[j];
      // The circle's point scaled by the profile's radius, at the profile's height.
      s.points.push_back({circle.points[i].x * p.x, circle.points[i].y * p.x, p.z});
      s.weights.push_back(circle.weights[i] * (profile.weights.empty() ? 1.0 : profile.weights[j]));
    }
  }
  return s;
}

}  // namespace facet::geom
