// Fixed-function texturing of an interpolated colour with one texture unit: varyings 0–2 are
// the fragment's colour (Gouraud or flat), varyings 3 and 4 its texture coordinates (s, t), and
// the colour is combined with the unit's texel by the unit's function (alpha 1 before it). The
// draw's layout must ask for derivatives (the texel's level of detail comes from them).
//
// It shades lanes too (shader.hpp): 2D textures are sampled in lanes (LaneTextureUnit), with the
// same result per fragment as operator()'s.
#pragma once

#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/texture_environment.hpp"

namespace facet::pipeline {

class TexturedColorShader {
 public:
  // The unit's texture must outlive the shader.
  explicit TexturedColorShader(const TextureUnit& unit) : unit_(unit) {}

  // The lanes read the derivatives of s and t alone.
  static constexpr unsigned kLaneDerivatives = 1u << 3 | 1u << 4;

  bool operator()(const Fragment<5>& f, glm::vec4& color) const noexcept {
    const auto& v = f.varyings;
    color = apply_texture_unit(unit_.unit(), {v[0], v[1], v[2], 1}, {v[3], v[4], 0, 1},
                               {f.ddx[3], f.ddx[4], 0, 0}, {f.ddy[3], f.ddy[4], 0, 0});
    return true;
  }
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const FragmentLanes<5, V>& f,
                                     ColorLanes<V>& color) const noexcept {
    const auto& v = f.varyings;
    const V zero{}, one = zero + 1.0f;
    color =
        unit_.apply<V>({v[0], v[1], v[2], one}, {v[3], v[4], zero, one},
                       {f.ddx[3], f.ddx[4], zero, zero}, {f.ddy[3], f.ddy[4], zero, zero}, f.live);
  }

 private:
  LaneTextureUnit unit_;
};

}  // namespace facet::pipeline

// Compiled in src/pipeline/fragment_stages*.cpp.
FACET_EXTERN_FRAGMENT_STAGE(5, facet::pipeline::TexturedColorShader);
