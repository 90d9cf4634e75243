// Sample positions of multisampling, as offsets from the pixel centre in 1/256 pixel (the setup's
// fixed point): Direct3D's standard 4× and 8× patterns (rotated grids, so that near-horizontal
// and near-vertical edges get distinct coverage steps), in GL's window coordinates (y up) as
// they are, as llvmpipe places them in a framebuffer object.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace facet::pipeline {

struct SampleOffset {
  std::int64_t dx, dy;
};

inline std::span<const SampleOffset> sample_pattern(int samples) noexcept {
  static constexpr std::array<SampleOffset, 1> kOne = {{{0, 0}}};
  static constexpr std::array<SampleOffset, 4> kFour = {
      {{-32, -96}, {96, -32}, {-96, 32}, {32, 96}}};
  static constexpr std::array<SampleOffset, 8> kEight = {
      {{16, -48}, {-16, 48}, {80, 16}, {-48, -80}, {-80, 80}, {-112, -16}, {48, 112}, {112, -112}}};
  if (samples == 4) return kFour;
  if (samples == 8) return kEight;
  return kOne;
}

// Where a primitive's coverage is tested in a pixel of `samples` samples: the pattern, or with
// multisampling off (GL_MULTISAMPLE disabled on a multisampled framebuffer) every sample at the
// pixel centre, so that a primitive covers all of a pixel's samples or none, as single-sampled
// rasterization would, and writes them all.
inline std::span<const SampleOffset> sample_positions(int samples, bool multisample) noexcept {
  static constexpr std::array<SampleOffset, 8> kCentre{};
  if (multisample || samples <= 1) return sample_pattern(samples);
  return std::span<const SampleOffset>(kCentre).first(sample_pattern(samples).size());
}

}  // namespace facet::pipeline
