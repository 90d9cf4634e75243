// The IR's reference executor: runs a shader's function over up to kMaxLanes lanes at once,
// each instruction lane by lane with the arithmetic of scalar_ops.hpp, and divergent control
// flow as a mask of the active lanes (a lane that leaves an if, a loop iteration, a call or the
// shader through break, continue, return or discard waits, inactive, until the construct it
// left ends). It is the oracle the JIT is held to, and what runs where no JIT does.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/glsl/ir.hpp"
#include "facet/glsl/textures.hpp"

namespace facet::glsl {

inline constexpr int kMaxLanes = 16;

// Where a run reads and writes: the inputs and outputs lane by lane (slot s of lane l at
// [s · kMaxLanes + l]), the uniforms once for all lanes.
struct LaneData {
  const std::uint32_t* inputs = nullptr;
  std::uint32_t* outputs = nullptr;
  const std::uint32_t* uniforms = nullptr;
  const Textures* textures = nullptr;  // none: every lookup gives (0, 0, 0, 1)
  // How the lanes hold 2×2 quads, for the derivatives: as two rows of quad_row lanes each, lanes
  // [0, quad_row) one row of pixels and [quad_row, 2·quad_row) the quads' other row, lanes 2j
  // and 2j + 1 of a row the two columns of quad j; even_row_first when the first row is the
  // quads' even (lower) row. quad_row 0: no quads, derivatives 0.
  int quad_row = 0;
  bool even_row_first = true;
};

class Interpreter {
 public:
  // The function must outlive the interpreter.
  explicit Interpreter(const Function& f);

  // Runs the function in the lanes of `mask` (bit l for lane l, below kMaxLanes) and returns
  // those that did not discard. Locals and the mask's lanes of the outputs start at 0 in every
  // run (the other lanes of the outputs are left unspecified). Runs on several threads at once
  // may share an interpreter: each thread computes in its own scratch memory.
  unsigned run(unsigned mask, const LaneData& data) const;

  // A loop stops (its lanes go on after it) once it has repeated this often in one run: a GPU
  // would hang, Facet keeps going.
  static constexpr int kMaxIterations = 1 << 16;

 private:
  struct Frame;

  const Function* f_;
  std::vector<std::uint32_t> match_;  // each construct's instructions to the next of it
};

}  // namespace facet::glsl
