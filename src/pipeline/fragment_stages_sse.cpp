// The SIMD lanes of the pipeline's own shaders in one form (four lanes, SSE), compiled once here
// rather than in every file that draws with them (fragment_stage.hpp, lane_raster.hpp).
#include "facet/pipeline/color_shader.hpp"
#include "facet/pipeline/lane_raster.hpp"
#include "facet/pipeline/textured_color_shader.hpp"

namespace facet::pipeline {

template struct LanesSse<3, VaryingColorShader<3>>;
template struct LanesSse<4, VaryingColorShader<4>>;
template struct LanesSse<5, TexturedColorShader>;

}  // namespace facet::pipeline
