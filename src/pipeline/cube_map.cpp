// Cube-map face selection and sampling.
#include "facet/pipeline/cube_map.hpp"

#include <cmath>

#include <glm/common.hpp>

namespace facet::pipeline {

namespace {

// GL's table: for each face, which component (and sign) becomes sc and tc. Index 0, 1, 2 is
// x, y, z.
struct FaceAxes {
  int s_axis;
  float s_sign;
  int t_axis;
  float t_sign;
};
constexpr FaceAxes kAxes[kCubeFaces] = {
    {2, -1, 1, -1},  // +X: sc = −rz, tc = −ry
    {2, +1, 1, -1},  // −X: sc = +rz, tc = −ry
    {0, +1, 2, +1},  // +Y: sc = +rx, tc = +rz
    {0, +1, 2, -1},  // −Y: sc = +rx, tc = −rz
    {0, +1, 1, -1},  // +Z: sc = +rx, tc = −ry
    {0, -1, 1, -1},  // −Z: sc = −rx, tc = −ry
};

int major_axis(glm::vec3 r) noexcept {
  const glm::vec3 a = glm::abs(r);
  if (a.x >= a.y && a.x >= a.z) return 0;
  return a.y >= a.z ? 1 : 2;
}

}  // namespace

CubeCoordinates cube_coordinates(glm::vec3 r) noexcept {
  const int axis = major_axis(r);
  const float ma = r[axis];
  if (ma == 0) return {};
  return cube_face_coordinates(static_cast<CubeFace>(2 * axis + (ma < 0 ? 1 : 0)), r);
}

CubeCoordinates cube_face_coordinates(CubeFace face, glm::vec3 r) noexcept {
  CubeCoordinates c;
  const int axis = static_cast<int>(face) / 2;
  const float ma = r[axis];
  if (ma == 0) return c;
  c.face = face;
  const FaceAxes& f = kAxes[static_cast<int>(c.face)];
  c.sc = f.s_sign * r[f.s_axis];
  c.tc = f.t_sign * r[f.t_axis];
  c.ma = ma;
  const float m = std::abs(ma);
  c.st = {(c.sc / m + 1) / 2, (c.tc / m + 1) / 2};
  return c;
}

glm::vec2 cube_face_derivative(const CubeCoordinates& c, glm::vec3 dr) noexcept {
  const FaceAxes& f = kAxes[static_cast<int>(c.face)];
  const int axis = static_cast<int>(c.face) / 2;
  const float m = std::abs(c.ma);
  if (m == 0) return {0, 0};
  // s = (sc/|ma| + 1)/2 with |ma| = sign·r[axis]: ds = (dsc·|ma| − sc·d|ma|) / (2 ma²).
  const float dm = (c.ma < 0 ? -1.0f : 1.0f) * dr[axis];
  const float dsc = f.s_sign * dr[f.s_axis], dtc = f.t_sign * dr[f.t_axis];
  return {(dsc * m - c.sc * dm) / (2 * m * m), (dtc * m - c.tc * dm) / (2 * m * m)};
}

glm::vec4 texture_cube(const Texture& cube, const Sampler& sampler, glm::vec3 r, glm::vec3 ddx,
                       glm::vec3 ddy, float bias) noexcept {
  const CubeCoordinates c = cube_coordinates(r);
  const glm::vec2 dx = cube_face_derivative(c, ddx), dy = cube_face_derivative(c, ddy);
  const float lambda = query_lod(cube, sampler, {dx, 0}, {dy, 0}, bias);
  return texture_lod(cube, sampler, {c.st, 0}, lambda, c.face);
}

glm::vec4 texture_cube_lod(const Texture& cube, const Sampler& sampler, glm::vec3 r,
                           float lambda) noexcept {
  const CubeCoordinates c = cube_coordinates(r);
  return texture_lod(cube, sampler, {c.st, 0}, lambda, c.face);
}

}  // namespace facet::pipeline
