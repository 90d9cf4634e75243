// Cairo as an oracle for 2D fills and strokes: the same path drawn by Cairo's image backend
// into an RGBA image with Facet's conventions (row 0 at the bottom, y up, pixel (i, j) covering
// [i, i+1) × [j, j+1)). Cairo's y axis points down, so paths are flipped on the way in and rows
// on the way out.
#pragma once

#include <memory>
#include <span>

#include "facet/core/image.hpp"
#include "facet/raster/path.hpp"
#include "facet/raster/polygon_fill.hpp"
#include "facet/raster/stroke.hpp"

namespace facet::reference {

class CairoCanvas {
 public:
  CairoCanvas(int width, int height, Rgba8 background);
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  void set_antialias(bool on);
  void set_color(Rgba8 color);
  void fill(const raster::Path& path, raster::FillRule rule);
  // The polyline stroked with Cairo's own stroker.
  void stroke(std::span<const glm::dvec2> points, bool closed, const raster::StrokeStyle& style);
  void flush();        // finishes drawing (for benchmarks)
  ImageRgba8 image();  // a copy in Facet's layout

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facet::reference
