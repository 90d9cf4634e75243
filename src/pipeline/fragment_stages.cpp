// The fragment kernels of the pipeline's own shaders, compiled once here rather than in every
// file that draws with them (fragment_stage.hpp); their SIMD lanes are in
// fragment_stages_sse.cpp, fragment_stages_avx2.cpp and fragment_stages_avx512.cpp.
#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/textured_color_shader.hpp"

namespace facet::pipeline {

template struct FragmentKernels<3, VaryingColorShader<3>>;
template struct FragmentKernels<4, VaryingColorShader<4>>;
template struct FragmentKernels<5, TexturedColorShader>;

}  // namespace facet::pipeline
