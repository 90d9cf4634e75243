// Supersampling — antialiasing by counting covered subpixels. Each pixel is divided into n×n
// subpixels whose centres are sampled with the scan-line filler; a pixel's coverage is the
// weighted fraction of its subpixels inside. The box filter weights them equally; the weighted
// filter is the tent (Bartlett) mask, heavier at the centre, which for n = 3 is the texts'
// 1-2-1 / 2-4-2 / 1-2-1 mask over 16.
#pragma once

#include <vector>

#include "facet/raster/coverage.hpp"
#include "facet/raster/path.hpp"

namespace facet::raster {

enum class SampleFilter { kBox, kWeighted };

// The normalized n×n weights, row-major (they sum to 1). n in [1, 16].
std::vector<double> sample_weights(int n, SampleFilter filter);

// Calls row() for the rows the path covers inside [0, width) × [0, height). Throws
// kInvalidArgument for n outside [1, 16] or non-finite vertices.
void fill_supersampled(const Path& path, FillRule rule, int width, int height, int n,
                       SampleFilter filter, const CoverageRow& row);

}  // namespace facet::raster
