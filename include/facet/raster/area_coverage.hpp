// Exact area coverage of polygon edges — the cell method of FreeType's and AGG's rasterizers.
// Each edge, clipped to the canvas, is walked through the pixel cells it crosses. In a cell it
// deposits two numbers into an accumulation buffer: the signed height it spans there (its
// "cover", which also holds for every cell to its right) and the part of that height left of the
// edge within the cell (its "area"). A running sum along each row then yields, per pixel, the
// winding number integrated over the pixel's area: exactly the covered fraction for shapes that
// do not overlap themselves, and the standard approximation where they do.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/raster/coverage.hpp"
#include "facet/raster/path.hpp"

namespace facet::raster {

class AreaRasterizer {
 public:
  // Calls row() for the rows of the path's bounding box inside [0, width) × [0, height).
  // Throws kInvalidArgument for non-finite vertices. The scratch buffer is kept between calls.
  void fill(const Path& path, FillRule rule, int width, int height, const CoverageRow& row);

 private:
  void add_line(glm::dvec2 a, glm::dvec2 b);
  void add_clipped_line(glm::dvec2 a, glm::dvec2 b);  // already within the region's rows
  void sweep(FillRule rule, const CoverageRow& row);

  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;  // the region, in canvas pixels
  std::size_t words_ = 0;                // 64-bit words of `touched_` per row
  std::vector<float> cells_;             // (w_ + 2) × h_ accumulated area deltas
  std::vector<std::uint64_t> touched_;   // which cells an edge has reached, a bit each
  std::vector<float> row_;
};

// Convenience: a one-off rasterizer.
void fill_area_coverage(const Path& path, FillRule rule, int width, int height,
                        const CoverageRow& row);

}  // namespace facet::raster
