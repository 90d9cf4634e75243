// The clip region of a draw script: a window or a polygon, and which of the textbook clippers
// apply to lines and to filled shapes.
#pragma once

#include <optional>
#include <vector>

#include "facet/clip/clip_window.hpp"
#include "facet/clip/curve_clip.hpp"
#include "facet/clip/cyrus_beck.hpp"
#include "facet/raster/path.hpp"

namespace facet::draw {

enum class LineClipper {
  kCohenSutherland,
  kLiangBarsky,
  kCyrusBeck,
  kNichollLeeNicholl,
  kMidpoint
};
enum class PolygonClipper { kSutherlandHodgman, kWeilerAtherton };
enum class TextClip { kString, kCharacter, kPixel };

class ClipRegion {
 public:
  bool active() const noexcept { return window_ || polygon_; }
  void set_window(const clip::ClipWindow& window);
  // Any simple polygon; lines and Sutherland–Hodgman then need it convex.
  void set_polygon(std::vector<glm::dvec2> polygon);
  void clear();

  LineClipper line_clipper = LineClipper::kLiangBarsky;
  PolygonClipper polygon_clipper = PolygonClipper::kSutherlandHodgman;
  TextClip text_clip = TextClip::kPixel;

  // Throws Error (kInput) where the clipper cannot handle the region.
  clip::ClippedSegment clip_line(glm::dvec2 p0, glm::dvec2 p1) const;
  raster::Path clip_path(const raster::Path& path) const;
  // The visible arcs of a circle or ellipse (needs a window).
  std::vector<clip::ArcInterval> clip_ellipse(glm::dvec2 centre, double rx, double ry) const;
  // Whether a box lies wholly inside the region.
  bool contains(const raster::Bounds& box) const;

 private:
  std::optional<clip::ClipWindow> window_;
  std::optional<std::vector<glm::dvec2>> polygon_;
  std::optional<clip::ConvexWindow> convex_;  // the polygon, when it is convex
};

}  // namespace facet::draw
