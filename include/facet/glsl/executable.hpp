// A shader's function as it runs: compiled by the JIT where it is enabled (jit.hpp), run by the
// interpreter otherwise, or where the JIT could not compile it or takes no such lanes.
#pragma once

#include <memory>
#include <string>

#include "facet/glsl/interpreter.hpp"
#include "facet/glsl/jit.hpp"

namespace facet::glsl {

class Executable {
 public:
  // The function must outlive the executable.
  explicit Executable(const Function& f, bool jit = jit_enabled());

  // Interpreter::run's contract.
  unsigned run(unsigned mask, const LaneData& data) const {
    unsigned kept = 0;
    if (jit_ != nullptr && jit_->run(mask, data, &kept)) return kept;
    return interpreter_.run(mask, data);
  }

  const Interpreter& interpreter() const noexcept { return interpreter_; }
  // The compiled code, null where the interpreter runs every lane.
  const JitCode* jit() const noexcept { return jit_.get(); }
  // Why the JIT did not compile the function, where it was asked to and did not.
  const std::string& jit_error() const noexcept { return jit_error_; }

 private:
  Interpreter interpreter_;
  std::unique_ptr<JitCode> jit_;
  std::string jit_error_;
};

}  // namespace facet::glsl
