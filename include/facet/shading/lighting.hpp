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
//
// prepare_lighting() does the work that does not vary over a surface once per draw: the
// products of the material's and the lights' colours, point lights' positions divided by w,
// unit directions and the spot cutoffs' cosines. lit_color() then evaluates the equation for one
// point (T = float) or four at once (T = simd::F4) with identical results per lane.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"
#include "facet/shading/light.hpp"
#include "facet/shading/material.hpp"

namespace facet::shading {

enum class ReflectionModel { kPhong, kBlinnPhong };

struct LightingModel {
  glm::vec3 global_ambient{0.2f};  // GL_LIGHT_MODEL_AMBIENT
  bool local_viewer = false;       // GL_LIGHT_MODEL_LOCAL_VIEWER
  ReflectionModel reflection = ReflectionModel::kBlinnPhong;
};

// One light under one material, ready for the inner loop.
struct LightTerms {
  glm::vec3 position{0};  // a point light's eye position; a directional light's unit direction
  bool directional = true;
  glm::vec3 ambient{0}, diffuse{0}, specular{0};  // the material's times the light's
  bool attenuated = false;                        // not 1 / (1 + 0·d + 0·d²)
  float constant = 1, linear = 0, quadratic = 0;
  bool spot = false;
  glm::vec3 spot_direction{0, 0, -1};  // unit
  float spot_cos_cutoff = -1, spot_exponent = 0;
};

// A material under a set of lights.
struct SurfaceLighting {
  glm::vec3 base{0};  // emission + ka·Ia(global)
  float alpha = 1;
  float shininess = 0;
  bool local_viewer = false;
  ReflectionModel reflection = ReflectionModel::kBlinnPhong;
  std::vector<LightTerms> lights;
};

// Lights already in eye coordinates (to_eye).
SurfaceLighting prepare_lighting(const LightingModel& model, std::span<const Light> lights,
                                 const Material& material);

// The sum of the lighting equation, unclamped, at eye position p with unit normal n. With
// `specular`, the specular terms are summed there instead (GL's separate specular colour:
// GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR).
template <typename T>
simd::Vec3<T> light_sum(const SurfaceLighting& s, const simd::Vec3<T>& p, const simd::Vec3<T>& n,
                        simd::Vec3<T>* specular = nullptr) noexcept {
  using simd::Vec3;
  Vec3<T> color = simd::broadcast<T>(s.base);
  Vec3<T> v = simd::broadcast<T>({0, 0, 1});
  if (s.local_viewer) {
    const T length = simd::sqrt(dot(p, p));
    v = simd::select(length > 0.0f, -p * (1.0f / length), v);
  }
  for (const LightTerms& light : s.lights) {
    Vec3<T> l = simd::broadcast<T>(light.position);
    T attenuation = T{} + 1.0f;
    if (!light.directional) {
      const Vec3<T> to_light = l - p;
      const T d = simd::sqrt(dot(to_light, to_light));
      l = simd::select(d > 0.0f, to_light * (1.0f / d), n);
      if (light.attenuated)
        attenuation = 1.0f / (light.constant + light.linear * d + light.quadratic * d * d);
    }
    if (light.spot) {
      const T cos_angle = -dot(l, simd::broadcast<T>(light.spot_direction));
      attenuation = attenuation *
                    simd::select(cos_angle >= light.spot_cos_cutoff,
                                 simd::pow(simd::max(cos_angle, T{}), light.spot_exponent), T{});
    }
    const T l_dot_n = dot(l, n);
    Vec3<T> c = simd::broadcast<T>(light.ambient);
    c = simd::add_scaled(c, light.diffuse, simd::max(l_dot_n, T{}));
    T cosine;
    if (s.reflection == ReflectionModel::kPhong) {
      const Vec3<T> r = n * (2.0f * l_dot_n) - l;
      cosine = dot(v, r);
    } else {
      const Vec3<T> h = l + v;
      const T length = simd::sqrt(dot(h, h));
      cosine = simd::select(length > 0.0f, dot(n, h) / length, T{});
    }
    // max(cos, 0)^α, with 0⁰ = 1 as in GL: a shininess of 0 makes the whole lit side specular.
    const T spec =
        simd::select(l_dot_n > 0.0f, simd::pow(simd::max(cosine, T{}), s.shininess), T{});
    if (specular != nullptr) {
      *specular = *specular + simd::broadcast<T>(light.specular) * (spec * attenuation);
    } else {
      c = simd::add_scaled(c, light.specular, spec);
    }
    color = color + c * attenuation;
  }
  return color;
}

// The lit colour, each component clamped to [0, 1].
template <typename T>
simd::Vec3<T> lit_color(const SurfaceLighting& s, const simd::Vec3<T>& p,
                        const simd::Vec3<T>& n) noexcept {
  const simd::Vec3<T> c = light_sum(s, p, n);
  return {simd::clamp01(c.x), simd::clamp01(c.y), simd::clamp01(c.z)};
}

// The colour of the surface point `position` with unit normal `normal`, both in eye
// coordinates, under lights already in eye coordinates (to_eye). For the back of a two-sided
// surface, pass the back material and the negated normal.
glm::vec4 illuminate(const LightingModel& model, std::span<const Light> lights,
                     const Material& material, glm::vec3 position, glm::vec3 normal);

// One light's share of the sum above, unclamped (for tests and for shaders that need it alone).
glm::vec3 light_contribution(const LightingModel& model, const Light& light,
                             const Material& material, glm::vec3 position, glm::vec3 normal);

}  // namespace facet::shading
