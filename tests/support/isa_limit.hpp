// Lowers simd::isa_limit() for a scope — a test comparing the lane forms — and puts back what
// it was however the scope ends (a failed ASSERT returns early).
#pragma once

#include "facet/core/lanes.hpp"

namespace facet::testing {

class ScopedIsaLimit {
 public:
  explicit ScopedIsaLimit(simd::Isa isa) noexcept : saved_(simd::isa_limit()) {
    simd::isa_limit() = isa;
  }
  ~ScopedIsaLimit() { simd::isa_limit() = saved_; }
  ScopedIsaLimit(const ScopedIsaLimit&) = delete;
  ScopedIsaLimit& operator=(const ScopedIsaLimit&) = delete;

 private:
  simd::Isa saved_;
};

}  // namespace facet::testing
