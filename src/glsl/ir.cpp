// The IR's instructions by name and by what they do, and the IR as text.
#include "facet/glsl/ir.hpp"

#include <cstdio>

namespace facet::glsl {

namespace {

// In the order of Op.
constexpr const char* kNames[] = {
    "constant",     "load",     "store",    "load_indexed", "store_indexed", "f_add",
    "f_sub",        "f_mul",    "f_div",    "f_neg",        "f_abs",         "f_sign",
    "f_min",        "f_max",    "f_floor",  "f_ceil",       "f_trunc",       "f_round",
    "f_round_even", "f_fract",  "f_mod",    "f_fma",        "f_sqrt",        "f_inverse_sqrt",
    "f_sin",        "f_cos",    "f_tan",    "f_asin",       "f_acos",        "f_atan",
    "f_atan2",      "f_sinh",   "f_cosh",   "f_tanh",       "f_asinh",       "f_acosh",
    "f_atanh",      "f_pow",    "f_exp",    "f_log",        "f_exp2",        "f_log2",
    "f_is_nan",     "f_is_inf", "i_add",    "i_sub",        "i_mul",         "i_div",
    "i_mod",        "u_div",    "u_mod",    "i_neg",        "i_abs",         "i_sign",
    "i_min",        "i_max",    "u_min",    "u_max",        "shl",           "shr_s",
    "shr_u",        "and",      "or",       "xor",          "not",           "b_not",
    "f_eq",         "f_ne",     "f_lt",     "f_le",         "f_gt",          "f_ge",
    "i_eq",         "i_ne",     "i_lt",     "i_le",         "i_gt",          "i_ge",
    "u_lt",         "u_le",     "u_gt",     "u_ge",         "select",        "i_to_f",
    "u_to_f",       "f_to_i",   "f_to_u",   "bitcast",      "deriv_x",       "deriv_y",
    "sample",       "if",       "else",     "end_if",       "loop",          "continue_target",
    "end_loop",     "break",    "continue", "function",     "return",        "end_function",
    "discard"};
static_assert(std::size(kNames) == static_cast<std::size_t>(Op::kDiscard) + 1);

constexpr const char* kScalarNames[] = {"float", "int", "uint", "bool"};
constexpr const char* kStorageNames[] = {"local", "in", "out", "uniform"};

}  // namespace

const char* op_name(Op op) noexcept {
  return kNames[static_cast<std::size_t>(op)];
}

bool defines_value(Op op) noexcept {
  switch (op) {
    case Op::kStore:
    case Op::kStoreIndexed:
      return false;
    default:
      return op < Op::kIf;
  }
}

bool has_effect(Op op) noexcept {
  return !defines_value(op);
}

int operand_count(Op op) noexcept {
  switch (op) {
    case Op::kConstant:
    case Op::kLoad:
      return 0;
    case Op::kStore:
    case Op::kLoadIndexed:
    case Op::kIf:
    case Op::kFNeg:
    case Op::kFAbs:
    case Op::kFSign:
    case Op::kFFloor:
    case Op::kFCeil:
    case Op::kFTrunc:
    case Op::kFRound:
    case Op::kFRoundEven:
    case Op::kFFract:
    case Op::kFSqrt:
    case Op::kFInverseSqrt:
    case Op::kFSin:
    case Op::kFCos:
    case Op::kFTan:
    case Op::kFAsin:
    case Op::kFAcos:
    case Op::kFAtan:
    case Op::kFSinh:
    case Op::kFCosh:
    case Op::kFTanh:
    case Op::kFAsinh:
    case Op::kFAcosh:
    case Op::kFAtanh:
    case Op::kFExp:
    case Op::kFLog:
    case Op::kFExp2:
    case Op::kFLog2:
    case Op::kFIsNan:
    case Op::kFIsInf:
    case Op::kINeg:
    case Op::kIAbs:
    case Op::kISign:
    case Op::kNot:
    case Op::kBNot:
    case Op::kIToF:
    case Op::kUToF:
    case Op::kFToI:
    case Op::kFToU:
    case Op::kBitcast:
    case Op::kDerivX:
    case Op::kDerivY:
    case Op::kSample:
      return 1;
    case Op::kFFma:
    case Op::kSelect:
      return 3;
    default:
      return op < Op::kIf ? 2 : 0;
  }
}

std::string to_string(const Function& f) {
  std::string s;
  int depth = 1;
  char line[160];
  for (const Instruction& in : f.code) {
    if (in.op == Op::kElse || in.op == Op::kEndIf || in.op == Op::kEndLoop ||
        in.op == Op::kEndFunction || in.op == Op::kContinueTarget)
      --depth;
    s.append(static_cast<std::size_t>(2 * depth), ' ');
    const char* name = op_name(in.op);
    const char* type = kScalarNames[static_cast<int>(in.type)];
    const char* storage = kStorageNames[static_cast<int>(in.storage)];
    switch (in.op) {
      case Op::kConstant:
        std::snprintf(line, sizeof line, "%%%u = %s 0x%08x", in.result, type, in.slot);
        break;
      case Op::kLoad:
        std::snprintf(line, sizeof line, "%%%u = %s %s %s[%u]", in.result, name, type, storage,
                      in.slot);
        break;
      case Op::kStore:
        std::snprintf(line, sizeof line, "%s %s[%u] = %%%u", name, storage, in.slot, in.a);
        break;
      case Op::kLoadIndexed:
        std::snprintf(line, sizeof line, "%%%u = %s %s %s[%u + %%%u of %u]", in.result, name, type,
                      storage, in.slot, in.a, in.extent);
        break;
      case Op::kStoreIndexed:
        std::snprintf(line, sizeof line, "%s %s[%u + %%%u of %u] = %%%u", name, storage, in.slot,
                      in.a, in.extent, in.b);
        break;
      case Op::kIf:
        std::snprintf(line, sizeof line, "if %%%u", in.a);
        break;
      case Op::kSample: {
        const Lookup& l = f.lookups[in.slot];
        std::snprintf(line, sizeof line, "%%%u..%%%u = sample unit %%%u at %%%u %%%u %%%u%s",
                      in.result, in.result + 3, in.a, l.coords[0], l.coords[1], l.coords[2],
                      l.explicit_lod ? " lod" : "");
        break;
      }
      default: {
        const int n = operand_count(in.op);
        if (!defines_value(in.op))
          std::snprintf(line, sizeof line, "%s", name);
        else if (n == 1)
          std::snprintf(line, sizeof line, "%%%u = %s %s %%%u", in.result, name, type, in.a);
        else if (n == 2)
          std::snprintf(line, sizeof line, "%%%u = %s %s %%%u %%%u", in.result, name, type, in.a,
                        in.b);
        else
          std::snprintf(line, sizeof line, "%%%u = %s %s %%%u %%%u %%%u", in.result, name, type,
                        in.a, in.b, in.c);
        break;
      }
    }
    s += line;
    s += '\n';
    if (in.op == Op::kIf || in.op == Op::kElse || in.op == Op::kLoop || in.op == Op::kFunction ||
        in.op == Op::kContinueTarget)
      ++depth;
  }
  return s;
}

}  // namespace facet::glsl
