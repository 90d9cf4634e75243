// Canvas — drawing onto an RGBA image in the GKS style: current attributes (colour, direct or
// through a palette, line style and width, caps and joins, fill pattern, antialiasing) and a
// current position for move_to/line_to, with the primitives of GL's
// immediate mode (lines, line strip, line loop, polygons, rectangles) plus circles, ellipses and
// arcs. Everything is clipped to the image, so the cost of a primitive is bounded by the canvas.
//
// Coordinates are pixels with the origin at the bottom-left; a point belongs to the pixel that
// contains it (pixel (i, j) covers [i, i+1) × [j, j+1)), so line endpoints are floor(x), floor(y).
// The free functions of the same names take the colour as a parameter instead: the texts' other
// style of attributes.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "facet/core/image.hpp"
#include "facet/core/palette.hpp"
#include "facet/raster/area_coverage.hpp"
#include "facet/raster/fill_pattern.hpp"
#include "facet/raster/line_pattern.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/path.hpp"
#include "facet/raster/polygon_fill.hpp"
#include "facet/raster/stroke.hpp"
#include "facet/raster/supersample.hpp"
#include "facet/raster/text.hpp"

namespace facet::raster {

enum class LineMode { kLines, kLineStrip, kLineLoop };

// Attributes as parameters. Throw kInvalidArgument for non-finite coordinates.
void draw_line(ImageView<Rgba8> image, glm::dvec2 p0, glm::dvec2 p1, Rgba8 color);
void draw_polyline(ImageView<Rgba8> image, std::span<const glm::dvec2> points, LineMode mode,
                   Rgba8 color);
void fill_polygon(ImageView<Rgba8> image, std::span<const glm::dvec2> polygon, FillRule rule,
                  Rgba8 color);

// How the canvas antialiases: not at all; by exact area coverage (and Wu's algorithm for thin
// lines); or by n×n supersampling with a box or weighted filter (thin lines then become
// one-pixel-wide strokes).
struct Antialias {
  enum class Method { kOff, kArea, kSupersample } method = Method::kOff;
  int samples = 4;
  SampleFilter filter = SampleFilter::kBox;
};

class Canvas {
 public:
  explicit Canvas(ImageView<Rgba8> target) : target_(target) {}

  ImageView<Rgba8> target() const noexcept { return target_; }

  // Colour. Pixels are blended as P·f + B·(1 − f), f the coverage times the colour's alpha.
  void set_color(Rgba8 color) noexcept { color_ = color; }
  // Indexed colour: later primitives use palette[index].
  void set_color_index(const Palette& palette, int index) { color_ = palette.at(index); }
  Rgba8 color() const noexcept { return color_; }

  // The line style of later lines; its phase restarts with each new pattern and runs on across
  // the segments of a polyline and successive line_to calls. Lines wider than one pixel use its
  // on/off runs as dash lengths in pixels.
  void set_line_pattern(LinePattern pattern) {
    pattern_ = std::move(pattern);
    phase_ = 0;
  }
  // Width, caps, joins and miter limit of later lines, polylines, circles, ellipses and arcs.
  // A width of 1 (the default) draws them with the thin-line algorithms.
  void set_line_width(double width);
  void set_line_cap(LineCap cap) noexcept { stroke_.cap = cap; }
  void set_line_join(LineJoin join) noexcept { stroke_.join = join; }
  void set_miter_limit(double limit);
  const StrokeStyle& stroke_style() const noexcept { return stroke_; }

  // Later fills use the pattern instead of the colour (nullopt: back to the solid colour).
  void set_fill_pattern(std::optional<FillPattern> pattern) { fill_pattern_ = std::move(pattern); }

  void set_antialias(Antialias antialias);
  void set_antialias(bool on) {
    set_antialias(Antialias{on ? Antialias::Method::kArea : Antialias::Method::kOff});
  }
  const Antialias& antialias() const noexcept { return antialias_; }
  // Thin lines at intensity (length per pixel)/√2, so that a horizontal line is as bright per
  // unit length as a 45° one (the brightest), instead of √2 times brighter.
  void set_slope_compensation(bool on) noexcept { slope_compensation_ = on; }

  void move_to(glm::dvec2 p);
  void line_to(glm::dvec2 p);  // draws from the current position and moves it to p
  glm::dvec2 position() const noexcept { return position_; }

  void plot(int x, int y) noexcept { blend(x, y, 1.0); }
  void line(glm::dvec2 p0, glm::dvec2 p1);
  void polyline(std::span<const glm::dvec2> points, LineMode mode);
  void polygon(std::span<const glm::dvec2> points, FillRule rule = FillRule::kEvenOdd);
  // Any path, filled with the current colour or pattern and antialiasing.
  void fill(const Path& path, FillRule rule = FillRule::kNonZero);
  // A polyline stroked with the current width, caps, joins and dashes.
  void stroke(std::span<const glm::dvec2> points, bool closed);
  // glRect: the filled rectangle between two corners.
  void rect(glm::dvec2 corner0, glm::dvec2 corner1);
  void circle(glm::ivec2 centre, int r, CircleAlgorithm algorithm = CircleAlgorithm::kMidpoint);
  void filled_circle(glm::ivec2 centre, int r);
  void ellipse(glm::ivec2 centre, int rx, int ry);
  void filled_ellipse(glm::ivec2 centre, int rx, int ry);
  // The parametric arc of n segments, as a line strip.
  void arc(glm::dvec2 centre, double r, double a0, double a1, int n = 30);
  // Text in the current colour, fill pattern and antialiasing (see text.hpp for the style).
  void text(const Font& font, std::string_view utf8, glm::dvec2 origin, const TextStyle& style) {
    fill(layout_text(font, utf8, origin, style), FillRule::kNonZero);
  }

 private:
  bool thin() const noexcept {
    return stroke_.width == 1 && antialias_.method != Antialias::Method::kSupersample;
  }
  void thin_line(glm::dvec2 p0, glm::dvec2 p1);
  void blend(int x, int y, double coverage) noexcept;
  void paint_span(int y, int x0, int x1) noexcept;
  void paint_coverage(const CoverageRun& run) noexcept;
  Rgba8 source(int x, int y) const noexcept;
  std::vector<double> dash_lengths() const;

  ImageView<Rgba8> target_;
  Rgba8 color_{255, 255, 255, 255};
  glm::dvec2 position_{0, 0};
  LinePattern pattern_;
  std::int64_t phase_ = 0;
  StrokeStyle stroke_;
  std::optional<FillPattern> fill_pattern_;
  glm::ivec2 pattern_origin_{0, 0};
  Antialias antialias_;
  bool slope_compensation_ = false;
  AreaRasterizer rasterizer_;
};

}  // namespace facet::raster
