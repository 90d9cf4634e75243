// The 16 logical operations GL applies between an incoming colour s and the stored one d, bit by
// bit on the buffer's 8-bit values (in place of blending when enabled).
#pragma once

#include <cstdint>

#include "facet/pipeline/render_state.hpp"

namespace facet::pipeline {

inline std::uint8_t logic_op(LogicOp op, std::uint8_t s, std::uint8_t d) noexcept {
  unsigned r = 0;
  switch (op) {
    case LogicOp::kClear:
      r = 0;
      break;
    case LogicOp::kAnd:
      r = s & d;
      break;
    case LogicOp::kAndReverse:
      r = s & ~d;
      break;
    case LogicOp::kCopy:
      r = s;
      break;
    case LogicOp::kAndInverted:
      r = ~s & d;
      break;
    case LogicOp::kNoop:
      r = d;
      break;
    case LogicOp::kXor:
      r = s ^ d;
      break;
    case LogicOp::kOr:
      r = s | d;
      break;
    case LogicOp::kNor:
      r = ~(s | d);
      break;
    case LogicOp::kEquiv:
      r = ~(s ^ d);
      break;
    case LogicOp::kInvert:
      r = ~d;
      break;
    case LogicOp::kOrReverse:
      r = s | ~d;
      break;
    case LogicOp::kCopyInverted:
      r = ~s;
      break;
    case LogicOp::kOrInverted:
      r = ~s | d;
      break;
    case LogicOp::kNand:
      r = ~(s & d);
      break;
    case LogicOp::kSet:
      r = 0xFF;
      break;
  }
  return static_cast<std::uint8_t>(r & 0xFFu);
}

}  // namespace facet::pipeline
