// Builds a Function instruction by instruction for the front end: constants shared by value, and
// arithmetic on constants folded as it is emitted (with the interpreter's own arithmetic,
// scalar_ops.hpp). passes.hpp cleans up after it.
#pragma once

#include <bit>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "facet/glsl/ir.hpp"

namespace facet::glsl {

class Builder {
 public:
  Value constant(Scalar type, std::uint32_t bits);
  Value constant(float x) { return constant(Scalar::kFloat, std::bit_cast<std::uint32_t>(x)); }
  Value constant(std::int32_t x) { return constant(Scalar::kInt, std::bit_cast<std::uint32_t>(x)); }
  Value constant(bool x) { return constant(Scalar::kBool, x ? 1u : 0u); }

  // An arithmetic instruction (of one, two or three operands), folded where they are constants.
  // pow(x, n) for a constant whole n from 1 to kMaxPower is x multiplied by itself, by squaring
  // (x⁵ = (x²)² · x): within (n − 1)/2 ulp, inside what GLSL's pow allows (exp2(n · log2 x)'s
  // error, and Facet's own 3 + 2·|n log2 x| + 3·n ulp), and a specular highlight's
  // pow(…, 32.0) five multiplications instead of two polynomials. (Undefined for x < 0, it
  // gives the product there.)
  static constexpr int kMaxPower = 64;
  Value op(Op op, Scalar type, Value a, Value b = 0, Value c = 0);

  // x to the power n ≥ 1, by squaring.
  Value power(Value x, int n);

  Value load(Storage storage, std::uint32_t slot, Scalar type);
  void store(Storage storage, std::uint32_t slot, Scalar type, Value v);
  Value load_indexed(Storage storage, std::uint32_t slot, std::uint32_t extent, Value offset,
                     Scalar type);
  void store_indexed(Storage storage, std::uint32_t slot, std::uint32_t extent, Value offset,
                     Scalar type, Value v);

  // A texture lookup from the unit in value `unit`: its four results are the value returned
  // and the three after it.
  Value sample(const Lookup& lookup, Value unit);

  // A control-flow instruction (kIf takes its condition).
  void control(Op op, Value condition = 0);

  // A new slot run of `count` slots in `storage`.
  std::uint32_t allocate(Storage storage, std::uint32_t count);

  std::optional<std::uint32_t> constant_bits(Value v) const noexcept {
    return v < constants_.size() ? constants_[v] : std::nullopt;
  }
  Scalar type_of(Value v) const noexcept { return types_[v]; }

  // The function built; the builder is left empty.
  Function finish();

 private:
  Value define(Instruction in);

  Function f_;
  std::vector<std::optional<std::uint32_t>> constants_;  // by value
  std::vector<Scalar> types_;                            // by value
  std::map<std::pair<Scalar, std::uint32_t>, Value> shared_;
};

}  // namespace facet::glsl
