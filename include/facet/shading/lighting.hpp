// The lighting equation, in eye coordinates (the eye at the origin looking down −z):
//
//   colour = emission + ka·Ia(global)
//          + Σ over lights  att · spot · ( ka·Ia + kd·Id·max(l·n, 0) + ks·Is·spec )
//
// with l the unit vector towards the light, n the unit normal, att = 1 / (a + b·d + c·d²) for
// point lights (1 for directional ones), spot = max(−l·s, 0)^exponent inside the cutoff cone and
// 0 outside, and the specular factor
//
//   Phong:        spec = max(v·r, 0)^α,  r = 2(l·n)n − l
//   Blinn–Phong:  spec = max(n·h, 0)^β,  h = (l + v) / |l + v|   (OpenGL's fixed function)
//
// spec = 0 where l·n ≤ 0 (a light behind the surface makes no highlight). v is the unit vector
// towards the eye: from the point (a local viewer) or (0, 0, 1) (GL's default, an infinitely
// distant viewer). Each component of the result is clamped to [0, 1], and alpha is the
// material's.
#pragma once

#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/shading/light.hpp"
#include "facet/shading/material.hpp"

namespace facet::shading {

enum class ReflectionModel { kPhong, kBlinnPhong };

struct LightingModel {
  glm::vec3 global_ambient{0.2f};  // GL_LIGHT_MODEL_AMBIENT
  bool local_viewer = false;       // GL_LIGHT_MODEL_LOCAL_VIEWER
  ReflectionModel reflection = ReflectionModel::kBlinnPhong;
};

// The colour of the surface point `position` with unit normal `normal`, both in eye
// coordinates, under lights already in eye coordinates (to_eye). For the back of a two-sided
// surface, pass the back material and the negated normal.
glm::vec4 illuminate(const LightingModel& model, std::span<const Light> lights,
                     const Material& material, glm::vec3 position, glm::vec3 normal) noexcept;

// One light's share of the sum above, unclamped (for tests and for shaders that need it alone).
glm::vec3 light_contribution(const LightingModel& model, const Light& light,
                             const Material& material, glm::vec3 position,
                             glm::vec3 normal) noexcept;

}  // namespace facet::shading
