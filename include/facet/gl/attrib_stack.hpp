// The entries of the attribute stacks (glPushAttrib, glPushClientAttrib; attrib_stack.cpp):
// the groups a push saved, each a copy of the context's struct for it, and the enables of every
// group for GL_ENABLE_BIT.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>

#include "facet/geom/evaluators.hpp"
#include "facet/gl/attribute_groups.hpp"
#include "facet/gl/texture_objects.hpp"
#include "facet/gl/vertex_arrays.hpp"

namespace facet::gl {

// The enables of every group (GL_ENABLE_BIT).
struct Enables {
  bool alpha_test, blend, color_logic_op, dither, cull_face, depth_test, stencil_test, scissor_test,
      line_smooth, line_stipple, point_smooth, polygon_smooth, polygon_stipple, offset_fill,
      offset_line, offset_point, lighting, color_material, normalize, rescale_normal, fog,
      color_sum;
  std::array<bool, kMaxLights> lights;
  std::array<bool, kMaxClipPlanes> clip_planes;
  // The evaluators' enables and auto-normal (with GL_EVAL_BIT's grids, unused here).
  geom::Evaluators::Settings eval;
  // Per texture unit: the targets' enables and s, t, r, q's generation.
  std::array<std::array<bool, 4>, kMaxTextureUnits> textures;
  std::array<std::array<bool, 4>, kMaxTextureUnits> texture_gen;
  // The imaging subset's: colour tables, filters, histogram, minmax.
  std::array<bool, kTableStages> color_tables;
  std::array<bool, kFilterKinds> filters;
  bool histogram, minmax;
};

// GL_TEXTURE_BIT: the units' state and the parameters of every object bound to them.
struct SavedTextures {
  TextureGroup group;
  struct Bound {
    std::shared_ptr<TextureObject> object;
    TextureParameters parameters;
  };
  std::vector<Bound> bound;
};

// One glPushAttrib: the mask and the groups it names (the others are left empty).
struct SavedAttribs {
  GLbitfield mask;
  std::optional<CurrentGroup> current;
  std::optional<PointGroup> point;
  std::optional<LineGroup> line;
  std::optional<PolygonGroup> polygon;
  std::optional<PolygonStippleGroup> polygon_stipple;
  std::optional<LightingGroup> lighting;
  std::optional<DepthGroup> depth;
  std::optional<StencilGroup> stencil;
  std::optional<ViewportGroup> viewport;
  std::optional<TransformGroup> transform;
  std::optional<ColorBufferGroup> color_buffer;
  std::optional<ScissorGroup> scissor;
  std::optional<AccumGroup> accum;
  std::optional<MultisampleGroup> multisample;
  std::optional<HintGroup> hints;
  std::optional<FogGroup> fog;
  std::optional<ListGroup> list;
  std::optional<GLenum> read_buffer;  // GL_PIXEL_MODE_BIT, with the pixel transfer state
  std::optional<PixelTransferGroup> pixel_transfer;
  std::optional<Enables> enables;
  std::optional<SavedTextures> textures;
  std::optional<geom::Evaluators::Settings> eval;  // GL_EVAL_BIT
};

struct SavedClientAttribs {
  GLbitfield mask;
  std::optional<PixelStoreModes> pack, unpack;
  std::optional<ClientArrays> arrays;
};

// A context's two stacks.
struct AttribStacks {
  std::vector<SavedAttribs> server;
  std::vector<SavedClientAttribs> client;
};

}  // namespace facet::gl
