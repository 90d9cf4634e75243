// The SIMD lanes of the built-in shaders in one form (eight lanes, AVX2), compiled once here rather
// than in every file that draws with them (pipeline/fragment_stage.hpp, lane_raster.hpp).
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/environment_mapping.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"

namespace facet::pipeline {

template struct LanesAvx2<9, shading::GouraudFragmentShader>;
template struct LanesAvx2<shading::kFilteredGouraudVaryings,
                          shading::FilteredGouraudFragmentShader>;
template struct LanesAvx2<6, shading::PhongFragmentShader>;
template struct LanesAvx2<7, shading::TexturedUnlitFragmentShader>;
template struct LanesAvx2<11, shading::TexturedGouraudFragmentShader>;
template struct LanesAvx2<shading::kTexturedFilteredGouraudVaryings,
                          shading::TexturedFilteredGouraudFragmentShader>;
template struct LanesAvx2<8, shading::TexturedPhongFragmentShader>;
template struct LanesAvx2<14, shading::BumpFragmentShader>;
template struct LanesAvx2<6, shading::EnvironmentPhongFragmentShader>;

}  // namespace facet::pipeline
