// Dispatching to the clippers of the clip module.
#include "draw/clip_region.hpp"

#include "facet/clip/cohen_sutherland.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/clip/midpoint_subdivision.hpp"
#include "facet/clip/nicholl_lee_nicholl.hpp"
#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/clip/weiler_atherton.hpp"
#include "facet/core/error.hpp"

namespace facet::draw {

void ClipRegion::set_window(const clip::ClipWindow& window) {
  clear();
  window_ = window;
}

void ClipRegion::set_polygon(std::vector<glm::dvec2> polygon) {
  clear();
  try {
    convex_ = clip::ConvexWindow(polygon);
  } catch (const Error&) {
    // Not convex (or degenerate): only Weiler–Atherton can use it.
  }
  polygon_ = std::move(polygon);
}

void ClipRegion::clear() {
  window_.reset();
  polygon_.reset();
  convex_.reset();
}

clip::ClippedSegment ClipRegion::clip_line(glm::dvec2 p0, glm::dvec2 p1) const {
  if (polygon_) {
    if (!convex_) {
      throw Error(ErrorKind::kInput,
                  "clipping lines needs a convex clip polygon (Cyrus–Beck); this one is not");
    }
    return clip::cyrus_beck(p0, p1, *convex_);
  }
  const clip::ClipWindow& w = *window_;
  switch (line_clipper) {
    case LineClipper::kCohenSutherland:
      return clip::cohen_sutherland(p0, p1, w);
    case LineClipper::kLiangBarsky:
      return clip::liang_barsky(p0, p1, w);
    case LineClipper::kCyrusBeck:
      return clip::cyrus_beck(p0, p1, w);
    case LineClipper::kNichollLeeNicholl:
      return clip::nicholl_lee_nicholl(p0, p1, w);
    case LineClipper::kMidpoint:
      return clip::midpoint_subdivision(p0, p1, w);
  }
  return std::nullopt;
}

raster::Path ClipRegion::clip_path(const raster::Path& path) const {
  raster::Path out;
  if (polygon_clipper == PolygonClipper::kWeilerAtherton) {
    clip::Contours subject;
    for (const raster::Contour& c : path.contours()) {
      if (c.size() >= 3) subject.push_back(c);
    }
    if (subject.empty()) return out;
    clip::Contours region;
    if (polygon_) {
      region.push_back(*polygon_);
    } else {
      const clip::ClipWindow& w = *window_;
      region.push_back({{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}});
    }
    for (const clip::Polygon& p : clip::weiler_atherton(subject, region)) out.add(p);
    return out;
  }
  if (polygon_ && !convex_) {
    throw Error(ErrorKind::kInput,
                "Sutherland–Hodgman needs a convex clip polygon; use 'clip polygons "
                "weiler-atherton' for this one");
  }
  for (const raster::Contour& c : path.contours()) {
    if (c.size() < 3) continue;
    clip::Polygon clipped =
        polygon_ ? clip::sutherland_hodgman(c, *convex_) : clip::sutherland_hodgman(c, *window_);
    if (clipped.size() >= 3) out.add(clipped);
  }
  return out;
}

std::vector<clip::ArcInterval> ClipRegion::clip_ellipse(glm::dvec2 centre, double rx,
                                                        double ry) const {
  if (!window_) {
    throw Error(ErrorKind::kInput, "clipping circle and ellipse outlines needs a clip window");
  }
  return clip::clip_ellipse(centre, rx, ry, *window_);
}

bool ClipRegion::contains(const raster::Bounds& box) const {
  if (box.empty()) return true;
  const glm::dvec2 corners[4] = {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}};
  for (glm::dvec2 c : corners) {
    if (window_ && !window_->contains(c)) return false;
    if (polygon_) {
      if (convex_ ? !convex_->contains(c) : !clip::inside_contours({*polygon_}, c)) return false;
    }
  }
  return true;
}

}  // namespace facet::draw
