// The fixed state of the pipeline a draw call runs under: viewport and depth range, scissor,
// face culling, stencil and depth tests, blending or a logic op, write masks. Names and defaults
// follow OpenGL.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>

#include <glm/vec4.hpp>

#include "facet/clip/homogeneous_clip.hpp"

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

enum class StencilOp {
  kKeep,
  kZero,
  kReplace,
  kIncrement,
  kIncrementWrap,
  kDecrement,
  kDecrementWrap,
  kInvert
};

struct StencilFace {
  CompareFunc func = CompareFunc::kAlways;
  std::uint8_t ref = 0;
  std::uint8_t value_mask = 0xFF;
  std::uint8_t write_mask = 0xFF;
  StencilOp stencil_fail = StencilOp::kKeep;
  StencilOp depth_fail = StencilOp::kKeep;
  StencilOp depth_pass = StencilOp::kKeep;
};

struct StencilState {
  bool enabled = false;
  StencilFace front, back;
};

enum class LogicOp {
  kClear,
  kAnd,
  kAndReverse,
  kCopy,
  kAndInverted,
  kNoop,
  kXor,
  kOr,
  kNor,
  kEquiv,
  kInvert,
  kOrReverse,
  kCopyInverted,
  kOrInverted,
  kNand,
  kSet,
};

enum class PolygonMode { kFill, kLine, kPoint };

// Polygon offset: window depth += factor · max(|∂z/∂x|, |∂z/∂y|) + units · r, r = 2⁻²⁴, for the
// polygon modes it is enabled in.
struct PolygonOffset {
  float factor = 0, units = 0;
  bool fill = false, line = false, point = false;
};

// GL's line stipple (glLineStipple): fragment k of a line (counted from the start of the
// primitive) is drawn when bit ⌊k / factor⌋ mod 16 of the pattern is set.
struct LineStipple {
  bool enabled = false;
  int factor = 1;  // 1–256
  std::uint16_t pattern = 0xFFFF;
};

// Which edges of a triangle own the pixel centres that lie exactly on them, so that triangles
// sharing an edge draw each such pixel once: left and top edges in Facet's y-up window
// coordinates, or left and bottom ones — the top-left rule of a window system whose y runs
// down, which is how Mesa's llvmpipe decides them for GL (the GL layer asks for it).
enum class TieRule : std::uint8_t { kTopLeft, kBottomLeft };

// An occlusion query's count (GL_SAMPLES_PASSED).
using SampleCounter = std::atomic<std::uint64_t>;

struct RenderState {
  Viewport viewport;  // a zero size means the whole framebuffer
  std::optional<ScissorRect> scissor;
  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;
  TieRule ties = TieRule::kTopLeft;
  ProvokingVertex provoking_vertex = ProvokingVertex::kLast;
  PolygonMode polygon_mode = PolygonMode::kFill;  // for front and back faces alike
  PolygonOffset polygon_offset;
  float line_width = 1;  // pixels; wide lines extend in their minor direction
  LineStipple line_stipple;
  float point_size = 1;  // pixels; points are squares centred on the vertex
  // ≥ 0: each point's size is this varying of its vertex instead (GL's distance attenuation,
  // GLSL's gl_PointSize).
  int point_size_varying = -1;
  // Point sprites (GL_POINT_SPRITE, GL 2.0 §3.3): an aliased point keeps its size as it is,
  // the pixels whose centres its square holds drawn, where other aliased points round theirs
  // to whole pixels.
  bool point_sprite = false;
  // Planes beyond the view volume's, in clip coordinates (GL's user clip planes): primitives
  // are clipped to them as to the view volume, points outside one are not drawn.
  clip::UserPlanes clip_planes;
  // Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH): without multisampling, a
  // line is a width × length rectangle and a point a disc of diameter point_size, and each
  // fragment's alpha is multiplied by the fraction of its pixel they cover (blend to see it).
  // With multisampling, lines are always such rectangles and points discs (smooth) or squares,
  // covering the samples inside them.
  bool line_smooth = false;
  bool point_smooth = false;
  // Multisampled rasterization (GL_MULTISAMPLE): off, a multisampled framebuffer's primitives
  // are rasterized as in a single-sampled one — lines by the diamond rule, points as squares,
  // polygons tested at pixel centres — and each fragment written to all its pixel's samples.
  bool multisample = true;
  bool depth_test = false;
  bool depth_write = true;
  CompareFunc depth_func = CompareFunc::kLess;
  StencilState stencil;
  BlendState blend;
  std::optional<LogicOp> logic_op;  // replaces blending when set
  std::array<bool, 4> color_mask{true, true, true, true};
  // While set, every sample that passes the stencil and depth tests and that the shader keeps
  // adds one here. The scalar rasterizers draw everything then (they count; the lanes do not),
  // each thread into a tally of its own that it adds when its tile is done.
  SampleCounter* samples_passed = nullptr;
};

}  // namespace facet::pipeline
