// GLU's quadrics and GLUT's torus as meshes (quadric_meshes.hpp).
#include "facet/geom/quadric_meshes.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

constexpr double kPi = std::numbers::pi;

struct GridVertex {
  glm::dvec3 position, normal;
  glm::dvec2 texcoord;
};

void check_count(const char* what, int n, int least) {
  if (n < least || n > 4096)
    throw_invalid_argument(what, n, str_cat("must be in [", least, ", 4096]"));
}

void check_nonnegative(const char* what, double v) {
  if (!(v >= 0) || !std::isfinite(v))
    throw_invalid_argument(what, v, "must be finite and non-negative");
}

// A (columns + 1) × (rows + 1) grid of vertices from `vertex(i, j)` and two triangles per cell,
// (i, j), (i + 1, j), (i, j + 1) and (i + 1, j), (i + 1, j + 1), (i, j + 1) when `ij_outward` (the
// cross product of the i and j directions points out), else the other way round; reversed again
// for kInside, whose normals are negated. Collapsed triangles are left out.
Mesh grid_mesh(int columns, int rows, bool ij_outward, QuadricOrientation orientation,
               const std::function<GridVertex(int, int)>& vertex) {
  const bool inside = orientation == QuadricOrientation::kInside;
  Mesh m;
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= columns; ++i) {
      const GridVertex v = vertex(i, j);
      m.positions.emplace_back(v.position);
      m.normals.emplace_back(inside ? -v.normal : v.normal);
      m.texcoords.emplace_back(v.texcoord);
    }
  }
  const auto at = [columns](int i, int j) {
    return static_cast<std::uint32_t>(j * (columns + 1) + i);
  };
  const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3 &pa = m.positions[a], &pb = m.positions[b], &pc = m.positions[c];
    if (pa == pb || pb == pc || pc == pa) return;
    if (ij_outward != inside) {
      m.indices.insert(m.indices.end(), {a, b, c});
    } else {
      m.indices.insert(m.indices.end(), {a, c, b});
    }
  };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      triangle(at(i, j), at(i + 1, j), at(i, j + 1));
      triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

// sin and cos of 2π·i/n, exactly periodic: i = n gives i = 0's values.
glm::dvec2 slice_angle(int i, int n, double start = 0, double sweep = 2 * kPi) {
  const double angle = start + sweep * (i == n && sweep == 2 * kPi ? 0 : i) / n;
  return {std::sin(angle), std::cos(angle)};
}

}  // namespace

Mesh quadric_sphere(double radius, int slices, int stacks, QuadricOrientation orientation) {
  check_nonnegative("sphere radius", radius);
  check_count("sphere slices", slices, 2);
  check_count("sphere stacks", stacks, 1);
  // The i direction (+x at θ = 0 on the equator) × the j direction (−z) is +y: outward.
  return grid_mesh(slices, stacks, true, orientation, [&](int i, int j) {
    const glm::dvec2 t = slice_angle(i, slices);
    const double phi = kPi * j / stacks;
    // Exactly at the poles, so the pole's triangles collapse and are dropped.
    const double s = j == 0 || j == stacks ? 0 : std::sin(phi), c = std::cos(phi);
    const glm::dvec3 n(s * t.x, s * t.y, c);
    return GridVertex{
        radius * n, n, {1 - static_cast<double>(i) / slices, 1 - static_cast<double>(j) / stacks}};
  });
}

Mesh quadric_cylinder(double base_radius, double top_radius, double height, int slices, int stacks,
                      QuadricOrientation orientation) {
  check_nonnegative("cylinder base radius", base_radius);
  check_nonnegative("cylinder top radius", top_radius);
  check_nonnegative("cylinder height", height);
  check_count("cylinder slices", slices, 2);
  check_count("cylinder stacks", stacks, 1);
  const double delta = base_radius - top_radius, length = std::hypot(delta, height);
  if (length == 0) throw_invalid_argument("cylinder", "", "has a side of zero length");
  // i direction +x at θ = 0, j direction up the side: their cross product points inward.
  return grid_mesh(slices, stacks, false, orientation, [&](int i, int j) {
    const glm::dvec2 t = slice_angle(i, slices);
    const double rho = base_radius - delta * j / stacks, z = height * j / stacks;
    return GridVertex{{rho * t.x, rho * t.y, z},
                      {height / length * t.x, height / length * t.y, delta / length},
                      {1 - static_cast<double>(i) / slices, static_cast<double>(j) / stacks}};
  });
}

Mesh quadric_disk(double inner_radius, double outer_radius, int slices, int loops,
                  QuadricOrientation orientation) {
  return quadric_partial_disk(inner_radius, outer_radius, slices, loops, 0, 360, orientation);
}

Mesh quadric_partial_disk(double inner_radius, double outer_radius, int slices, int loops,
                          double start_degrees, double sweep_degrees,
                          QuadricOrientation orientation) {
  check_nonnegative("disk inner radius", inner_radius);
  if (!(outer_radius > 0) || !std::isfinite(outer_radius))
    throw_invalid_argument("disk outer radius", outer_radius, "must be finite and positive");
  if (inner_radius > outer_radius)
    throw_invalid_argument("disk inner radius", inner_radius, "must not exceed the outer radius");
  check_count("disk slices", slices, 2);
  check_count("disk loops", loops, 1);
  if (!std::isfinite(start_degrees) || !std::isfinite(sweep_degrees))
    throw_invalid_argument("disk angles", "", "must be finite");
  if (sweep_degrees < -360 || sweep_degrees > 360) sweep_degrees = 360;
  if (sweep_degrees < 0) {
    start_degrees += sweep_degrees;
    sweep_degrees = -sweep_degrees;
  }
  const double start = start_degrees * kPi / 180;
  const double sweep = sweep_degrees == 360 ? 2 * kPi : sweep_degrees * kPi / 180;
  const double delta = outer_radius - inner_radius;
  // i direction +x at θ = 0, j direction towards the centre (−y): their cross product is −z.
  return grid_mesh(slices, loops, false, orientation, [&](int i, int j) {
    const glm::dvec2 t = slice_angle(i, slices, start, sweep);
    const double rho = j == loops ? inner_radius : outer_radius - delta * j / loops;
    const double tex = rho / outer_radius / 2;
    return GridVertex{{rho * t.x, rho * t.y, 0}, {0, 0, 1}, {0.5 + tex * t.x, 0.5 + tex * t.y}};
  });
}

Mesh torus(double tube_radius, double ring_radius, int sides, int rings) {
  check_nonnegative("torus tube radius", tube_radius);
  check_nonnegative("torus ring radius", ring_radius);
  check_count("torus sides", sides, 3);
  check_count("torus rings", rings, 3);
  // i direction +y at θ = 0, φ = 0; j direction +z: their cross product is +x, outward.
  return grid_mesh(rings, sides, true, QuadricOrientation::kOutside, [&](int i, int j) {
    const glm::dvec2 theta = slice_angle(i, rings), phi = slice_angle(j, sides);
    // slice_angle gives (sin, cos).
    const glm::dvec3 n(phi.y * theta.y, phi.y * theta.x, phi.x);
    const glm::dvec3 centre(ring_radius * theta.y, ring_radius * theta.x, 0);
    return GridVertex{centre + tube_radius * n,
                      n,
                      {static_cast<double>(i) / rings, static_cast<double>(j) / sides}};
  });
}

}  // namespace facet::geom
