// The simplest fragment shader: the fragment's colour is its interpolated varyings 0–2 (and 3
// for alpha, else opaque), a colour computed per vertex and interpolated (Gouraud) or taken from
// the provoking vertex (flat). It shades lanes too (shader.hpp), so the rasterizer fills with it
// in SIMD lanes from edge test to colour store.
#pragma once

#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/shader.hpp"

namespace facet::pipeline {

template <int N>
struct VaryingColorShader {
  static_assert(N >= 3, "the colour takes varyings 0–2");
  static constexpr bool kCheapLanes = true;  // shader.hpp: its lanes are their varyings

  bool operator()(const Fragment<N>& f, glm::vec4& color) const noexcept {
    const auto& v = f.varyings;
    if constexpr (N >= 4)
      color = {v[0], v[1], v[2], v[3]};
    else
      color = {v[0], v[1], v[2], 1};
    return true;
  }
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const FragmentLanes<N, V>& f,
                                     ColorLanes<V>& color) const noexcept {
    const auto& v = f.varyings;
    color.r = v[0];
    color.g = v[1];
    color.b = v[2];
    if constexpr (N >= 4)
      color.a = v[3];
    else
      color.a = V{} + 1.0f;
  }
};

}  // namespace facet::pipeline

// Compiled in src/pipeline/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(3, facet::pipeline::VaryingColorShader<3>);
FACET_EXTERN_FRAGMENT_STAGE(4, facet::pipeline::VaryingColorShader<4>);
