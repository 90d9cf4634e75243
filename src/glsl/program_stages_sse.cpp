// The SIMD lanes (four, SSE) of GLSL programs' fragment shaders for each varying count.
#include "program_stages.hpp"

namespace facet::pipeline {

#define FACET_GLSL_STAGES(N)                                            \
  template struct LanesSse<N, ::facet::glsl::ProgramFragmentShader<N>>; \
  template struct LanesSse<N, ::facet::glsl::ProgramColorsShader<N>>;   \
  template struct LanesSse<N, ::facet::glsl::ProgramLaneShader<N>>;
FACET_GLSL_VARYING_COUNTS(FACET_GLSL_STAGES)
#undef FACET_GLSL_STAGES

}  // namespace facet::pipeline
