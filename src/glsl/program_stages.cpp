// The fragment kernels of GLSL programs' shaders for each varying count, compiled once here
// (program_stages.hpp); their SIMD lanes are in program_stages_sse.cpp, _avx2.cpp and _avx512.cpp.
#include "program_stages.hpp"

namespace facet::pipeline {

#define FACET_GLSL_STAGES(N)                                                   \
  template struct FragmentKernels<N, ::facet::glsl::ProgramFragmentShader<N>>; \
  template struct FragmentKernels<N, ::facet::glsl::ProgramColorsShader<N>>;   \
  template struct FragmentKernels<N, ::facet::glsl::ProgramLaneShader<N>>;
FACET_GLSL_VARYING_COUNTS(FACET_GLSL_STAGES)
#undef FACET_GLSL_STAGES

}  // namespace facet::pipeline
