// Facet's form of a compiled shader: one function of scalar instructions, what the front end
// (lower.cpp) makes of glslang's checked tree and what the interpreter (and the JIT) run on lanes.
//
// Scalarised: every value is one 32-bit scalar per lane (a vec4 is four values, a mat4 sixteen,
// column by column). Values are SSA: each instruction defines its results once, and a value is
// used only where its definition is in force (after it, in the same construct or one inside it).
// What lives across statements — GLSL's variables, inputs, outputs and uniforms — lives in slots,
// read by kLoad and written by kStore; a store writes the active lanes alone. That is the form
// before LLVM's mem2reg, chosen because divergent control flow on lanes is a mask, not a branch:
// control flow is structured (kIf … kElse … kEndIf, kLoop … kEndLoop), and the executor keeps
// which lanes are active, as SwiftShader and llvmpipe do.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace facet::glsl {

// What a 32-bit scalar holds. Booleans are 0 or 1.
enum class Scalar : std::uint8_t { kFloat, kInt, kUint, kBool };

// Where a slot lives: per-lane variables, the stage's inputs and outputs (per lane), and the
// uniforms (one value for all lanes).
enum class Storage : std::uint8_t { kLocal, kInput, kOutput, kUniform };

using Value = std::uint32_t;

enum class Op : std::uint16_t {
  // kConstant: result = bits (the 32 bits of the constant, as its type has them).
  kConstant,
  // Memory. kLoad: result = storage[slot]. kStore: storage[slot] = a, in the active lanes.
  // The indexed forms add value b (an int) to the slot, clamped to [slot, slot + extent), so that
  // an index out of range reads and writes inside the variable: kLoadIndexed reads
  // storage[slot + clamp(a)], kStoreIndexed writes b to storage[slot + clamp(a)].
  kLoad,
  kStore,
  kLoadIndexed,
  kStoreIndexed,
  // Arithmetic, kFAdd to kBitcast (kept together: scalar_ops.hpp dispatches on the range).
  // Float arithmetic, IEEE single precision, lane by lane: no contraction, no reassociation.
  kFAdd,
  kFSub,
  kFMul,
  kFDiv,
  kFNeg,
  kFAbs,
  kFSign,
  kFMin,
  kFMax,
  kFFloor,
  kFCeil,
  kFTrunc,
  kFRound,      // half away from zero (GLSL lets round() choose)
  kFRoundEven,  // half to even
  kFFract,      // a − floor(a)
  kFMod,        // a − b·floor(a/b), GLSL's mod
  kFFma,        // a·b + c rounded once (GLSL's fma)
  kFSqrt,
  kFInverseSqrt,
  kFSin,
  kFCos,
  kFTan,
  kFAsin,
  kFAcos,
  kFAtan,
  kFAtan2,  // atan(y = a, x = b)
  kFSinh,
  kFCosh,
  kFTanh,
  kFAsinh,
  kFAcosh,
  kFAtanh,
  kFPow,
  kFExp,
  kFLog,
  kFExp2,
  kFLog2,
  kFIsNan,  // bool results
  kFIsInf,
  // Integer arithmetic on 32-bit two's complement (signed and unsigned share add, sub, mul).
  kIAdd,
  kISub,
  kIMul,
  kIDiv,  // signed; a division by 0 gives 0, INT_MIN / −1 gives INT_MIN (GLSL leaves both open)
  kIMod,  // signed remainder, with the same cases defined
  kUDiv,
  kUMod,
  kINeg,
  kIAbs,
  kISign,
  kIMin,
  kIMax,
  kUMin,
  kUMax,
  kShl,  // shift counts taken modulo 32
  kShrS,
  kShrU,
  kAnd,  // bitwise, and on booleans the logical operators
  kOr,
  kXor,
  kNot,   // bitwise complement
  kBNot,  // boolean not: 1 − a
  // Comparisons, with bool results.
  kFEq,
  kFNe,  // unordered: true when either is NaN
  kFLt,
  kFLe,
  kFGt,
  kFGe,
  kIEq,  // also for uint and bool
  kINe,
  kILt,
  kILe,
  kIGt,
  kIGe,
  kULt,
  kULe,
  kUGt,
  kUGe,
  // result = a ? b : c, lane by lane.
  kSelect,
  // Conversions: float from int or uint, int or uint from float (toward zero; out of range
  // saturates, NaN gives 0), and kBitcast, which keeps the bits and changes the type alone.
  kIToF,
  kUToF,
  kFToI,
  kFToU,
  kBitcast,
  // dFdx and dFdy of a across the lanes' 2×2 quads, as coarse derivatives: the difference along
  // the quad's even row, and down its even column (LaneData says how the lanes hold quads); 0
  // where they hold none (vertex shaders).
  kDerivX,
  kDerivY,
  // A texture lookup, Function::lookups[slot], from the texture unit in value a: four results,
  // result … result + 3 (red, green, blue, alpha).
  kSample,
  // Structured control flow (no results). kIf a: the lanes where a holds go on; kElse: the
  // others; kEndIf: both again. kLoop … kEndLoop repeats while some lane is active; kBreak and
  // kContinue end the active lanes' iteration (kContinue until kContinueTarget, where a loop's
  // increment starts). kFunction … kEndFunction brackets an inlined call, which kReturn leaves.
  // kDiscard ends the active lanes for good.
  kIf,
  kElse,
  kEndIf,
  kLoop,
  kContinueTarget,
  kEndLoop,
  kBreak,
  kContinue,
  kFunction,
  kReturn,
  kEndFunction,
  kDiscard,
};

// The sampler types, as texture units bind them.
enum class SamplerKind : std::uint8_t {
  kNone,
  k1D,
  k2D,
  k3D,
  kCube,
  k1DShadow,
  k2DShadow,
  kCubeShadow,
  k1DArray,
  k2DArray,
  k1DArrayShadow,
  k2DArrayShadow,
  k2DRect,
  k2DRectShadow,
  kBuffer,
};

// What a kSample reads: the coordinates (already divided by q for a projective lookup), the
// shadow reference, and either the coordinates' derivatives with a bias (the implicit level of
// detail: texture, textureProj) or the level itself (textureLod).
struct Lookup {
  SamplerKind sampler = SamplerKind::k2D;
  bool explicit_lod = false;
  bool shadow = false;
  int coordinates = 2;  // 1 to 3
  std::array<Value, 3> coords{}, ddx{}, ddy{};
  Value reference = 0;  // shadow lookups
  Value lod = 0;        // the level (explicit_lod) or the bias
};

struct Instruction {
  Op op = Op::kConstant;
  Scalar type = Scalar::kFloat;  // of the result (or, for stores, of what is stored)
  Storage storage = Storage::kLocal;
  Value result = 0;  // the value it defines, where it defines one
  Value a = 0, b = 0, c = 0;
  std::uint32_t slot = 0;    // memory operations; kConstant's bits
  std::uint32_t extent = 0;  // the indexed operations: how many slots the index ranges over
};

// Whether an instruction defines a value.
bool defines_value(Op op) noexcept;
// Whether removing it (when its value is unused) would change what the shader does.
bool has_effect(Op op) noexcept;
// How many of a, b, c it reads.
int operand_count(Op op) noexcept;
const char* op_name(Op op) noexcept;

// The instructions of a shader's main function, with everything it calls inlined, and how many
// slots of each storage it uses.
struct Function {
  std::vector<Instruction> code;
  std::vector<Lookup> lookups;  // kSample's
  Value values = 0;             // values are 0 … values − 1
  std::uint32_t slots[4] = {};  // by Storage

  std::uint32_t& slot_count(Storage s) noexcept { return slots[static_cast<int>(s)]; }
  std::uint32_t slot_count(Storage s) const noexcept { return slots[static_cast<int>(s)]; }
};

// Calls fn(Value&) for each value instruction `in` of f reads (a kSample's lookup's too).
template <typename Fn>
void for_each_operand(Function& f, Instruction& in, Fn&& fn) {
  const int n = operand_count(in.op);
  if (n > 0) fn(in.a);
  if (n > 1) fn(in.b);
  if (n > 2) fn(in.c);
  if (in.op == Op::kSample) {
    Lookup& l = f.lookups[in.slot];
    for (int k = 0; k < l.coordinates; ++k) {
      fn(l.coords[static_cast<std::size_t>(k)]);
      if (!l.explicit_lod) {
        fn(l.ddx[static_cast<std::size_t>(k)]);
        fn(l.ddy[static_cast<std::size_t>(k)]);
      }
    }
    if (l.shadow) fn(l.reference);
    fn(l.lod);
  }
}

// How many values an instruction defines: 4 for kSample, 1 for the others that define one.
inline int result_count(Op op) noexcept {
  return op == Op::kSample ? 4 : defines_value(op) ? 1 : 0;
}

// The function as text, one instruction a line (FACET_GLSL_DUMP=1 prints it).
std::string to_string(const Function& f);

}  // namespace facet::glsl
