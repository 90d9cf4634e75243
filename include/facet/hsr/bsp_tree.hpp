// Binary space-partitioning trees (Fuchs, Kedem and Naylor): each node's plane is one polygon's;
// the other polygons go to its front or back side, those crossing it split in two, those in it
// kept at the node. Built once, the tree gives a back-to-front order for any eye point by visiting
// at each node first the side away from the eye, then the node's polygons, then the eye's side
// (front-to-back is the reverse).
//
// The eye is homogeneous: (e, 1) for a point, (d, 0) for the point at infinity in direction d. In
// window space the viewer looks along +z from z = −∞, the eye (0, 0, −1, 0).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

enum class BspHeuristic {
  kFirst,         // the first polygon of each list
  kFewestSplits,  // of up to 8 candidates spread through the list, the one splitting fewest
  kBalanced,      // of those candidates, the one balancing the two sides best (splits count too)
};

class BspTree {
 public:
  struct Node {
    glm::dvec3 normal{0};  // unit; the plane is normal·p + offset = 0
    double offset = 0;
    std::vector<std::uint32_t> polygons;  // in the plane: indices into pieces()
    std::int32_t front = -1, back = -1;   // child nodes, −1 for none
  };

  BspTree(std::span<const ScreenPolygon> polygons,
          BspHeuristic heuristic = BspHeuristic::kFewestSplits);

  const std::vector<Node>& nodes() const noexcept { return nodes_; }
  // The polygons after splitting (a split polygon's pieces keep its source).
  const std::vector<ScreenPolygon>& pieces() const noexcept { return pieces_; }
  std::size_t splits() const noexcept { return splits_; }
  int depth() const noexcept { return depth_; }

  // Indices into pieces(), farthest from the eye first.
  std::vector<std::uint32_t> back_to_front(const glm::dvec4& eye) const;
  std::vector<std::uint32_t> front_to_back(const glm::dvec4& eye) const;

 private:
  std::vector<Node> nodes_;
  std::vector<ScreenPolygon> pieces_;
  std::size_t splits_ = 0;
  int depth_ = 0;
};

// Which side of the plane n·p + d = 0 a point is on, within a tolerance relative to the
// coordinates' size: +1 front, −1 back, 0 in it.
int plane_side(glm::dvec3 normal, double offset, glm::dvec3 p) noexcept;

// The polygon cut by the plane into its front and back parts (either may be empty; a polygon in
// the plane gives neither). The new vertices are computed from the edge's end on the front side,
// so the two parts share them exactly.
void split_polygon(const ScreenPolygon& polygon, glm::dvec3 normal, double offset,
                   ScreenPolygon& front, ScreenPolygon& back);

// The unit normal (Newell's) and offset of a polygon's plane.
std::pair<glm::dvec3, double> polygon_plane(const ScreenPolygon& polygon) noexcept;

}  // namespace facet::hsr
