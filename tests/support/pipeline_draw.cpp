// The fragment stage of the tests' colour functions (ColorFunction), compiled once for every
// pipeline test file that draws with one (pipeline/fragment_stage.hpp).
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {

template struct FragmentKernels<4, testing::ColorFunction>;
template struct LanesSse<4, testing::ColorFunction>;
template struct LanesAvx2<4, testing::ColorFunction>;
template struct LanesAvx512<4, testing::ColorFunction>;

}  // namespace facet::pipeline
