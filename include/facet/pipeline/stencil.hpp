// The stencil test and its update operations, as in GL: the test compares (ref & mask) with
// (stored & mask); then one of three operations (stencil failed, depth failed, both passed)
// updates the stored value through the write mask. Front and back faces have their own state.
#pragma once

#include <cstdint>

#include "facet/pipeline/blend.hpp"

namespace facet::pipeline {

inline bool stencil_test(const StencilFace& s, std::uint8_t stored) noexcept {
  return compare(s.func, static_cast<float>(s.ref & s.value_mask),
                 static_cast<float>(stored & s.value_mask));
}

inline std::uint8_t stencil_apply(StencilOp op, const StencilFace& s,
                                  std::uint8_t stored) noexcept {
  unsigned v = stored;
  switch (op) {
    case StencilOp::kKeep:
      return stored;
    case StencilOp::kZero:
      v = 0;
      break;
    case StencilOp::kReplace:
      v = s.ref;
      break;
    case StencilOp::kIncrement:
      v = stored == 0xFF ? 0xFF : stored + 1u;
      break;
    case StencilOp::kIncrementWrap:
      v = (stored + 1u) & 0xFFu;
      break;
    case StencilOp::kDecrement:
      v = stored == 0 ? 0 : stored - 1u;
      break;
    case StencilOp::kDecrementWrap:
      v = (stored + 0xFFu) & 0xFFu;
      break;
    case StencilOp::kInvert:
      v = ~stored & 0xFFu;
      break;
  }
  return static_cast<std::uint8_t>((v & s.write_mask) | (stored & ~s.write_mask & 0xFFu));
}

}  // namespace facet::pipeline
