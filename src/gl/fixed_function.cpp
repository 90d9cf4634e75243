// The fixed-function pipeline as Facet's pipeline runs it: the GL state turned into
// pipeline::RenderState, the vertex processing of GL 1.5 §2.10–2.14 as a vertex shader, and a
// fragment shader for the texturing and fog state (here: the interpolated primary colour), so
// that a GL draw is one Renderer draw — the same tiled, SIMD, threaded pipeline as every other
// draw in Facet.
#include <algorithm>

#include "enums.hpp"
#include "facet/gl/context.hpp"
#include "facet/pipeline/color_shader.hpp"

namespace facet::gl {

namespace {

// Unlit vertex processing: the position to clip space by the composite of the projection and
// modelview matrices (one product, as Mesa's fixed-function program does), the current colour
// clamped to [0, 1] (GL_CLAMP_VERTEX_COLOR's default) as varyings 0–3.
struct UnlitVertexShader {
  glm::mat4 modelview_projection;

  pipeline::ShadedVertex<4> operator()(const FixedVertex& v) const noexcept {
    pipeline::ShadedVertex<4> out;
    out.position = modelview_projection * v.position;
    const glm::vec4 c = glm::clamp(v.color, 0.0f, 1.0f);
    out.varyings = {c.r, c.g, c.b, c.a};
    return out;
  }
};

pipeline::StencilFace stencil_face(const StencilFaceState& s) {
  pipeline::StencilFace f;
  f.func = *compare_func(s.func);
  f.ref = static_cast<std::uint8_t>(std::clamp(s.ref, 0, 255));
  f.value_mask = static_cast<std::uint8_t>(s.value_mask);
  f.write_mask = static_cast<std::uint8_t>(s.write_mask);
  f.stencil_fail = *stencil_op(s.fail);
  f.depth_fail = *stencil_op(s.depth_fail);
  f.depth_pass = *stencil_op(s.depth_pass);
  return f;
}

pipeline::CullMode cull_mode(GLenum face) {
  switch (face) {
    case GL_FRONT:
      return pipeline::CullMode::kFront;
    case GL_FRONT_AND_BACK:
      return pipeline::CullMode::kFrontAndBack;
    default:
      return pipeline::CullMode::kBack;
  }
}

}  // namespace

pipeline::RenderState Context::render_state() const {
  pipeline::RenderState s;
  s.viewport = {viewport.x,
                viewport.y,
                viewport.width,
                viewport.height,
                static_cast<float>(viewport.near),
                static_cast<float>(viewport.far)};
  // A zero-sized viewport draws nothing in GL; the pipeline reads zero as "the whole
  // framebuffer", so it gets a rectangle outside every framebuffer instead.
  if (viewport.width == 0 || viewport.height == 0) s.viewport = {-2, -2, 1, 1, 0, 1};
  if (scissor.test)
    s.scissor = pipeline::ScissorRect{scissor.x, scissor.y, scissor.width, scissor.height};
  s.cull = polygon.cull ? cull_mode(polygon.cull_face) : pipeline::CullMode::kNone;
  s.front_face = polygon.front_face == GL_CW ? pipeline::FrontFace::kClockwise
                                             : pipeline::FrontFace::kCounterClockwise;
  s.provoking_vertex = pipeline::ProvokingVertex::kLast;
  s.polygon_mode = *polygon_mode(polygon.front_mode);
  s.polygon_offset = {polygon.offset_factor, polygon.offset_units, polygon.offset_fill,
                      polygon.offset_line, polygon.offset_point};
  s.line_width = line.width;
  s.point_size = point.size;
  s.line_smooth = line.smooth;
  s.point_smooth = point.smooth;
  // Without a depth buffer the depth test always passes and nothing is written (GL 1.5 §4.1.5);
  // the same for the stencil test (§4.1.5).
  s.depth_test = depth.test && config_.depth_bits > 0;
  s.depth_write = depth.write_mask;
  s.depth_func = *compare_func(depth.func);
  s.stencil.enabled = stencil.test && config_.stencil_bits > 0;
  s.stencil.front = stencil_face(stencil.front);
  s.stencil.back = stencil_face(stencil.back);
  s.blend.enabled = color_buffer.blend;
  s.blend.src_rgb = *blend_factor(color_buffer.blend_src_rgb);
  s.blend.dst_rgb = *blend_factor(color_buffer.blend_dst_rgb);
  s.blend.src_alpha = *blend_factor(color_buffer.blend_src_alpha);
  s.blend.dst_alpha = *blend_factor(color_buffer.blend_dst_alpha);
  s.blend.rgb = *blend_equation(color_buffer.blend_equation_rgb);
  s.blend.alpha = *blend_equation(color_buffer.blend_equation_alpha);
  s.blend.constant = color_buffer.blend_color;
  if (color_buffer.logic_op) s.logic_op = logic_op(color_buffer.logic_op_mode);
  s.color_mask = color_buffer.color_mask;
  return s;
}

void Context::draw(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                   std::span<const std::uint32_t> indices) {
  if (framebuffer_ == nullptr || vertices.empty()) return;
  pipeline::RenderState state = render_state();
  const UnlitVertexShader vs{projection() * modelview()};
  pipeline::VaryingLayout<4> layout;
  if (lighting.shade_model == GL_FLAT) layout.modes.fill(pipeline::Interpolation::kFlat);
  const pipeline::DrawCall<FixedVertex> call{vertices, indices, primitive};
  const pipeline::VaryingColorShader<4> fs;
  // The pipeline has one polygon mode for both faces; where GL's two differ, the front faces
  // are drawn in the one and the back faces in the other (each pass culling the other faces).
  const bool split = polygon.front_mode != polygon.back_mode && !is_point_primitive(primitive) &&
                     !is_line_primitive(primitive);
  if (!split) {
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, vs, fs, layout);
    return;
  }
  const pipeline::CullMode cull = state.cull;
  if (cull != pipeline::CullMode::kBack && cull != pipeline::CullMode::kFrontAndBack) {
    state.cull = pipeline::CullMode::kBack;
    state.polygon_mode = *polygon_mode(polygon.front_mode);
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, vs, fs, layout);
  }
  if (cull != pipeline::CullMode::kFront && cull != pipeline::CullMode::kFrontAndBack) {
    state.cull = pipeline::CullMode::kFront;
    state.polygon_mode = *polygon_mode(polygon.back_mode);
    renderer_.state() = state;
    renderer_.draw(*framebuffer_, call, vs, fs, layout);
  }
}

void Context::clear(GLbitfield mask) {
  if (framebuffer_ == nullptr) return;
  renderer_.state() = render_state();
  pipeline::ClearValues values;
  if (mask & GL_COLOR_BUFFER_BIT) values.color = glm::clamp(color_buffer.clear_color, 0.0f, 1.0f);
  if ((mask & GL_DEPTH_BUFFER_BIT) && config_.depth_bits > 0)
    values.depth = static_cast<float>(std::clamp(depth.clear, 0.0, 1.0));
  if ((mask & GL_STENCIL_BUFFER_BIT) && config_.stencil_bits > 0)
    values.stencil = static_cast<std::uint8_t>(stencil.clear & 0xFF);
  renderer_.clear(*framebuffer_, values);
}

}  // namespace facet::gl
