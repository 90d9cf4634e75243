// The SIMD lanes (eight, AVX-512) of GLSL programs' fragment shaders for each varying count.
#include "program_stages.hpp"

namespace facet::pipeline {

#define FACET_GLSL_STAGES(N)                                               \
  template struct LanesAvx512<N, ::facet::glsl::ProgramFragmentShader<N>>; \
  template struct LanesAvx512<N, ::facet::glsl::ProgramColorsShader<N>>;   \
  template struct LanesAvx512<N, ::facet::glsl::ProgramLaneShader<N>>;
FACET_GLSL_VARYING_COUNTS(FACET_GLSL_STAGES)
#undef FACET_GLSL_STAGES

}  // namespace facet::pipeline
