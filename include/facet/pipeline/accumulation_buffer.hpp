// The accumulation buffer (GL 1.x glAccum): a high-precision colour buffer beside the
// framebuffer that whole frames are added into with weights, for the multi-pass effects the
// texts build on it — jittered whole-scene antialiasing, motion blur, depth of field, image
// filtering by convolution and compositing.
//
//   ACCUM  A ← A + value·C        LOAD  A ← value·C
//   ADD    A ← A + value          MULT  A ← A·value
//   RETURN C ← value·A            (through the colour mask, clamped by the colour format)
//
// C is attachment 0 of the framebuffer as floats in [0, 1] (its samples' average when
// multisampled). Every operation is confined to the scissor rectangle when there is one, as
// GL's are. Values are kept in double precision, so a thousand passes lose nothing visible —
// or, given a number of bits, as a GL implementation with that many keeps them: signed
// normalized, each term truncated to a multiple of 1/(2^(bits−1) − 1) (Mesa's 16 bits).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/render_state.hpp"

namespace facet::pipeline {

enum class AccumOp : std::uint8_t { kAccum, kLoad, kAdd, kMult, kReturn };

class AccumulationBuffer {
 public:
  // Throws kInvalidArgument for a size outside the image limits. `bits`: 0 for doubles, else
  // the precision of a fixed-point buffer (2–32).
  AccumulationBuffer(int width, int height, int bits = 0);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }

  // glClear(GL_ACCUM_BUFFER_BIT) with glClearAccum's colour, inside the scissor rectangle.
  void clear(glm::dvec4 color, const std::optional<ScissorRect>& scissor = std::nullopt);

  // glAccum(op, value) against attachment 0 of `fb`, which must have the buffer's size (throws
  // kInvalidArgument otherwise, and for RETURN into a multisampled float attachment). RETURN
  // honours state.color_mask and writes every sample; every op honours state.scissor.
  void apply(AccumOp op, float value, Framebuffer& fb, const RenderState& state = {});

  // ACCUM of the framebuffer shifted by (dx, dy) pixels: A(x, y) += value·C(x − dx, y − dy),
  // with C clamped to its edge pixels outside the framebuffer (as a texture clamps). The texts'
  // convolution: one such pass per kernel tap, weighted by the tap.
  void accumulate_shifted(const Framebuffer& fb, int dx, int dy, float value);

  const glm::dvec4& at(int x, int y) const noexcept {
    return values_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(x)];
  }

 private:
  // A value as the buffer keeps it (truncated to its fixed point when it has one).
  glm::dvec4 kept(const glm::dvec4& v) const noexcept;

  int width_, height_;
  double scale_ = 0;  // 2^(bits − 1) − 1, or 0 for doubles
  std::vector<glm::dvec4> values_;
};

}  // namespace facet::pipeline
