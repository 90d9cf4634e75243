// The SIMD lanes of the built-in shaders in one form (eight lanes, AVX-512), compiled once here
// rather than in every file that draws with them (pipeline/fragment_stage.hpp, lane_raster.hpp).
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/environment_mapping.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"

namespace facet::pipeline {

template struct LanesAvx512<9, shading::GouraudFragmentShader>;
template struct LanesAvx512<shading::kFilteredGouraudVaryings,
                            shading::FilteredGouraudFragmentShader>;
template struct LanesAvx512<6, shading::PhongFragmentShader>;
template struct LanesAvx512<7, shading::TexturedUnlitFragmentShader>;
template struct LanesAvx512<11, shading::TexturedGouraudFragmentShader>;
template struct LanesAvx512<shading::kTexturedFilteredGouraudVaryings,
                            shading::TexturedFilteredGouraudFragmentShader>;
template struct LanesAvx512<8, shading::TexturedPhongFragmentShader>;
template struct LanesAvx512<14, shading::BumpFragmentShader>;
template struct LanesAvx512<6, shading::EnvironmentPhongFragmentShader>;

}  // namespace facet::pipeline
