// A shader's function as it runs: compiled by the JIT where it is enabled (jit.hpp), run by the
// interpreter otherwise, or where the JIT could not compile it.
//
// The JIT compiles a width when it is first asked for: at construction (glLinkProgram) the width
// the pipeline runs the stage at most — vertex shaders 16 lanes, fragment shaders the
// rasterizer's lanes (8 with AVX2, else 4; twice as many with quads) — and any other on the first
// run that needs it (4 lanes, fragment by fragment, for programs that discard, say), once,
// whichever thread gets there first.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "facet/glsl/interpreter.hpp"
#include "facet/glsl/jit.hpp"
#include "facet/glsl/shader.hpp"

namespace facet::glsl {

class Executable {
 public:
  // The shader's code; the shader must outlive the executable.
  explicit Executable(const Shader& s, bool jit = jit_enabled());

  // Interpreter::run's contract.
  unsigned run(unsigned mask, const LaneData& data) const { return runs(mask, data)(mask, data); }

  // Runs of the lanes of `mask`, with `data`'s quads, many times over: the JIT's width for
  // them found once, the runs after a call of the compiled code (run is one such run).
  class Runs {
   public:
    unsigned operator()(unsigned mask, const LaneData& data) const {
      unsigned kept = 0;
      if (code_ != nullptr && code_->run_width(width_, mask, data, &kept)) return kept;
      return exe_->interpreter_.run(mask, data);
    }

   private:
    friend class Executable;
    const Executable* exe_ = nullptr;
    const JitCode* code_ = nullptr;
    std::size_t width_ = 0;
  };
  Runs runs(unsigned mask, const LaneData& data) const {
    Runs r;
    r.exe_ = this;
    if (!jit_) return r;
    const int k = JitCode::width_for(mask, data);
    if (k < 0) return r;
    r.code_ = compiled(k);
    r.width_ = static_cast<std::size_t>(k);
    return r;
  }

  const Interpreter& interpreter() const noexcept { return interpreter_; }
  // The code of the width compiled at construction, null where the interpreter runs every lane.
  const JitCode* jit() const noexcept { return jit_ ? code_[first_].get() : nullptr; }
  // Why the JIT did not compile that width, where it was asked to and did not.
  const std::string& jit_error() const noexcept { return errors_[first_]; }

 private:
  // The code of width kWidths[k], compiled on the first call (std::call_once, whose every call
  // touches thread-local storage: the flag spares the runs after).
  const JitCode* compiled(int k) const {
    const auto i = static_cast<std::size_t>(k);
    if (!ready_[i].load(std::memory_order_acquire)) compile(i);
    return code_[i].get();
  }
  void compile(std::size_t i) const;

  const Shader* shader_;
  Interpreter interpreter_;
  bool jit_ = false;
  int first_ = 0;  // the width compiled at construction
  mutable std::once_flag once_[3];
  mutable std::atomic<bool> ready_[3] = {};
  mutable std::unique_ptr<JitCode> code_[3];
  mutable std::string errors_[3];
};

}  // namespace facet::glsl
