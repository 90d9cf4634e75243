// glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev (GL 1.5 §6.1.2): one table, from
// a name to its values with their kind, and the spec's conversions from each kind to each type
// asked for: to boolean, zero is false; an integer from a floating-point value is the nearest
// one, and from a colour (or depth range, normal) the linear map of [−1, 1] onto the integers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/matrix.hpp>

#include "entry.hpp"
#include "enums.hpp"
#include "extensions.hpp"

namespace facet::gl {

namespace {

enum class Kind : std::uint8_t { kBool, kInt, kFloat, kNormalized };

struct Value {
  Kind kind;
  double value;
};

class Values {
 public:
  void flag(bool b) { values_.push_back({Kind::kBool, b ? 1.0 : 0.0}); }
  void integer(double i) { values_.push_back({Kind::kInt, i}); }
  void real(double f) { values_.push_back({Kind::kFloat, f}); }
  void normalized(double f) { values_.push_back({Kind::kNormalized, f}); }
  void color(const glm::vec4& c) {
    for (int i = 0; i < 4; ++i) normalized(c[i]);
  }
  void matrix(const glm::mat4& m) {
    for (int i = 0; i < 16; ++i) real(m[i / 4][i % 4]);
  }
  const std::vector<Value>& values() const { return values_; }

 private:
  std::vector<Value> values_;
};

// The values of `pname`; false when Facet's GL has no such state.
bool state(Context& c, GLenum pname, Values& out) {
  if (pname >= GL_CLIP_PLANE0 && pname < GL_CLIP_PLANE0 + kMaxClipPlanes) {
    out.flag(c.transform.clip_enabled[pname - GL_CLIP_PLANE0]);
    return true;
  }
  if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + kMaxLights) {
    out.flag(c.lighting.lights[pname - GL_LIGHT0].enabled);
    return true;
  }
  // The imaging subset's scales and biases after the convolution and the colour matrix.
  {
    const ImagingModes& m = c.pixel_transfer.imaging;
    if (pname >= GL_POST_CONVOLUTION_RED_SCALE && pname <= GL_POST_CONVOLUTION_ALPHA_BIAS) {
      const GLenum k = pname - GL_POST_CONVOLUTION_RED_SCALE;
      out.real(
          (k < 4 ? m.post_convolution_scale : m.post_convolution_bias)[static_cast<int>(k % 4)]);
      return true;
    }
    if (pname >= GL_POST_COLOR_MATRIX_RED_SCALE && pname <= GL_POST_COLOR_MATRIX_ALPHA_BIAS) {
      const GLenum k = pname - GL_POST_COLOR_MATRIX_RED_SCALE;
      out.real(
          (k < 4 ? m.post_color_matrix_scale : m.post_color_matrix_bias)[static_cast<int>(k % 4)]);
      return true;
    }
  }
  // The evaluators' map enables, GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4 and the GL_MAP2_ ones.
  if (const auto map = map_target_enum(pname)) {
    out.flag(map->two_d ? c.evaluators.enabled2(map->target) : c.evaluators.enabled1(map->target));
    return true;
  }
  const auto& cb = c.color_buffer;
  const bool fb = c.has_surface();
  switch (pname) {
    // current values
    case GL_CURRENT_COLOR:
      out.color(c.current.color);
      return true;
    case GL_CURRENT_SECONDARY_COLOR:
      out.color(c.current.secondary_color);
      return true;
    case GL_CURRENT_NORMAL:
      for (int i = 0; i < 3; ++i) out.normalized(c.current.normal[i]);
      return true;
    case GL_CURRENT_TEXTURE_COORDS:
      for (int i = 0; i < 4; ++i) out.real(c.current.tex_coords[c.texture.active - GL_TEXTURE0][i]);
      return true;
    case GL_CURRENT_FOG_COORD:
      out.real(c.current.fog_coord);
      return true;
    case GL_EDGE_FLAG:
      out.flag(c.current.edge_flag);
      return true;
    // transformation
    case GL_MATRIX_MODE:
      out.integer(c.transform.matrix_mode);
      return true;
    case GL_MODELVIEW_MATRIX:
      out.matrix(c.stack(GL_MODELVIEW).top());
      return true;
    case GL_PROJECTION_MATRIX:
      out.matrix(c.stack(GL_PROJECTION).top());
      return true;
    case GL_TEXTURE_MATRIX:
      out.matrix(c.stack(GL_TEXTURE).top());
      return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX:
      out.matrix(glm::transpose(c.stack(GL_MODELVIEW).top()));
      return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX:
      out.matrix(glm::transpose(c.stack(GL_PROJECTION).top()));
      return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX:
      out.matrix(glm::transpose(c.stack(GL_TEXTURE).top()));
      return true;
    case GL_MODELVIEW_STACK_DEPTH:
      out.integer(c.stack(GL_MODELVIEW).depth());
      return true;
    case GL_PROJECTION_STACK_DEPTH:
      out.integer(c.stack(GL_PROJECTION).depth());
      return true;
    case GL_TEXTURE_STACK_DEPTH:
      out.integer(c.stack(GL_TEXTURE).depth());
      return true;
    case GL_NORMALIZE:
      out.flag(c.transform.normalize);
      return true;
    case GL_RESCALE_NORMAL:
      out.flag(c.transform.rescale_normal);
      return true;
    case GL_VIEWPORT:
      out.integer(c.viewport.x), out.integer(c.viewport.y);
      out.integer(c.viewport.width), out.integer(c.viewport.height);
      return true;
    case GL_DEPTH_RANGE:
      out.normalized(c.viewport.near), out.normalized(c.viewport.far);
      return true;
    case GL_ACTIVE_TEXTURE:
      out.integer(c.texture.active);
      return true;
    // texturing, of the active unit
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP:
      out.flag(c.texture.active_unit().enabled[static_cast<std::size_t>(*target_index(pname))]);
      return true;
    case GL_TEXTURE_BINDING_1D:
      out.integer(c.texture.active_unit().bound[0]);
      return true;
    case GL_TEXTURE_BINDING_2D:
      out.integer(c.texture.active_unit().bound[1]);
      return true;
    case GL_TEXTURE_BINDING_3D:
      out.integer(c.texture.active_unit().bound[2]);
      return true;
    case GL_TEXTURE_BINDING_CUBE_MAP:
      out.integer(c.texture.active_unit().bound[3]);
      return true;
    case GL_TEXTURE_GEN_S:
    case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R:
    case GL_TEXTURE_GEN_Q:
      out.flag(c.texture.active_unit().gen[pname - GL_TEXTURE_GEN_S].enabled);
      return true;
    case GL_COLOR_SUM:
      out.flag(c.fog.color_sum);
      return true;
    // colour-index state (kept in an RGBA context)
    case GL_CURRENT_INDEX:
      out.real(c.current.index);
      return true;
    case GL_INDEX_CLEAR_VALUE:
      out.real(c.color_buffer.clear_index);
      return true;
    case GL_INDEX_WRITEMASK:
      out.integer(c.color_buffer.index_mask);
      return true;
    case GL_INDEX_ARRAY:
      out.flag(c.arrays.index.enabled);
      return true;
    // point parameters and multisampling
    case GL_POINT_SIZE_MIN:
      out.real(c.point.size_min);
      return true;
    case GL_POINT_SIZE_MAX:
      out.real(c.point.size_max);
      return true;
    case GL_POINT_FADE_THRESHOLD_SIZE:
      out.real(c.point.fade_threshold);
      return true;
    case GL_POINT_DISTANCE_ATTENUATION:
      for (int i = 0; i < 3; ++i) out.real(c.point.distance_attenuation[i]);
      return true;
    case GL_MULTISAMPLE:
      out.flag(c.multisample.multisample);
      return true;
    case GL_PRIMITIVE_RESTART:
      out.flag(c.primitive_restart);
      return true;
    case GL_POINT_SPRITE:
      out.flag(c.point.sprite);
      return true;
    case GL_VERTEX_PROGRAM_POINT_SIZE:
      out.flag(c.point.program_size);
      return true;
    case GL_VERTEX_PROGRAM_TWO_SIDE:
      out.flag(c.program_two_side);
      return true;
    case GL_POINT_SPRITE_COORD_ORIGIN:
      out.integer(static_cast<GLint>(c.point.sprite_origin));
      return true;
    case GL_PRIMITIVE_RESTART_INDEX:
      out.integer(static_cast<GLint>(c.primitive_restart_index));
      return true;
    case GL_SAMPLE_ALPHA_TO_COVERAGE:
      out.flag(c.multisample.sample_alpha_to_coverage);
      return true;
    case GL_SAMPLE_ALPHA_TO_ONE:
      out.flag(c.multisample.sample_alpha_to_one);
      return true;
    case GL_SAMPLE_COVERAGE:
      out.flag(c.multisample.sample_coverage);
      return true;
    case GL_SAMPLE_COVERAGE_VALUE:
      out.real(c.multisample.coverage_value);
      return true;
    case GL_SAMPLE_COVERAGE_INVERT:
      out.flag(c.multisample.coverage_invert);
      return true;
    case GL_SAMPLE_BUFFERS:
      out.integer(c.draw_bits().samples > 1 ? 1 : 0);
      return true;
    case GL_SAMPLES:
      out.integer(c.draw_bits().samples > 1 ? c.draw_bits().samples : 0);
      return true;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS:
      out.integer(0);  // no specific compressed formats; GL_COMPRESSED_TEXTURE_FORMATS is empty
      return true;
    case GL_COMPRESSED_TEXTURE_FORMATS:
      return true;
    case GL_TEXTURE_COMPRESSION_HINT:
      out.integer(GL_DONT_CARE);
      return true;
    // evaluators
    case GL_AUTO_NORMAL:
      out.flag(c.evaluators.auto_normal());
      return true;
    case GL_MAP1_GRID_DOMAIN:
      out.real(c.evaluators.grid().u1);
      out.real(c.evaluators.grid().u2);
      return true;
    case GL_MAP1_GRID_SEGMENTS:
      out.integer(c.evaluators.grid().n1);
      return true;
    case GL_MAP2_GRID_DOMAIN:
      out.real(c.evaluators.grid().grid2_u1);
      out.real(c.evaluators.grid().grid2_u2);
      out.real(c.evaluators.grid().v1);
      out.real(c.evaluators.grid().v2);
      return true;
    case GL_MAP2_GRID_SEGMENTS:
      out.integer(c.evaluators.grid().nu);
      out.integer(c.evaluators.grid().nv);
      return true;
    case GL_ACCUM_CLEAR_VALUE:
      out.color(c.accum.clear);
      return true;
    // selection
    case GL_RENDER_MODE:
      out.integer(c.render_mode);
      return true;
    case GL_NAME_STACK_DEPTH:
      out.integer(static_cast<double>(c.selection.depth()));
      return true;
    case GL_FEEDBACK_BUFFER_SIZE:
      out.integer(static_cast<double>(c.feedback_buffer.buffer_size()));
      return true;
    case GL_FEEDBACK_BUFFER_TYPE:
      out.integer(c.feedback_buffer.type());
      return true;
    case GL_SELECTION_BUFFER_SIZE:
      out.integer(static_cast<double>(c.selection.buffer_size()));
      return true;
    // the raster position
    case GL_CURRENT_RASTER_POSITION:
      for (int i = 0; i < 4; ++i) out.real(c.current.raster.window[i]);
      return true;
    case GL_CURRENT_RASTER_POSITION_VALID:
      out.flag(c.current.raster.valid);
      return true;
    case GL_CURRENT_RASTER_COLOR:
      out.color(c.current.raster.color);
      return true;
    case GL_CURRENT_RASTER_SECONDARY_COLOR:
      out.color(c.current.raster.secondary_color);
      return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      for (int i = 0; i < 4; ++i)
        out.real(c.current.raster
                     .tex_coords[static_cast<std::size_t>(c.texture.active - GL_TEXTURE0)][i]);
      return true;
    case GL_CURRENT_RASTER_DISTANCE:
      out.real(c.current.raster.distance);
      return true;
    // pixel transfer
    case GL_ZOOM_X:
      out.real(c.pixel_transfer.zoom_x);
      return true;
    case GL_ZOOM_Y:
      out.real(c.pixel_transfer.zoom_y);
      return true;
    case GL_MAP_COLOR:
      out.flag(c.pixel_transfer.map_color);
      return true;
    case GL_MAP_STENCIL:
      out.flag(c.pixel_transfer.map_stencil);
      return true;
    case GL_INDEX_SHIFT:
      out.integer(c.pixel_transfer.index_shift);
      return true;
    case GL_INDEX_OFFSET:
      out.integer(c.pixel_transfer.index_offset);
      return true;
    case GL_RED_SCALE:
    case GL_GREEN_SCALE:
    case GL_BLUE_SCALE:
    case GL_ALPHA_SCALE:
      out.real(c.pixel_transfer.scale[pname == GL_RED_SCALE     ? 0
                                      : pname == GL_GREEN_SCALE ? 1
                                      : pname == GL_BLUE_SCALE  ? 2
                                                                : 3]);
      return true;
    case GL_RED_BIAS:
    case GL_GREEN_BIAS:
    case GL_BLUE_BIAS:
    case GL_ALPHA_BIAS:
      out.real(c.pixel_transfer.bias[pname == GL_RED_BIAS     ? 0
                                     : pname == GL_GREEN_BIAS ? 1
                                     : pname == GL_BLUE_BIAS  ? 2
                                                              : 3]);
      return true;
    case GL_DEPTH_SCALE:
      out.real(c.pixel_transfer.depth_scale);
      return true;
    // the imaging subset
    case GL_COLOR_MATRIX:
      out.matrix(c.stack(GL_COLOR).top());
      return true;
    case GL_TRANSPOSE_COLOR_MATRIX:
      out.matrix(glm::transpose(c.stack(GL_COLOR).top()));
      return true;
    case GL_COLOR_MATRIX_STACK_DEPTH:
      out.integer(c.stack(GL_COLOR).depth());
      return true;
    case GL_MAX_COLOR_MATRIX_STACK_DEPTH:
      out.integer(kMaxColorMatrixStackDepth);
      return true;
    case GL_COLOR_TABLE:
    case GL_POST_CONVOLUTION_COLOR_TABLE:
    case GL_POST_COLOR_MATRIX_COLOR_TABLE:
      out.flag(c.pixel_transfer.imaging.table_enabled[pname - GL_COLOR_TABLE]);
      return true;
    case GL_CONVOLUTION_1D:
    case GL_CONVOLUTION_2D:
    case GL_SEPARABLE_2D:
      out.flag(c.pixel_transfer.imaging.filter_enabled[pname - GL_CONVOLUTION_1D]);
      return true;
    case GL_HISTOGRAM:
      out.flag(c.pixel_transfer.imaging.histogram);
      return true;
    case GL_MINMAX:
      out.flag(c.pixel_transfer.imaging.minmax);
      return true;
    case GL_DEPTH_BIAS:
      out.real(c.pixel_transfer.depth_bias);
      return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE:
    case GL_PIXEL_MAP_S_TO_S_SIZE:
    case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE:
    case GL_PIXEL_MAP_I_TO_B_SIZE:
    case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE:
    case GL_PIXEL_MAP_G_TO_G_SIZE:
    case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
      out.integer(static_cast<double>(
          c.pixel_transfer.maps[static_cast<std::size_t>(pname - GL_PIXEL_MAP_I_TO_I_SIZE)]
              .size()));
      return true;
    case GL_MAX_TEXTURE_LOD_BIAS:
      out.real(pipeline::kMaxLodBias);
      return true;
    // rasterization
    case GL_POINT_SIZE:
      out.real(c.point.size);
      return true;
    case GL_POINT_SMOOTH:
      out.flag(c.point.smooth);
      return true;
    case GL_LINE_WIDTH:
      out.real(c.line.width);
      return true;
    case GL_LINE_SMOOTH:
      out.flag(c.line.smooth);
      return true;
    case GL_LINE_STIPPLE:
      out.flag(c.line.stipple);
      return true;
    case GL_LINE_STIPPLE_PATTERN:
      out.integer(c.line.stipple_pattern);
      return true;
    case GL_LINE_STIPPLE_REPEAT:
      out.integer(c.line.stipple_factor);
      return true;
    case GL_CULL_FACE:
      out.flag(c.polygon.cull);
      return true;
    case GL_CULL_FACE_MODE:
      out.integer(c.polygon.cull_face);
      return true;
    case GL_FRONT_FACE:
      out.integer(c.polygon.front_face);
      return true;
    case GL_POLYGON_MODE:
      out.integer(c.polygon.front_mode), out.integer(c.polygon.back_mode);
      return true;
    case GL_POLYGON_SMOOTH:
      out.flag(c.polygon.smooth);
      return true;
    case GL_POLYGON_STIPPLE:
      out.flag(c.polygon.stipple);
      return true;
    case GL_POLYGON_OFFSET_FACTOR:
      out.real(c.polygon.offset_factor);
      return true;
    case GL_POLYGON_OFFSET_UNITS:
      out.real(c.polygon.offset_units);
      return true;
    case GL_POLYGON_OFFSET_FILL:
      out.flag(c.polygon.offset_fill);
      return true;
    case GL_POLYGON_OFFSET_LINE:
      out.flag(c.polygon.offset_line);
      return true;
    case GL_POLYGON_OFFSET_POINT:
      out.flag(c.polygon.offset_point);
      return true;
    case GL_SHADE_MODEL:
      out.integer(c.lighting.shade_model);
      return true;
    // vertex arrays and buffers
    case GL_VERTEX_ARRAY:
      out.flag(c.arrays.vertex.enabled);
      return true;
    case GL_VERTEX_ARRAY_SIZE:
      out.integer(c.arrays.vertex.size);
      return true;
    case GL_VERTEX_ARRAY_TYPE:
      out.integer(c.arrays.vertex.type);
      return true;
    case GL_VERTEX_ARRAY_STRIDE:
      out.integer(c.arrays.vertex.stride);
      return true;
    case GL_NORMAL_ARRAY:
      out.flag(c.arrays.normal.enabled);
      return true;
    case GL_NORMAL_ARRAY_TYPE:
      out.integer(c.arrays.normal.type);
      return true;
    case GL_NORMAL_ARRAY_STRIDE:
      out.integer(c.arrays.normal.stride);
      return true;
    case GL_COLOR_ARRAY:
      out.flag(c.arrays.color.enabled);
      return true;
    case GL_COLOR_ARRAY_SIZE:
      out.integer(c.arrays.color.size);
      return true;
    case GL_COLOR_ARRAY_TYPE:
      out.integer(c.arrays.color.type);
      return true;
    case GL_COLOR_ARRAY_STRIDE:
      out.integer(c.arrays.color.stride);
      return true;
    case GL_TEXTURE_COORD_ARRAY:
      out.flag(c.arrays.active_tex_coords().enabled);
      return true;
    case GL_EDGE_FLAG_ARRAY:
      out.flag(c.arrays.edge_flag.enabled);
      return true;
    case GL_CLIENT_ACTIVE_TEXTURE:
      out.integer(c.arrays.client_active_texture);
      return true;
    case GL_ARRAY_BUFFER_BINDING:
      out.integer(c.arrays.array_buffer);
      return true;
    case GL_CURRENT_PROGRAM:
      out.integer(c.current_program);
      return true;
    case GL_VERTEX_ARRAY_BINDING:
      out.integer(c.vertex_array_binding);
      return true;
    case GL_DRAW_FRAMEBUFFER_BINDING:  // also GL_FRAMEBUFFER_BINDING
      out.integer(c.framebuffer_objects.draw_binding);
      return true;
    case GL_READ_FRAMEBUFFER_BINDING:
      out.integer(c.framebuffer_objects.read_binding);
      return true;
    case GL_SAMPLER_BINDING:
      out.integer(c.sampler_bindings[c.texture.active - GL_TEXTURE0]);
      return true;
    case GL_RENDERBUFFER_BINDING:
      out.integer(c.framebuffer_objects.renderbuffer_binding);
      return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
      out.integer(c.arrays.element_array_buffer);
      return true;
    case GL_VERTEX_ARRAY_BUFFER_BINDING:
      out.integer(c.arrays.vertex.buffer_name);
      return true;
    case GL_NORMAL_ARRAY_BUFFER_BINDING:
      out.integer(c.arrays.normal.buffer_name);
      return true;
    case GL_COLOR_ARRAY_BUFFER_BINDING:
      out.integer(c.arrays.color.buffer_name);
      return true;
    // fog
    case GL_FOG:
      out.flag(c.fog.enabled);
      return true;
    case GL_FOG_MODE:
      out.integer(c.fog.mode);
      return true;
    case GL_FOG_DENSITY:
      out.real(c.fog.density);
      return true;
    case GL_FOG_START:
      out.real(c.fog.start);
      return true;
    case GL_FOG_END:
      out.real(c.fog.end);
      return true;
    case GL_FOG_COLOR:
      out.color(c.fog.color);
      return true;
    case GL_FOG_COORD_SRC:
      out.integer(c.fog.coord_src);
      return true;
    // lighting
    case GL_LIGHTING:
      out.flag(c.lighting.lighting);
      return true;
    case GL_LIGHT_MODEL_AMBIENT:
      out.color(c.lighting.model_ambient);
      return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      out.flag(c.lighting.local_viewer);
      return true;
    case GL_LIGHT_MODEL_TWO_SIDE:
      out.flag(c.lighting.two_side);
      return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      out.integer(c.lighting.color_control);
      return true;
    case GL_COLOR_MATERIAL:
      out.flag(c.lighting.color_material);
      return true;
    case GL_COLOR_MATERIAL_FACE:
      out.integer(c.lighting.color_material_face);
      return true;
    case GL_COLOR_MATERIAL_PARAMETER:
      out.integer(c.lighting.color_material_mode);
      return true;
    // fragment operations
    case GL_SCISSOR_TEST:
      out.flag(c.scissor.test);
      return true;
    case GL_SCISSOR_BOX:
      out.integer(c.scissor.x), out.integer(c.scissor.y);
      out.integer(c.scissor.width), out.integer(c.scissor.height);
      return true;
    case GL_ALPHA_TEST:
      out.flag(cb.alpha_test);
      return true;
    case GL_ALPHA_TEST_FUNC:
      out.integer(cb.alpha_func);
      return true;
    case GL_ALPHA_TEST_REF:
      out.normalized(cb.alpha_ref);
      return true;
    case GL_STENCIL_TEST:
      out.flag(c.stencil.test);
      return true;
    case GL_STENCIL_FUNC:
      out.integer(c.stencil.front.func);
      return true;
    // Masks read back with the stencil buffer's 8 bits, as Mesa's do.
    case GL_STENCIL_VALUE_MASK:
      out.integer(c.stencil.front.value_mask & 0xFF);
      return true;
    case GL_STENCIL_REF:
      out.integer(c.stencil.front.ref);
      return true;
    case GL_STENCIL_FAIL:
      out.integer(c.stencil.front.fail);
      return true;
    case GL_STENCIL_PASS_DEPTH_FAIL:
      out.integer(c.stencil.front.depth_fail);
      return true;
    case GL_STENCIL_PASS_DEPTH_PASS:
      out.integer(c.stencil.front.depth_pass);
      return true;
    case GL_STENCIL_WRITEMASK:
      out.integer(c.stencil.front.write_mask & 0xFF);
      return true;
    case GL_STENCIL_BACK_FUNC:
      out.integer(c.stencil.back.func);
      return true;
    case GL_STENCIL_BACK_VALUE_MASK:
      out.integer(c.stencil.back.value_mask & 0xFF);
      return true;
    case GL_STENCIL_BACK_REF:
      out.integer(c.stencil.back.ref);
      return true;
    case GL_STENCIL_BACK_FAIL:
      out.integer(c.stencil.back.fail);
      return true;
    case GL_STENCIL_BACK_PASS_DEPTH_FAIL:
      out.integer(c.stencil.back.depth_fail);
      return true;
    case GL_STENCIL_BACK_PASS_DEPTH_PASS:
      out.integer(c.stencil.back.depth_pass);
      return true;
    case GL_STENCIL_BACK_WRITEMASK:
      out.integer(c.stencil.back.write_mask & 0xFF);
      return true;
    case GL_STENCIL_CLEAR_VALUE:
      out.integer(c.stencil.clear);
      return true;
    case GL_DEPTH_TEST:
      out.flag(c.depth.test);
      return true;
    case GL_DEPTH_FUNC:
      out.integer(c.depth.func);
      return true;
    case GL_DEPTH_WRITEMASK:
      out.flag(c.depth.write_mask);
      return true;
    case GL_DEPTH_CLEAR_VALUE:
      out.normalized(c.depth.clear);
      return true;
    case GL_BLEND:
      out.flag(cb.blend);
      return true;
    case GL_BLEND_SRC:
    case GL_BLEND_SRC_RGB:
      out.integer(cb.blend_src_rgb);
      return true;
    case GL_BLEND_DST:
    case GL_BLEND_DST_RGB:
      out.integer(cb.blend_dst_rgb);
      return true;
    case GL_BLEND_SRC_ALPHA:
      out.integer(cb.blend_src_alpha);
      return true;
    case GL_BLEND_DST_ALPHA:
      out.integer(cb.blend_dst_alpha);
      return true;
    case GL_BLEND_EQUATION_RGB:
      out.integer(cb.blend_equation_rgb);
      return true;
    case GL_BLEND_EQUATION_ALPHA:
      out.integer(cb.blend_equation_alpha);
      return true;
    case GL_BLEND_COLOR:
      out.color(cb.blend_color);
      return true;
    case GL_DITHER:
      out.flag(cb.dither);
      return true;
    case GL_COLOR_LOGIC_OP:
      out.flag(cb.logic_op);
      return true;
    case GL_LOGIC_OP_MODE:
      out.integer(cb.logic_op_mode);
      return true;
    case GL_COLOR_WRITEMASK:
      for (bool m : cb.color_mask) out.flag(m);
      return true;
    case GL_COLOR_CLEAR_VALUE:
      out.color(cb.clear_color);
      return true;
    case GL_DRAW_BUFFER:
    case GL_DRAW_BUFFER0:
      if (const FramebufferObject* fbo = c.framebuffer_objects.draw())
        out.integer(fbo->draw_buffers[0]);
      else
        out.integer(cb.draw_buffer);
      return true;
    case GL_READ_BUFFER:
      if (const FramebufferObject* fbo = c.framebuffer_objects.read())
        out.integer(fbo->read_buffer);
      else
        out.integer(c.read_buffer);
      return true;
    case GL_DRAW_BUFFER1:
    case GL_DRAW_BUFFER2:
    case GL_DRAW_BUFFER3:
    case GL_DRAW_BUFFER4:
    case GL_DRAW_BUFFER5:
    case GL_DRAW_BUFFER6:
    case GL_DRAW_BUFFER7: {
      const FramebufferObject* fbo = c.framebuffer_objects.draw();
      out.integer(fbo != nullptr ? fbo->draw_buffers[pname - GL_DRAW_BUFFER0] : GL_NONE);
      return true;
    }
    // hints, lists, pixel store
    case GL_PERSPECTIVE_CORRECTION_HINT:
      out.integer(c.hints.perspective_correction);
      return true;
    case GL_POINT_SMOOTH_HINT:
      out.integer(c.hints.point_smooth);
      return true;
    case GL_LINE_SMOOTH_HINT:
      out.integer(c.hints.line_smooth);
      return true;
    case GL_POLYGON_SMOOTH_HINT:
      out.integer(c.hints.polygon_smooth);
      return true;
    case GL_FOG_HINT:
      out.integer(c.hints.fog);
      return true;
    case GL_GENERATE_MIPMAP_HINT:
      out.integer(c.hints.generate_mipmap);
      return true;
    case GL_LIST_BASE:
      out.integer(c.list.base);
      return true;
    case GL_LIST_INDEX:
      out.integer(c.lists().compiling_name());
      return true;
    case GL_LIST_MODE:
      out.integer(c.lists().compile_mode());
      return true;
    case GL_PACK_ALIGNMENT:
      out.integer(c.pack.alignment);
      return true;
    case GL_PACK_ROW_LENGTH:
      out.integer(c.pack.row_length);
      return true;
    case GL_PACK_SKIP_ROWS:
      out.integer(c.pack.skip_rows);
      return true;
    case GL_PACK_SKIP_PIXELS:
      out.integer(c.pack.skip_pixels);
      return true;
    case GL_PACK_SWAP_BYTES:
      out.flag(c.pack.swap_bytes);
      return true;
    case GL_PACK_LSB_FIRST:
      out.flag(c.pack.lsb_first);
      return true;
    case GL_UNPACK_ALIGNMENT:
      out.integer(c.unpack.alignment);
      return true;
    case GL_UNPACK_ROW_LENGTH:
      out.integer(c.unpack.row_length);
      return true;
    case GL_UNPACK_IMAGE_HEIGHT:
      out.integer(c.unpack.image_height);
      return true;
    case GL_UNPACK_SKIP_IMAGES:
      out.integer(c.unpack.skip_images);
      return true;
    case GL_PACK_IMAGE_HEIGHT:
      out.integer(c.pack.image_height);
      return true;
    case GL_PACK_SKIP_IMAGES:
      out.integer(c.pack.skip_images);
      return true;
    case GL_UNPACK_SKIP_ROWS:
      out.integer(c.unpack.skip_rows);
      return true;
    case GL_UNPACK_SKIP_PIXELS:
      out.integer(c.unpack.skip_pixels);
      return true;
    case GL_UNPACK_SWAP_BYTES:
      out.flag(c.unpack.swap_bytes);
      return true;
    case GL_UNPACK_LSB_FIRST:
      out.flag(c.unpack.lsb_first);
      return true;
    // the surface's buffers
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS:
      if (const FramebufferObject* fbo = c.framebuffer_objects.draw()) {
        // A framebuffer object's: those of its first draw buffer's image.
        const GLenum b = fbo->draw_buffers[0];
        const auto shape =
            b == GL_NONE ? std::nullopt : fbo->colors[b - GL_COLOR_ATTACHMENT0].shape();
        out.integer(shape ? shape->kind.bits[pname - GL_RED_BITS] : 0);
        return true;
      }
      out.integer(fb && c.surface().color_format(0) == pipeline::ColorFormat::kRgba32F ? 32 : 8);
      return true;
    case GL_DEPTH_BITS:
      out.integer(c.draw_bits().depth);
      return true;
    case GL_STENCIL_BITS:
      out.integer(c.draw_bits().stencil);
      return true;
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
      out.integer(c.config().accum_bits);
      return true;
    case GL_DOUBLEBUFFER:
      out.flag(c.config().double_buffered);
      return true;
    case GL_STEREO:
      out.flag(false);
      return true;
    case GL_RGBA_MODE:
      out.flag(true);
      return true;
    case GL_INDEX_MODE:
      out.flag(false);
      return true;
    case GL_AUX_BUFFERS:
      out.integer(0);
      return true;
    case GL_SUBPIXEL_BITS:
      out.integer(kSubpixelBits);
      return true;
    // limits
    case GL_MAX_LIGHTS:
      out.integer(kMaxLights);
      return true;
    case GL_MAX_VERTEX_ATTRIBS:
      out.integer(kMaxVertexAttribs);
      return true;
    case GL_MAX_VARYING_FLOATS:  // GL_MAX_VARYING_COMPONENTS is the same enum
      out.integer(glsl::kMaxVaryingFloats);
      return true;
    case GL_MAX_COLOR_ATTACHMENTS:
    case GL_MAX_DRAW_BUFFERS:
      out.integer(kMaxColorAttachments);
      return true;
    case GL_NUM_EXTENSIONS:
      out.integer(static_cast<GLint>(extensions().size()));
      return true;
    case GL_MAX_RENDERBUFFER_SIZE:
      out.integer(kMaxRenderbufferSize);
      return true;
    case GL_MAX_SAMPLES:
      out.integer(kMaxFramebufferSamples);
      return true;
    case GL_MAX_CLIP_PLANES:
      out.integer(kMaxClipPlanes);
      return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      out.integer(kMaxModelviewStackDepth);
      return true;
    case GL_MAX_PROJECTION_STACK_DEPTH:
      out.integer(kMaxProjectionStackDepth);
      return true;
    case GL_MAX_TEXTURE_STACK_DEPTH:
      out.integer(kMaxTextureStackDepth);
      return true;
    case GL_MAX_ATTRIB_STACK_DEPTH:
      out.integer(kMaxAttribStackDepth);
      return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
      out.integer(kMaxClientAttribStackDepth);
      return true;
    case GL_MAX_NAME_STACK_DEPTH:
      out.integer(kMaxNameStackDepth);
      return true;
    case GL_MAX_LIST_NESTING:
      out.integer(kMaxListNesting);
      return true;
    case GL_MAX_EVAL_ORDER:
      out.integer(kMaxEvalOrder);
      return true;
    case GL_MAX_TEXTURE_SIZE:
      out.integer(kMaxTextureSize);
      return true;
    case GL_MAX_3D_TEXTURE_SIZE:
      out.integer(kMax3dTextureSize);
      return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE:
      out.integer(kMaxCubeMapTextureSize);
      return true;
    case GL_MAX_TEXTURE_UNITS:
      out.integer(kMaxTextureUnits);
      return true;
    case GL_MAX_PIXEL_MAP_TABLE:
      out.integer(kMaxPixelMapTable);
      return true;
    case GL_MAX_VIEWPORT_DIMS:
      out.integer(kMaxViewportDims), out.integer(kMaxViewportDims);
      return true;
    case GL_POINT_SIZE_RANGE:
      out.real(1), out.real(kMaxPointSize);
      return true;
    case GL_POINT_SIZE_GRANULARITY:
      out.real(0.125);
      return true;
    case GL_LINE_WIDTH_RANGE:
      out.real(1), out.real(kMaxLineWidth);
      return true;
    case GL_LINE_WIDTH_GRANULARITY:
      out.real(0.125);
      return true;
    case GL_ALIASED_POINT_SIZE_RANGE:
      out.real(1), out.real(kMaxPointSize);
      return true;
    case GL_ALIASED_LINE_WIDTH_RANGE:
      out.real(1), out.real(kMaxLineWidth);
      return true;
    default:
      return false;
  }
}

template <typename T>
T convert(const Value& v) {
  if constexpr (std::is_same_v<T, GLboolean>) {
    return v.value != 0 ? GL_TRUE : GL_FALSE;
  } else if constexpr (std::is_same_v<T, GLint>) {
    if (v.kind == Kind::kNormalized) {
      // [−1, 1] onto [−(2³¹ − 1), 2³¹ − 1], truncated, as Mesa maps them (GL 1.5 §6.1.2 leaves
      // the rounding to the implementation).
      return static_cast<GLint>(std::clamp(v.value, -1.0, 1.0) * 2147483647.0);
    }
    // Masks above 2³¹ − 1 keep their bits (a write mask of ~0 reads as −1).
    if (v.kind == Kind::kInt && v.value > 2147483647.0)
      return static_cast<GLint>(static_cast<std::uint32_t>(v.value));
    const double r = std::round(v.value);
    if (r >= 2147483647.0) return std::numeric_limits<GLint>::max();
    if (r <= -2147483648.0) return std::numeric_limits<GLint>::min();
    return static_cast<GLint>(r);
  } else {
    return static_cast<T>(v.value);
  }
}

template <typename T>
void get(const char* name, GLenum pname, T* params) {
  entry::immediate(name, [=](Context& c) {
    Values values;
    if (!state(c, pname, values)) return c.invalid_enum("pname", pname);
    const auto& v = values.values();
    for (std::size_t i = 0; i < v.size(); ++i) params[i] = convert<T>(v[i]);
  });
}

}  // namespace

}  // namespace facet::gl

extern "C" {

void glGetBooleanv(GLenum pname, GLboolean* params) {
  facet::gl::get("glGetBooleanv", pname, params);
}
void glGetIntegerv(GLenum pname, GLint* params) {
  facet::gl::get("glGetIntegerv", pname, params);
}
void glGetFloatv(GLenum pname, GLfloat* params) {
  facet::gl::get("glGetFloatv", pname, params);
}
void glGetDoublev(GLenum pname, GLdouble* params) {
  facet::gl::get("glGetDoublev", pname, params);
}

}  // extern "C"
