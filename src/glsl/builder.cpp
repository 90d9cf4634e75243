// The front end's instruction builder, which folds constants as instructions are emitted.
#include "builder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "scalar_ops.hpp"

namespace facet::glsl {

Value Builder::define(Instruction in) {
  in.result = f_.values++;
  f_.code.push_back(in);
  constants_.emplace_back();
  types_.push_back(in.type);
  return in.result;
}

Value Builder::constant(Scalar type, std::uint32_t bits) {
  const auto [it, added] = shared_.try_emplace({type, bits}, 0);
  if (!added) return it->second;
  Instruction in;
  in.op = Op::kConstant;
  in.type = type;
  in.slot = bits;
  it->second = define(in);
  constants_[it->second] = bits;
  return it->second;
}

Value Builder::power(Value x, int n) {
  Value result = 0, square = x;
  bool any = false;
  for (; n > 0; n >>= 1) {
    if ((n & 1) != 0) {
      result = any ? op(Op::kFMul, Scalar::kFloat, result, square) : square;
      any = true;
    }
    if (n > 1) square = op(Op::kFMul, Scalar::kFloat, square, square);
  }
  return result;
}

Value Builder::op(Op op, Scalar type, Value a, Value b, Value c) {
  if (op == Op::kFPow) {
    if (const auto e = constant_bits(b)) {
      const float y = std::bit_cast<float>(*e);
      if (y >= 1 && y <= kMaxPower && y == std::floor(y)) return power(a, static_cast<int>(y));
    }
  }
  const int n = operand_count(op);
  const auto ca = n > 0 ? constant_bits(a) : std::optional<std::uint32_t>(0);
  const auto cb = n > 1 ? constant_bits(b) : std::optional<std::uint32_t>(0);
  const auto cc = n > 2 ? constant_bits(c) : std::optional<std::uint32_t>(0);
  if (op == Op::kSelect && ca) return *ca != 0 ? b : c;
  if (ca && cb && cc) {
    std::uint32_t folded = 0;
    if (with_arithmetic(op, [&](auto o) { folded = evaluate<decltype(o)::value>(*ca, *cb, *cc); }))
      return constant(type, folded);
  }
  Instruction in;
  in.op = op;
  in.type = type;
  in.a = a;
  in.b = b;
  in.c = c;
  return define(in);
}

Value Builder::load(Storage storage, std::uint32_t slot, Scalar type) {
  Instruction in;
  in.op = Op::kLoad;
  in.type = type;
  in.storage = storage;
  in.slot = slot;
  return define(in);
}

void Builder::store(Storage storage, std::uint32_t slot, Scalar type, Value v) {
  Instruction in;
  in.op = Op::kStore;
  in.type = type;
  in.storage = storage;
  in.slot = slot;
  in.a = v;
  f_.code.push_back(in);
}

Value Builder::load_indexed(Storage storage, std::uint32_t slot, std::uint32_t extent, Value offset,
                            Scalar type) {
  if (const auto k = constant_bits(offset)) {
    const auto i = static_cast<std::int32_t>(*k);
    const auto clamped = static_cast<std::uint32_t>(
        std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(extent) - 1));
    return load(storage, slot + clamped, type);
  }
  Instruction in;
  in.op = Op::kLoadIndexed;
  in.type = type;
  in.storage = storage;
  in.slot = slot;
  in.extent = extent;
  in.a = offset;
  return define(in);
}

void Builder::store_indexed(Storage storage, std::uint32_t slot, std::uint32_t extent, Value offset,
                            Scalar type, Value v) {
  if (const auto k = constant_bits(offset)) {
    const auto i = static_cast<std::int32_t>(*k);
    const auto clamped = static_cast<std::uint32_t>(
        std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(extent) - 1));
    return store(storage, slot + clamped, type, v);
  }
  Instruction in;
  in.op = Op::kStoreIndexed;
  in.type = type;
  in.storage = storage;
  in.slot = slot;
  in.extent = extent;
  in.a = offset;
  in.b = v;
  f_.code.push_back(in);
}

Value Builder::sample(const Lookup& lookup, Value unit) {
  Instruction in;
  in.op = Op::kSample;
  in.a = unit;
  in.slot = static_cast<std::uint32_t>(f_.lookups.size());
  f_.lookups.push_back(lookup);
  in.result = f_.values;
  for (int k = 0; k < 4; ++k) {
    ++f_.values;
    constants_.emplace_back();
    types_.push_back(Scalar::kFloat);
  }
  f_.code.push_back(in);
  return in.result;
}

void Builder::control(Op op, Value condition) {
  Instruction in;
  in.op = op;
  in.a = condition;
  f_.code.push_back(in);
}

std::uint32_t Builder::allocate(Storage storage, std::uint32_t count) {
  std::uint32_t& n = f_.slot_count(storage);
  const std::uint32_t first = n;
  n += count;
  return first;
}

Function Builder::finish() {
  Function out = std::move(f_);
  *this = Builder();
  return out;
}

}  // namespace facet::glsl
