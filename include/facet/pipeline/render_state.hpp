// The fixed state of the pipeline a draw call runs under: viewport and depth range, scissor,
// face culling, depth test and blending, write masks. Names and defaults follow OpenGL.
#pragma once

#include <array>
#include <optional>

#include <glm/vec4.hpp>

namespace facet::pipeline {

enum class CompareFunc {
  kNever,
  kLess,
  kEqual,
  kLessEqual,
  kGreater,
  kNotEqual,
  kGreaterEqual,
  kAlways
};
enum class CullMode { kNone, kFront, kBack, kFrontAndBack };
enum class FrontFace { kCounterClockwise, kClockwise };
// Which vertex of a primitive gives flat-shaded varyings (GL's default is the last).
enum class ProvokingVertex { kFirst, kLast };

enum class BlendFactor {
  kZero,
  kOne,
  kSrcColor,
  kOneMinusSrcColor,
  kDstColor,
  kOneMinusDstColor,
  kSrcAlpha,
  kOneMinusSrcAlpha,
  kDstAlpha,
  kOneMinusDstAlpha,
  kConstantColor,
  kOneMinusConstantColor,
  kConstantAlpha,
  kOneMinusConstantAlpha,
  kSrcAlphaSaturate,
};
enum class BlendEquation { kAdd, kSubtract, kReverseSubtract, kMin, kMax };

struct BlendState {
  bool enabled = false;
  BlendFactor src_rgb = BlendFactor::kOne, dst_rgb = BlendFactor::kZero;
  BlendFactor src_alpha = BlendFactor::kOne, dst_alpha = BlendFactor::kZero;
  BlendEquation rgb = BlendEquation::kAdd, alpha = BlendEquation::kAdd;
  glm::vec4 constant{0, 0, 0, 0};
};

// The window rectangle that normalized device coordinates map to, and the depth range.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
  float near = 0, far = 1;
};

struct ScissorRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct RenderState {
  Viewport viewport;  // a zero size means the whole framebuffer
  std::optional<ScissorRect> scissor;
  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;
  ProvokingVertex provoking_vertex = ProvokingVertex::kLast;
  bool depth_test = false;
  bool depth_write = true;
  CompareFunc depth_func = CompareFunc::kLess;
  BlendState blend;
  std::array<bool, 4> color_mask{true, true, true, true};
};

}  // namespace facet::pipeline
