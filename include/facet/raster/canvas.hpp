// Canvas — drawing onto an RGBA image in the GKS style: current attributes (colour, direct or
// through a palette) and a current position for move_to/line_to, with the primitives of GL's
// immediate mode (lines, line strip, line loop, polygons, rectangles) plus circles, ellipses and
// arcs. Everything is clipped to the image, so the cost of a primitive is bounded by the canvas.
//
// Coordinates are pixels with the origin at the bottom-left; a point belongs to the pixel that
// contains it (pixel (i, j) covers [i, i+1) × [j, j+1)), so line endpoints are floor(x), floor(y).
// The free functions of the same names take the colour as a parameter instead: the texts' other
// style of attributes.
#pragma once

#include <cstdint>
#include <span>
#include <utility>

#include <glm/vec2.hpp>

#include "facet/core/image.hpp"
#include "facet/core/palette.hpp"
#include "facet/raster/line_pattern.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/polygon_fill.hpp"

namespace facet::raster {

enum class LineMode { kLines, kLineStrip, kLineLoop };

// Attributes as parameters. Throw kInvalidArgument for non-finite coordinates.
void draw_line(ImageView<Rgba8> image, glm::dvec2 p0, glm::dvec2 p1, Rgba8 color);
void draw_polyline(ImageView<Rgba8> image, std::span<const glm::dvec2> points, LineMode mode,
                   Rgba8 color);
void fill_polygon(ImageView<Rgba8> image, std::span<const glm::dvec2> polygon, FillRule rule,
                  Rgba8 color);

class Canvas {
 public:
  explicit Canvas(ImageView<Rgba8> target) : target_(target) {}

  void set_color(Rgba8 color) noexcept { color_ = color; }
  // Indexed colour: later primitives use palette[index]. The palette must outlive the canvas's use.
  void set_color_index(const Palette& palette, int index) { color_ = palette.at(index); }
  Rgba8 color() const noexcept { return color_; }

  // The line style of later lines and polylines; its phase restarts with each new pattern and
  // runs on across the segments of a polyline and successive line_to calls.
  void set_line_pattern(LinePattern pattern) {
    pattern_ = std::move(pattern);
    phase_ = 0;
  }
  // Antialiased lines (Wu's algorithm), blended as pixel = P·f + B·(1 − f) with coverage f.
  void set_antialias(bool on) noexcept { antialias_ = on; }

  void move_to(glm::dvec2 p);
  void line_to(glm::dvec2 p);  // draws from the current position and moves it to p
  glm::dvec2 position() const noexcept { return position_; }

  void plot(int x, int y) noexcept {
    if (target_.contains(x, y)) target_(x, y) = color_;
  }
  void line(glm::dvec2 p0, glm::dvec2 p1);
  void polyline(std::span<const glm::dvec2> points, LineMode mode);
  void polygon(std::span<const glm::dvec2> points, FillRule rule = FillRule::kEvenOdd) {
    fill_polygon(target_, points, rule, color_);
  }
  // glRect: the filled rectangle between two corners.
  void rect(glm::dvec2 corner0, glm::dvec2 corner1);
  void circle(glm::ivec2 centre, int r, CircleAlgorithm algorithm = CircleAlgorithm::kMidpoint);
  void filled_circle(glm::ivec2 centre, int r);
  void ellipse(glm::ivec2 centre, int rx, int ry);
  void filled_ellipse(glm::ivec2 centre, int rx, int ry);
  // The parametric arc of n segments, as a line strip.
  void arc(glm::dvec2 centre, double r, double a0, double a1, int n = 30);

 private:
  ImageView<Rgba8> target_;
  void blend(int x, int y, double coverage) noexcept;

  Rgba8 color_{255, 255, 255, 255};
  glm::dvec2 position_{0, 0};
  LinePattern pattern_;
  std::int64_t phase_ = 0;
  bool antialias_ = false;
};

}  // namespace facet::raster
