// The SIMD lanes of the pipeline's own shaders in one form (eight lanes, AVX2), compiled once here
// rather than in every file that draws with them (fragment_stage.hpp, lane_raster.hpp).
#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/lane_raster.hpp"
#include "facet/pipeline/textured_color_shader.hpp"

namespace facet::pipeline {

template struct LanesAvx2<3, VaryingColorShader<3>>;
template struct LanesAvx2<4, VaryingColorShader<4>>;
template struct LanesAvx2<5, TexturedColorShader>;

}  // namespace facet::pipeline
