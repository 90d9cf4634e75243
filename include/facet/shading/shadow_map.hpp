// Shadow mapping: the scene's depth seen from the light (a depth pass into a depth texture),
// then each lit point's position in the light's view compared with the depth stored there — in
// shadow when something nearer the light covers it. The comparison is the texture's own
// (pipeline::Sampler::compare, LEQUAL): NEAREST gives hard edges, LINEAR weighs the four
// nearest comparisons (percentage-closer filtering).
//
//   light camera (fitted around the casters) → depth pass → depth texture
//   point p → light clip space → [0, 1]³ → compare (z − bias) with the texel → visibility
#pragma once

#include <memory>
#include <span>

#include <glm/mat4x4.hpp>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/renderer.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/shading/light.hpp"

namespace facet::shading {

enum class ShadowFilter { kNearest, kPercentageCloser };

struct ShadowCaster {
  const geom::Mesh* mesh;
  glm::mat4 model{1};
};

struct ShadowMap {
  pipeline::Texture depth{pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba32f};
  pipeline::Sampler sampler;  // LEQUAL comparison, clamped to a lit border
  glm::mat4 view{1}, projection{1};
  glm::mat4 world_to_map{1};  // world → [0, 1]³: bias · projection · view
  float bias = 0.002f;        // subtracted from a point's depth (window units) before comparing
};

// A light's camera looking at a box from outside it: a directional light's orthographic view
// along its direction, fitted to the box; a point or spot light's perspective view from its
// position towards the box's centre, its field of view enclosing the box (a spot's cone when
// narrower). The light in world coordinates. Throws kInvalidArgument for a point light inside
// the box (one frustum cannot see all around it).
void light_camera(const Light& light, const geom::Bounds3& box, glm::mat4& view,
                  glm::mat4& projection);

// The depth pass: every caster's triangles drawn from the light into a size × size depth
// texture (both faces, so that closed and open meshes cast alike). Throws kInvalidArgument for a
// size outside [16, 8192] or a bias outside [0, 1].
ShadowMap render_shadow_map(std::span<const ShadowCaster> casters, const glm::mat4& view,
                            const glm::mat4& projection, int size, ShadowFilter filter,
                            float bias = 0.002f, int threads = 0);

// 1 where world point p is lit by the map's light, 0 where it is in shadow, between with
// percentage-closer filtering. Points beside the light's view or nearer the light than its near
// plane are lit; points beyond its far plane are tested as if on it (behind every caster), so
// receivers need not lie inside the view the casters were fitted to.
float shadow_visibility(const ShadowMap& map, glm::vec3 world) noexcept;

}  // namespace facet::shading
