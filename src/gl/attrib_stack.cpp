// The attribute stacks (GL 1.5 §6.1.14): glPushAttrib saves the groups its mask names,
// glPopAttrib puts back those of the entry it removes; glPushClientAttrib and
// glPopClientAttrib the same for the client's pixel-store modes and vertex arrays. Each group
// is one struct of the context (attribute_groups.hpp), so saving is a copy; GL_ENABLE_BIT saves
// the enables of every group, which live in the groups themselves.
#include <optional>
#include <vector>

#include <GL/gl.h>

#include "entry.hpp"
#include "facet/gl/attrib_stack.hpp"

namespace facet::gl {

namespace {

Enables enables_of(const Context& c) {
  Enables e{};
  e.alpha_test = c.color_buffer.alpha_test;
  e.blend = c.color_buffer.blend;
  e.color_logic_op = c.color_buffer.logic_op;
  e.dither = c.color_buffer.dither;
  e.cull_face = c.polygon.cull;
  e.depth_test = c.depth.test;
  e.stencil_test = c.stencil.test;
  e.scissor_test = c.scissor.test;
  e.line_smooth = c.line.smooth;
  e.line_stipple = c.line.stipple;
  e.point_smooth = c.point.smooth;
  e.polygon_smooth = c.polygon.smooth;
  e.polygon_stipple = c.polygon.stipple;
  e.offset_fill = c.polygon.offset_fill;
  e.offset_line = c.polygon.offset_line;
  e.offset_point = c.polygon.offset_point;
  e.lighting = c.lighting.lighting;
  e.color_material = c.lighting.color_material;
  e.normalize = c.transform.normalize;
  e.rescale_normal = c.transform.rescale_normal;
  e.fog = c.fog.enabled;
  e.eval = c.evaluators.settings();
  e.color_sum = c.fog.color_sum;
  e.color_tables = c.pixel_transfer.imaging.table_enabled;
  e.filters = c.pixel_transfer.imaging.filter_enabled;
  e.histogram = c.pixel_transfer.imaging.histogram;
  e.minmax = c.pixel_transfer.imaging.minmax;
  for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
    e.textures[u] = c.texture.units[u].enabled;
    for (std::size_t k = 0; k < 4; ++k) e.texture_gen[u][k] = c.texture.units[u].gen[k].enabled;
  }
  for (int i = 0; i < kMaxLights; ++i) e.lights[i] = c.lighting.lights[i].enabled;
  e.clip_planes = c.transform.clip_enabled;
  return e;
}

void restore_enables(Context& c, const Enables& e) {
  c.color_buffer.alpha_test = e.alpha_test;
  c.color_buffer.blend = e.blend;
  c.color_buffer.logic_op = e.color_logic_op;
  c.color_buffer.dither = e.dither;
  c.polygon.cull = e.cull_face;
  c.depth.test = e.depth_test;
  c.stencil.test = e.stencil_test;
  c.scissor.test = e.scissor_test;
  c.line.smooth = e.line_smooth;
  c.line.stipple = e.line_stipple;
  c.point.smooth = e.point_smooth;
  c.polygon.smooth = e.polygon_smooth;
  c.polygon.stipple = e.polygon_stipple;
  c.polygon.offset_fill = e.offset_fill;
  c.polygon.offset_line = e.offset_line;
  c.polygon.offset_point = e.offset_point;
  c.lighting.lighting = e.lighting;
  c.lighting.color_material = e.color_material;
  c.transform.normalize = e.normalize;
  c.transform.rescale_normal = e.rescale_normal;
  c.fog.enabled = e.fog;
  c.pixel_transfer.imaging.table_enabled = e.color_tables;
  c.pixel_transfer.imaging.filter_enabled = e.filters;
  c.pixel_transfer.imaging.histogram = e.histogram;
  c.pixel_transfer.imaging.minmax = e.minmax;
  {
    // Only the enables: the grids belong to GL_EVAL_BIT.
    geom::Evaluators::Settings now = c.evaluators.settings();
    now.enabled1 = e.eval.enabled1;
    now.enabled2 = e.eval.enabled2;
    now.auto_normal = e.eval.auto_normal;
    c.evaluators.set_settings(now);
  }
  c.fog.color_sum = e.color_sum;
  for (std::size_t u = 0; u < kMaxTextureUnits; ++u) {
    c.texture.units[u].enabled = e.textures[u];
    for (std::size_t k = 0; k < 4; ++k) c.texture.units[u].gen[k].enabled = e.texture_gen[u][k];
  }
  for (int i = 0; i < kMaxLights; ++i) c.lighting.lights[i].enabled = e.lights[i];
  c.transform.clip_enabled = e.clip_planes;
}

// GL_TEXTURE_BIT's save: the units, and the parameters of each object bound to one.
SavedTextures save_textures(const Context& c) {
  SavedTextures s{c.texture, {}};
  for (const TextureUnitState& unit : c.texture.units)
    for (int t = 0; t < kTextureTargets; ++t) {
      const GLuint name = unit.bound[static_cast<std::size_t>(t)];
      std::shared_ptr<TextureObject> object = name == 0 ? nullptr : c.textures.object(name);
      if (object) s.bound.push_back({object, object->parameters});
    }
  return s;
}

// Its restore: bindings to names deleted since revert to the default texture.
void restore_textures(Context& c, const SavedTextures& s) {
  c.texture = s.group;
  for (TextureUnitState& unit : c.texture.units)
    for (int t = 0; t < kTextureTargets; ++t) {
      GLuint& name = unit.bound[static_cast<std::size_t>(t)];
      if (name != 0 && c.textures.find(static_cast<TextureTargetIndex>(t), name) == nullptr)
        name = 0;
    }
  for (const SavedTextures::Bound& b : s.bound) {
    b.object->parameters = b.parameters;
    b.object->changed();
  }
}

AttribStacks& stacks(Context& c) {
  return c.attrib_stacks;
}

template <typename T>
void save_if(GLbitfield mask, GLbitfield bit, std::optional<T>& slot, const T& value) {
  if (mask & bit) slot = value;
}
template <typename T>
void restore_if(const std::optional<T>& slot, T& value) {
  if (slot) value = *slot;
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glPushAttrib(GLbitfield mask) {
  entry::command("glPushAttrib", [=](Context& c) {
    auto& stack = gl::stacks(c).server;
    if (stack.size() >= static_cast<std::size_t>(gl::kMaxAttribStackDepth))
      return c.error(GL_STACK_OVERFLOW, "the attribute stack is full");
    gl::SavedAttribs s{};
    s.mask = mask;
    gl::save_if(mask, GL_CURRENT_BIT, s.current, c.current);
    gl::save_if(mask, GL_POINT_BIT, s.point, c.point);
    gl::save_if(mask, GL_LINE_BIT, s.line, c.line);
    gl::save_if(mask, GL_POLYGON_BIT, s.polygon, c.polygon);
    gl::save_if(mask, GL_POLYGON_STIPPLE_BIT, s.polygon_stipple, c.polygon_stipple);
    gl::save_if(mask, GL_LIGHTING_BIT, s.lighting, c.lighting);
    gl::save_if(mask, GL_DEPTH_BUFFER_BIT, s.depth, c.depth);
    gl::save_if(mask, GL_STENCIL_BUFFER_BIT, s.stencil, c.stencil);
    gl::save_if(mask, GL_VIEWPORT_BIT, s.viewport, c.viewport);
    gl::save_if(mask, GL_TRANSFORM_BIT, s.transform, c.transform);
    gl::save_if(mask, GL_COLOR_BUFFER_BIT, s.color_buffer, c.color_buffer);
    gl::save_if(mask, GL_SCISSOR_BIT, s.scissor, c.scissor);
    gl::save_if(mask, GL_ACCUM_BUFFER_BIT, s.accum, c.accum);
    gl::save_if(mask, GL_MULTISAMPLE_BIT, s.multisample, c.multisample);
    gl::save_if(mask, GL_HINT_BIT, s.hints, c.hints);
    gl::save_if(mask, GL_FOG_BIT, s.fog, c.fog);
    gl::save_if(mask, GL_LIST_BIT, s.list, c.list);
    gl::save_if(mask, GL_PIXEL_MODE_BIT, s.read_buffer, c.read_buffer);
    gl::save_if(mask, GL_PIXEL_MODE_BIT, s.pixel_transfer, c.pixel_transfer);
    if (mask & GL_ENABLE_BIT) s.enables = gl::enables_of(c);
    if (mask & GL_TEXTURE_BIT) s.textures = gl::save_textures(c);
    if (mask & GL_EVAL_BIT) s.eval = c.evaluators.settings();
    stack.push_back(std::move(s));
  });
}

void glPopAttrib() {
  entry::command("glPopAttrib", [](Context& c) {
    auto& stack = gl::stacks(c).server;
    if (stack.empty()) return c.error(GL_STACK_UNDERFLOW, "the attribute stack is empty");
    const gl::SavedAttribs s = std::move(stack.back());
    stack.pop_back();
    gl::restore_if(s.current, c.current);
    gl::restore_if(s.point, c.point);
    gl::restore_if(s.line, c.line);
    gl::restore_if(s.polygon, c.polygon);
    gl::restore_if(s.polygon_stipple, c.polygon_stipple);
    gl::restore_if(s.lighting, c.lighting);
    gl::restore_if(s.depth, c.depth);
    gl::restore_if(s.stencil, c.stencil);
    gl::restore_if(s.viewport, c.viewport);
    gl::restore_if(s.transform, c.transform);
    gl::restore_if(s.color_buffer, c.color_buffer);
    gl::restore_if(s.scissor, c.scissor);
    gl::restore_if(s.accum, c.accum);
    gl::restore_if(s.multisample, c.multisample);
    gl::restore_if(s.hints, c.hints);
    gl::restore_if(s.fog, c.fog);
    gl::restore_if(s.list, c.list);
    gl::restore_if(s.read_buffer, c.read_buffer);
    gl::restore_if(s.pixel_transfer, c.pixel_transfer);
    if (s.textures) gl::restore_textures(c, *s.textures);
    if (s.eval) c.evaluators.set_settings(*s.eval);
    // The enables last: a group restored above brought its own enables back with it, and
    // GL_ENABLE_BIT's, where it was pushed too, are the same values.
    if (s.enables) gl::restore_enables(c, *s.enables);
  });
}

void glPushClientAttrib(GLbitfield mask) {
  entry::immediate("glPushClientAttrib", [=](Context& c) {
    auto& stack = gl::stacks(c).client;
    if (stack.size() >= static_cast<std::size_t>(gl::kMaxClientAttribStackDepth))
      return c.error(GL_STACK_OVERFLOW, "the client attribute stack is full");
    gl::SavedClientAttribs s{};
    s.mask = mask;
    if (mask & GL_CLIENT_PIXEL_STORE_BIT) {
      s.pack = c.pack;
      s.unpack = c.unpack;
    }
    if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) s.arrays = c.arrays;
    stack.push_back(std::move(s));
  });
}

void glPopClientAttrib() {
  entry::immediate("glPopClientAttrib", [](Context& c) {
    auto& stack = gl::stacks(c).client;
    if (stack.empty()) return c.error(GL_STACK_UNDERFLOW, "the client attribute stack is empty");
    const gl::SavedClientAttribs s = std::move(stack.back());
    stack.pop_back();
    gl::restore_if(s.pack, c.pack);
    gl::restore_if(s.unpack, c.unpack);
    gl::restore_if(s.arrays, c.arrays);
  });
}

}  // extern "C"
