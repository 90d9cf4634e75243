// The executable (executable.hpp): the interpreter always, the JIT's code where it compiles.
#include "facet/glsl/executable.hpp"

#include <cstdio>
#include <cstdlib>

namespace facet::glsl {

Executable::Executable(const Function& f, bool jit) : interpreter_(f) {
  if (!jit) return;
  jit_ = JitCode::compile(f, &jit_error_);
  // The interpreter runs the shader then, as correctly, more slowly; say so where asked.
  if (jit_ == nullptr && std::getenv("FACET_GLSL_DUMP") != nullptr)
    std::fprintf(stderr, "facet: glsl: the JIT did not compile a shader: %s\n", jit_error_.c_str());
}

}  // namespace facet::glsl
