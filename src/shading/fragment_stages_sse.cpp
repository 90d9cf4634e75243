// The SIMD lanes of the built-in shaders in one form (four lanes, SSE), compiled once here rather
// than in every file that draws with them (pipeline/fragment_stage.hpp, lane_raster.hpp).
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/environment_mapping.hpp"
#include "facet/shading/lit_shaders.hpp"
#include "facet/shading/textured_shaders.hpp"

namespace facet::pipeline {

template struct LanesSse<9, shading::GouraudFragmentShader>;
template struct LanesSse<shading::kFilteredGouraudVaryings, shading::FilteredGouraudFragmentShader>;
template struct LanesSse<6, shading::PhongFragmentShader>;
template struct LanesSse<7, shading::TexturedUnlitFragmentShader>;
template struct LanesSse<11, shading::TexturedGouraudFragmentShader>;
template struct LanesSse<shading::kTexturedFilteredGouraudVaryings,
                         shading::TexturedFilteredGouraudFragmentShader>;
template struct LanesSse<8, shading::TexturedPhongFragmentShader>;
template struct LanesSse<14, shading::BumpFragmentShader>;
template struct LanesSse<6, shading::EnvironmentPhongFragmentShader>;

}  // namespace facet::pipeline
