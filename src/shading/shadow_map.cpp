// The depth pass from the light and the shadow test.
#include "facet/shading/shadow_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"

namespace facet::shading {

namespace {

struct CasterVertex {
  glm::vec3 position;
};

glm::vec3 any_perpendicular(glm::vec3 d) noexcept {
  return std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

}  // namespace

void light_camera(const Light& light, const geom::Bounds3& box, glm::mat4& view,
                  glm::mat4& projection) {
  const glm::vec3 center = 0.5f * (box.min + box.max);
  const float radius = std::max(0.5f * glm::length(box.max - box.min), 1e-3f);
  if (light.directional()) {
    const glm::vec3 towards = glm::normalize(glm::vec3(light.position));
    const glm::vec3 eye = center + 2 * radius * towards;
    view = glm::lookAt(eye, center, any_perpendicular(towards));
    projection = glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    return;
  }
  const glm::vec3 eye = glm::vec3(light.position) / light.position.w;
  const float distance = glm::length(center - eye);
  if (distance <= radius)
    throw Error(ErrorKind::kInvalidArgument,
                "shadow map: the point light lies inside the scene's bounds");
  const glm::vec3 forward = (center - eye) / distance;
  view = glm::lookAt(eye, center, any_perpendicular(forward));
  float half_angle = std::asin(radius / distance);
  if (light.spot()) half_angle = std::min(half_angle, glm::radians(light.spot_cutoff));
  const float near = std::max(distance - radius, 1e-3f * distance);
  projection = glm::perspective(2 * half_angle, 1.0f, near, distance + radius);
}

ShadowMap render_shadow_map(std::span<const ShadowCaster> casters, const glm::mat4& view,
                            const glm::mat4& projection, int size, ShadowFilter filter, float bias,
                            int threads) {
  if (size < 16 || size > 8192)
    throw_invalid_argument("shadow map size", size, "must be in [16, 8192]");
  if (!(bias >= 0 && bias <= 1)) throw_invalid_argument("shadow bias", bias, "must be in [0, 1]");
  pipeline::Framebuffer fb(size, size, pipeline::FramebufferFormat{.colors = {}});
  fb.clear_depth(1);
  pipeline::Renderer renderer(threads);
  renderer.state().depth_test = true;
  // Slope-scaled bias (glPolygonOffset(2, 0)): a surface the light grazes changes depth fast
  // across a texel, more than the constant bias covers; pushing its stored depths back by two
  // texels' change keeps it from shadowing itself in stripes (shadow acne).
  renderer.state().polygon_offset = {.factor = 2, .units = 0, .fill = true};
  std::vector<CasterVertex> vertices;
  for (const ShadowCaster& c : casters) {
    c.mesh->validate();
    const glm::mat4 mvp = projection * view * c.model;
    vertices.clear();
    for (const glm::vec3& p : c.mesh->positions) vertices.push_back({p});
    pipeline::DrawCall<CasterVertex> call;
    call.vertices = vertices;
    call.indices = c.mesh->indices;
    renderer.draw(
        fb, call,
        [&mvp](const CasterVertex& v) {
          pipeline::ShadedVertex<0> out;
          out.position = mvp * glm::vec4(v.position, 1);
          return out;
        },
        [](const pipeline::Fragment<0>&, glm::vec4&) { return true; });
  }
  ShadowMap map;
  std::vector<float> texels(static_cast<std::size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float d = fb.depth().at(x, y);
      std::fill_n(&texels[(static_cast<std::size_t>(y) * size + x) * 4], 4, d);
    }
  map.depth.set_image(0, size, size, 1, std::span<const float>(texels));
  pipeline::Sampler& s = map.sampler;
  s.min_filter = s.mag_filter = filter == ShadowFilter::kNearest ? pipeline::TextureFilter::kNearest
                                                                 : pipeline::TextureFilter::kLinear;
  s.wrap_s = s.wrap_t = pipeline::TextureWrap::kClampToBorder;
  s.border_color = glm::vec4(1);  // beyond the map: the far plane, so lit
  s.compare = pipeline::CompareFunc::kLessEqual;
  map.view = view;
  map.projection = projection;
  const glm::mat4 to_unit =
      glm::translate(glm::mat4(1), glm::vec3(0.5f)) * glm::scale(glm::mat4(1), glm::vec3(0.5f));
  map.world_to_map = to_unit * projection * view;
  map.bias = bias;
  return map;
}

float shadow_visibility(const ShadowMap& map, glm::vec3 world) noexcept {
  const glm::vec4 p = map.world_to_map * glm::vec4(world, 1);
  if (!(p.w > 0)) return 1;
  const glm::vec3 q = glm::vec3(p) / p.w;
  // Nearer the light than its near plane: in front of every caster. Beyond its far plane:
  // behind every caster, so compared as if on that plane.
  if (q.z < 0) return 1;
  return pipeline::texture_lod(map.depth, map.sampler, {q.x, q.y, std::min(q.z, 1.0f) - map.bias},
                               0)
      .r;
}

}  // namespace facet::shading
