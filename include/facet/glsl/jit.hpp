// A shader's function compiled to machine code through LLVM's ORC JIT: the IR's instructions on
// vectors of 4, 8 or 16 lanes (LLVM legalises them to the machine's SSE, AVX2 or AVX-512
// registers), divergent control flow as the interpreter's masks, with branches around what no
// lane runs. It computes what the interpreter computes, bit for bit: the same IEEE operations
// in the same order, no contraction; the elementary functions (sin, exp2, pow …) as the same
// sequence of operations (elementary.hpp) in vector instructions, and texture lookups through
// the same calls (Textures).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <string>

#include "facet/glsl/interpreter.hpp"
#include "facet/glsl/ir.hpp"

namespace facet::glsl {

class JitCode {
 public:
  // The widths there are: 4, 8 and 16 lanes, as bits 1 << 0, 1 << 1 and 1 << 2 of a set.
  static constexpr int kWidths[] = {4, 8, 16};
  static constexpr unsigned kAllWidths = 0b111;

  // Compiles f for the widths of the set `widths`; null where LLVM cannot (no target for this
  // machine), with the reason in *error. The function must outlive the code (its texture
  // lookups are read at run time).
  static std::unique_ptr<JitCode> compile(const Function& f, std::string* error,
                                          unsigned widths = kAllWidths);

  ~JitCode();
  JitCode(const JitCode&) = delete;
  JitCode& operator=(const JitCode&) = delete;

  // The index in kWidths of the narrowest width that holds the mask's lanes (and, with quads,
  // exactly 2 · quad_row lanes), −1 where none does.
  // (Inline, as run_width: a fragment shader's lanes ask for every chunk of pixels.)
  static int width_for(unsigned mask, const LaneData& data) {
    int lanes = std::bit_width(mask & ((1u << kMaxLanes) - 1));
    if (data.quad_row > 0) lanes = lanes > 2 * data.quad_row ? lanes : 2 * data.quad_row;
    for (std::size_t k = 0; k < std::size(kWidths); ++k) {
      const int w = kWidths[k];
      if (lanes > w) continue;
      if (data.quad_row > 0 && 2 * data.quad_row != w) return -1;
      return static_cast<int>(k);
    }
    return -1;
  }

  // Interpreter::run's contract, on the narrowest compiled width that holds the mask's lanes
  // (and, with quads, exactly 2 · quad_row lanes). False where no compiled width fits, and
  // nothing ran.
  bool run(unsigned mask, const LaneData& data, unsigned* kept) const;
  // The same on width kWidths[k], which must hold the lanes (width_for's or wider); false where
  // it is not compiled or takes other quads.
  bool run_width(std::size_t k, unsigned mask, const LaneData& data, unsigned* kept) const {
    constexpr unsigned kAll = (1u << kMaxLanes) - 1;
    if (entries_[k] == nullptr || (data.quad_row > 0 && 2 * data.quad_row != kWidths[k]))
      return false;
    const std::uint32_t quads = data.quad_row == 0 ? 0 : data.even_row_first ? 1 : 2;
    *kept = entries_[k](mask & kAll, data.inputs, data.outputs, data.uniforms, &data,
                        f_->lookups.data(), quads) |
            (mask & ~kAll);
    return true;
  }

  // How long compiling took, in milliseconds (the IR made, optimised and turned into code).
  double compile_ms() const noexcept { return compile_ms_; }

  struct Module;

 private:
  // quads: 0 where the lanes hold no quads, 1 where the first row is the quads' even row, 2
  // where it is the odd.
  JitCode() = default;

  using Entry = unsigned (*)(unsigned mask, const std::uint32_t* inputs, std::uint32_t* outputs,
                             const std::uint32_t* uniforms, const LaneData* data,
                             const Lookup* lookups, std::uint32_t quads);

  const Function* f_ = nullptr;
  std::unique_ptr<Module> module_;  // what the JIT holds for this code, released with it
  Entry entries_[3] = {};           // by width, null where not compiled
  double compile_ms_ = 0;
};

// Whether shaders are compiled by the JIT: yes unless FACET_GLSL_JIT=0 (the interpreter runs
// them then).
bool jit_enabled();

}  // namespace facet::glsl
