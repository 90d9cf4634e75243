// Blending, c' = s·S + d·D under the GL factors and equations, with separate colour and alpha,
// and the comparison functions of the depth (and stencil) tests.
#pragma once

#include <type_traits>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/pipeline/render_state.hpp"

namespace facet::pipeline {

inline bool compare(CompareFunc f, float incoming, float stored) noexcept {
  switch (f) {
    case CompareFunc::kNever:
      return false;
    case CompareFunc::kLess:
      return incoming < stored;
    case CompareFunc::kEqual:
      return incoming == stored;
    case CompareFunc::kLessEqual:
      return incoming <= stored;
    case CompareFunc::kGreater:
      return incoming > stored;
    case CompareFunc::kNotEqual:
      return incoming != stored;
    case CompareFunc::kGreaterEqual:
      return incoming >= stored;
    case CompareFunc::kAlways:
      return true;
  }
  return false;
}

// Calls f(std::integral_constant<CompareFunc, F>) for the function F = func, so that a loop
// compiled inside f compares without a switch per fragment (compare(F, …) folds).
template <typename Fn>
decltype(auto) with_compare(CompareFunc func, Fn&& f) {
  using C = CompareFunc;
  switch (func) {
    case C::kNever:
      return f(std::integral_constant<C, C::kNever>{});
    case C::kLess:
      return f(std::integral_constant<C, C::kLess>{});
    case C::kEqual:
      return f(std::integral_constant<C, C::kEqual>{});
    case C::kLessEqual:
      return f(std::integral_constant<C, C::kLessEqual>{});
    case C::kGreater:
      return f(std::integral_constant<C, C::kGreater>{});
    case C::kNotEqual:
      return f(std::integral_constant<C, C::kNotEqual>{});
    case C::kGreaterEqual:
      return f(std::integral_constant<C, C::kGreaterEqual>{});
    case C::kAlways:
      break;
  }
  return f(std::integral_constant<C, C::kAlways>{});
}

// The factor as an RGBA weight, given source s, destination d and the constant colour c.
inline glm::vec4 blend_factor(BlendFactor f, glm::vec4 s, glm::vec4 d, glm::vec4 c) noexcept {
  switch (f) {
    case BlendFactor::kZero:
      return glm::vec4(0);
    case BlendFactor::kOne:
      return glm::vec4(1);
    case BlendFactor::kSrcColor:
      return s;
    case BlendFactor::kOneMinusSrcColor:
      return glm::vec4(1) - s;
    case BlendFactor::kDstColor:
      return d;
    case BlendFactor::kOneMinusDstColor:
      return glm::vec4(1) - d;
    case BlendFactor::kSrcAlpha:
      return glm::vec4(s.a);
    case BlendFactor::kOneMinusSrcAlpha:
      return glm::vec4(1 - s.a);
    case BlendFactor::kDstAlpha:
      return glm::vec4(d.a);
    case BlendFactor::kOneMinusDstAlpha:
      return glm::vec4(1 - d.a);
    case BlendFactor::kConstantColor:
      return c;
    case BlendFactor::kOneMinusConstantColor:
      return glm::vec4(1) - c;
    case BlendFactor::kConstantAlpha:
      return glm::vec4(c.a);
    case BlendFactor::kOneMinusConstantAlpha:
      return glm::vec4(1 - c.a);
    case BlendFactor::kSrcAlphaSaturate: {
      const float f_rgb = glm::min(s.a, 1 - d.a);
      return {f_rgb, f_rgb, f_rgb, 1};
    }
  }
  return glm::vec4(0);
}

inline glm::vec4 blend_equation(BlendEquation e, glm::vec4 s, glm::vec4 sf, glm::vec4 d,
                                glm::vec4 df) noexcept {
  switch (e) {
    case BlendEquation::kAdd:
      return s * sf + d * df;
    case BlendEquation::kSubtract:
      return s * sf - d * df;
    case BlendEquation::kReverseSubtract:
      return d * df - s * sf;
    case BlendEquation::kMin:
      return glm::min(s, d);  // factors are ignored, as in GL
    case BlendEquation::kMax:
      return glm::max(s, d);
  }
  return s;
}

// The blended colour with constant colour c, nothing clamped.
inline glm::vec4 blend_with(const BlendState& b, glm::vec4 s, glm::vec4 d, glm::vec4 c) noexcept {
  const glm::vec4 rgb = blend_equation(b.rgb, s, blend_factor(b.src_rgb, s, d, c), d,
                                       blend_factor(b.dst_rgb, s, d, c));
  const glm::vec4 alpha = blend_equation(b.alpha, s, blend_factor(b.src_alpha, s, d, c), d,
                                         blend_factor(b.dst_alpha, s, d, c));
  return {rgb.r, rgb.g, rgb.b, alpha.a};
}

// The blended colour for a float colour buffer: nothing is clamped.
inline glm::vec4 blend_unclamped(const BlendState& b, glm::vec4 s, glm::vec4 d) noexcept {
  return blend_with(b, s, d, b.constant);
}

// The blended colour for a fixed-point colour buffer: the source colour and the constant are
// clamped to [0, 1] first, as GL does for such buffers, and so is the result.
inline glm::vec4 blend(const BlendState& b, glm::vec4 s, glm::vec4 d) noexcept {
  return glm::clamp(blend_with(b, glm::clamp(s, 0.0f, 1.0f), d, glm::clamp(b.constant, 0.0f, 1.0f)),
                    0.0f, 1.0f);
}

}  // namespace facet::pipeline
