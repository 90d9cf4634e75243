// The fragment kernels of the built-in lit, textured, bump-mapped and environment-mapped
// shaders, compiled once here rather than in every file that draws with them
// (pipeline/fragment_stage.hpp); their SIMD lanes are in fragment_stages_sse.cpp,
// fragment_stages_avx2.cpp and fragment_stages_avx512.cpp.
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/environment_mapping.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"

namespace facet::pipeline {

template struct FragmentKernels<9, shading::GouraudFragmentShader>;
template struct FragmentKernels<shading::kFilteredGouraudVaryings,
                                shading::FilteredGouraudFragmentShader>;
template struct FragmentKernels<6, shading::PhongFragmentShader>;
template struct FragmentKernels<7, shading::TexturedUnlitFragmentShader>;
template struct FragmentKernels<11, shading::TexturedGouraudFragmentShader>;
template struct FragmentKernels<shading::kTexturedFilteredGouraudVaryings,
                                shading::TexturedFilteredGouraudFragmentShader>;
template struct FragmentKernels<8, shading::TexturedPhongFragmentShader>;
template struct FragmentKernels<14, shading::BumpFragmentShader>;
template struct FragmentKernels<6, shading::EnvironmentPhongFragmentShader>;

}  // namespace facet::pipeline
