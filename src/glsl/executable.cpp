// The executable (executable.hpp): the interpreter always, the JIT's code of each width once it
// is asked for.
#include "facet/glsl/executable.hpp"

#include <cstdio>
#include <cstdlib>

#include "facet/core/lanes.hpp"

namespace facet::glsl {

Executable::Executable(const Shader& s, bool jit) : shader_(&s), interpreter_(s.code), jit_(jit) {
  if (!jit_) return;
  // The rasterizer's lanes (pipeline/lane_raster.hpp): eight where AVX2 runs, four otherwise.
  const int lanes = simd::avx2() ? 8 : 4;
  const int width = s.stage == Stage::kVertex ? kMaxLanes : s.derivatives ? 2 * lanes : lanes;
  for (std::size_t k = 0; k < std::size(JitCode::kWidths); ++k)
    if (JitCode::kWidths[k] == width) first_ = static_cast<int>(k);
  compiled(first_);
}

void Executable::compile(std::size_t i) const {
  std::call_once(once_[i], [&] {
    code_[i] = JitCode::compile(shader_->code, &errors_[i], 1u << i);
    // The interpreter runs the shader then, as correctly, more slowly; say so where asked.
    if (code_[i] == nullptr && std::getenv("FACET_GLSL_DUMP") != nullptr)
      std::fprintf(stderr, "facet: glsl: the JIT did not compile a shader: %s\n",
                   errors_[i].c_str());
    ready_[i].store(true, std::memory_order_release);
  });
}

}  // namespace facet::glsl
