// glEnable, glDisable and glIsEnabled (GL 1.5 table 6.x's capabilities): each capability is a
// flag in the attribute group it belongs to.
#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "enums.hpp"

namespace facet::gl {

namespace {

// The flag a capability names, or null for one Facet's GL does not have.
bool* capability(Context& c, GLenum cap) {
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
    return &c.transform.clip_enabled[cap - GL_CLIP_PLANE0];
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights)
    return &c.lighting.lights[cap - GL_LIGHT0].enabled;
  switch (cap) {
    case GL_DEPTH_TEST:
      return &c.depth.test;
    case GL_STENCIL_TEST:
      return &c.stencil.test;
    case GL_SCISSOR_TEST:
      return &c.scissor.test;
    case GL_BLEND:
      return &c.color_buffer.blend;
    case GL_ALPHA_TEST:
      return &c.color_buffer.alpha_test;
    case GL_DITHER:
      return &c.color_buffer.dither;
    case GL_COLOR_LOGIC_OP:
      return &c.color_buffer.logic_op;
    case GL_CULL_FACE:
      return &c.polygon.cull;
    case GL_POLYGON_OFFSET_FILL:
      return &c.polygon.offset_fill;
    case GL_POLYGON_OFFSET_LINE:
      return &c.polygon.offset_line;
    case GL_POLYGON_OFFSET_POINT:
      return &c.polygon.offset_point;
    case GL_POLYGON_SMOOTH:
      return &c.polygon.smooth;
    case GL_POLYGON_STIPPLE:
      return &c.polygon.stipple;
    case GL_LINE_SMOOTH:
      return &c.line.smooth;
    case GL_LINE_STIPPLE:
      return &c.line.stipple;
    case GL_POINT_SMOOTH:
      return &c.point.smooth;
    case GL_FOG:
      return &c.fog.enabled;
    case GL_LIGHTING:
      return &c.lighting.lighting;
    case GL_COLOR_MATERIAL:
      return &c.lighting.color_material;
    case GL_NORMALIZE:
      return &c.transform.normalize;
    case GL_RESCALE_NORMAL:
      return &c.transform.rescale_normal;
    case GL_COLOR_SUM:
      return &c.fog.color_sum;
    case GL_MULTISAMPLE:
      return &c.multisample.multisample;
    case GL_PRIMITIVE_RESTART:
      return &c.primitive_restart;
    case GL_POINT_SPRITE:
      return &c.point.sprite;
    case GL_VERTEX_PROGRAM_POINT_SIZE:
      return &c.point.program_size;
    case GL_VERTEX_PROGRAM_TWO_SIDE:
      return &c.program_two_side;
    case GL_SAMPLE_ALPHA_TO_COVERAGE:
      return &c.multisample.sample_alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE:
      return &c.multisample.sample_alpha_to_one;
    case GL_SAMPLE_COVERAGE:
      return &c.multisample.sample_coverage;
    case GL_TEXTURE_1D:
      return &c.texture.active_unit().enabled[0];
    case GL_TEXTURE_2D:
      return &c.texture.active_unit().enabled[1];
    case GL_TEXTURE_3D:
      return &c.texture.active_unit().enabled[2];
    case GL_TEXTURE_CUBE_MAP:
      return &c.texture.active_unit().enabled[3];
    case GL_TEXTURE_GEN_S:
    case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R:
    case GL_TEXTURE_GEN_Q:
      return &c.texture.active_unit().gen[cap - GL_TEXTURE_GEN_S].enabled;
    case GL_COLOR_TABLE:
      return &c.pixel_transfer.imaging.table_enabled[0];
    case GL_POST_CONVOLUTION_COLOR_TABLE:
      return &c.pixel_transfer.imaging.table_enabled[1];
    case GL_POST_COLOR_MATRIX_COLOR_TABLE:
      return &c.pixel_transfer.imaging.table_enabled[2];
    case GL_CONVOLUTION_1D:
      return &c.pixel_transfer.imaging.filter_enabled[0];
    case GL_CONVOLUTION_2D:
      return &c.pixel_transfer.imaging.filter_enabled[1];
    case GL_SEPARABLE_2D:
      return &c.pixel_transfer.imaging.filter_enabled[2];
    case GL_HISTOGRAM:
      return &c.pixel_transfer.imaging.histogram;
    case GL_MINMAX:
      return &c.pixel_transfer.imaging.minmax;
    default:
      return nullptr;
  }
}

// The evaluators' enables (GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL), which live in the
// evaluators: sets it when `value` is given; nullopt for another capability.
std::optional<bool> eval_capability(Context& c, GLenum cap, std::optional<bool> value) {
  if (cap == GL_AUTO_NORMAL) {
    if (value) c.evaluators.set_auto_normal(*value);
    return c.evaluators.auto_normal();
  }
  const auto map = map_target_enum(cap);
  if (!map) return std::nullopt;
  const bool two_d = map->two_d;
  const geom::MapTarget t = map->target;
  if (value) {
    if (two_d)
      c.evaluators.enable2(t, *value);
    else
      c.evaluators.enable1(t, *value);
  }
  return two_d ? c.evaluators.enabled2(t) : c.evaluators.enabled1(t);
}

// The client-state arrays glIsEnabled also reports (glEnableClientState sets them).
bool* client_capability(Context& c, GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY:
      return &c.arrays.vertex.enabled;
    case GL_NORMAL_ARRAY:
      return &c.arrays.normal.enabled;
    case GL_COLOR_ARRAY:
      return &c.arrays.color.enabled;
    case GL_SECONDARY_COLOR_ARRAY:
      return &c.arrays.secondary_color.enabled;
    case GL_FOG_COORD_ARRAY:
      return &c.arrays.fog_coord.enabled;
    case GL_INDEX_ARRAY:
      return &c.arrays.index.enabled;
    case GL_EDGE_FLAG_ARRAY:
      return &c.arrays.edge_flag.enabled;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.arrays.active_tex_coords().enabled;
    default:
      return nullptr;
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glEnable(GLenum cap) {
  entry::command("glEnable", [=](Context& c) {
    if (facet::gl::eval_capability(c, cap, true)) return;
    bool* flag = facet::gl::capability(c, cap);
    if (flag == nullptr) return c.invalid_enum("capability", cap);
    *flag = true;
    if (cap == GL_COLOR_MATERIAL) c.track_color_material();
  });
}

void glDisable(GLenum cap) {
  entry::command("glDisable", [=](Context& c) {
    if (facet::gl::eval_capability(c, cap, false)) return;
    bool* flag = facet::gl::capability(c, cap);
    if (flag == nullptr) return c.invalid_enum("capability", cap);
    *flag = false;
  });
}

GLboolean glIsEnabled(GLenum cap) {
  return entry::query<GLboolean>("glIsEnabled", GL_FALSE, [=](Context& c) -> GLboolean {
    if (const auto on = facet::gl::eval_capability(c, cap, std::nullopt))
      return *on ? GL_TRUE : GL_FALSE;
    bool* flag = facet::gl::capability(c, cap);
    if (flag == nullptr) flag = facet::gl::client_capability(c, cap);
    if (flag == nullptr) {
      c.invalid_enum("capability", cap);
      return GL_FALSE;
    }
    return *flag ? GL_TRUE : GL_FALSE;
  });
}

}  // extern "C"
