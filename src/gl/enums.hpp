// GL's enums as the pipeline's: each returns nothing for a value the GL call does not accept,
// which the entry point reports as GL_INVALID_ENUM.
#pragma once

#include <optional>

#include <GL/gl.h>

#include "facet/geom/evaluators.hpp"
#include "facet/pipeline/primitive_assembly.hpp"
#include "facet/pipeline/render_state.hpp"

namespace facet::gl {

// An evaluator map's target, GL_MAP1_* or GL_MAP2_* (GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4 in
// the enums' order), and whether it is a 2D map's.
struct MapTargetEnum {
  geom::MapTarget target;
  bool two_d;
};
inline std::optional<MapTargetEnum> map_target_enum(GLenum e) {
  static constexpr geom::MapTarget order[9] = {
      geom::MapTarget::kColor4,    geom::MapTarget::kIndex,     geom::MapTarget::kNormal,
      geom::MapTarget::kTexCoord1, geom::MapTarget::kTexCoord2, geom::MapTarget::kTexCoord3,
      geom::MapTarget::kTexCoord4, geom::MapTarget::kVertex3,   geom::MapTarget::kVertex4};
  if (e >= GL_MAP1_COLOR_4 && e <= GL_MAP1_VERTEX_4)
    return MapTargetEnum{order[e - GL_MAP1_COLOR_4], false};
  if (e >= GL_MAP2_COLOR_4 && e <= GL_MAP2_VERTEX_4)
    return MapTargetEnum{order[e - GL_MAP2_COLOR_4], true};
  return std::nullopt;
}

inline std::optional<pipeline::CompareFunc> compare_func(GLenum e) {
  using enum pipeline::CompareFunc;
  switch (e) {
    case GL_NEVER:
      return kNever;
    case GL_LESS:
      return kLess;
    case GL_EQUAL:
      return kEqual;
    case GL_LEQUAL:
      return kLessEqual;
    case GL_GREATER:
      return kGreater;
    case GL_NOTEQUAL:
      return kNotEqual;
    case GL_GEQUAL:
      return kGreaterEqual;
    case GL_ALWAYS:
      return kAlways;
    default:
      return std::nullopt;
  }
}

inline std::optional<pipeline::Primitive> primitive(GLenum e) {
  using enum pipeline::Primitive;
  switch (e) {
    case GL_POINTS:
      return kPoints;
    case GL_LINES:
      return kLines;
    case GL_LINE_STRIP:
      return kLineStrip;
    case GL_LINE_LOOP:
      return kLineLoop;
    case GL_TRIANGLES:
      return kTriangles;
    case GL_TRIANGLE_STRIP:
      return kTriangleStrip;
    case GL_TRIANGLE_FAN:
      return kTriangleFan;
    case GL_QUADS:
      return kQuads;
    case GL_QUAD_STRIP:
      return kQuadStrip;
    case GL_POLYGON:
      return kPolygon;
    default:
      return std::nullopt;
  }
}

// glBlendFunc's factors. GL 1.5 takes GL_SRC_ALPHA_SATURATE as a source factor only; later GLs,
// and Mesa, as a destination factor too, which Facet's blending computes alike.
inline std::optional<pipeline::BlendFactor> blend_factor(GLenum e) {
  using enum pipeline::BlendFactor;
  switch (e) {
    case GL_ZERO:
      return kZero;
    case GL_ONE:
      return kOne;
    case GL_SRC_COLOR:
      return kSrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return kOneMinusSrcColor;
    case GL_DST_COLOR:
      return kDstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return kOneMinusDstColor;
    case GL_SRC_ALPHA:
      return kSrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return kOneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return kDstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return kOneMinusDstAlpha;
    case GL_CONSTANT_COLOR:
      return kConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return kOneMinusConstantColor;
    case GL_CONSTANT_ALPHA:
      return kConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return kOneMinusConstantAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return kSrcAlphaSaturate;
    default:
      return std::nullopt;
  }
}

inline std::optional<pipeline::BlendEquation> blend_equation(GLenum e) {
  using enum pipeline::BlendEquation;
  switch (e) {
    case GL_FUNC_ADD:
      return kAdd;
    case GL_FUNC_SUBTRACT:
      return kSubtract;
    case GL_FUNC_REVERSE_SUBTRACT:
      return kReverseSubtract;
    case GL_MIN:
      return kMin;
    case GL_MAX:
      return kMax;
    default:
      return std::nullopt;
  }
}

inline std::optional<pipeline::StencilOp> stencil_op(GLenum e) {
  using enum pipeline::StencilOp;
  switch (e) {
    case GL_KEEP:
      return kKeep;
    case GL_ZERO:
      return kZero;
    case GL_REPLACE:
      return kReplace;
    case GL_INCR:
      return kIncrement;
    case GL_INCR_WRAP:
      return kIncrementWrap;
    case GL_DECR:
      return kDecrement;
    case GL_DECR_WRAP:
      return kDecrementWrap;
    case GL_INVERT:
      return kInvert;
    default:
      return std::nullopt;
  }
}

inline std::optional<pipeline::LogicOp> logic_op(GLenum e) {
  // GL_CLEAR … GL_SET are 0x1500 … 0x150F in the pipeline's order.
  static_assert(static_cast<int>(pipeline::LogicOp::kSet) == GL_SET - GL_CLEAR);
  static_assert(static_cast<int>(pipeline::LogicOp::kXor) == GL_XOR - GL_CLEAR);
  if (e < GL_CLEAR || e > GL_SET) return std::nullopt;
  return static_cast<pipeline::LogicOp>(e - GL_CLEAR);
}

inline std::optional<pipeline::PolygonMode> polygon_mode(GLenum e) {
  switch (e) {
    case GL_FILL:
      return pipeline::PolygonMode::kFill;
    case GL_LINE:
      return pipeline::PolygonMode::kLine;
    case GL_POINT:
      return pipeline::PolygonMode::kPoint;
    default:
      return std::nullopt;
  }
}

}  // namespace facet::gl
