// The image-order painter the demos use until the raster module lands: every pixel is the
// average, in linear light, of a 4×4 grid of samples of a colour function over square panels.
//
// A panel function maps a point of its unit square (u, v ∈ [0, 1], v up) to an sRGB colour, or
// to nothing where the panel is transparent and the background shows.
#pragma once

#include <functional>
#include <optional>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/core/image.hpp"
#include "facet/core/thread_pool.hpp"

namespace facet::demos {

// `pixel` is the side of one pixel in unit-square units, for sizing lines and edges.
using PanelFunction = std::function<std::optional<glm::dvec3>(glm::dvec2 uv, double pixel)>;

struct Panel {
  double x = 0, y = 0;  // bottom-left corner in image pixels
  double size = 0;      // side in pixels
  PanelFunction color;
};

// Places n square panels side by side, as large as fits with a margin of 1/16 of a panel
// around and between them, centred in a width × height image.
std::vector<Panel> layout_row(int width, int height, std::vector<PanelFunction> functions);

ImageRgba8 paint(int width, int height, glm::dvec3 background, std::span<const Panel> panels,
                 ThreadPool& pool);

// Coverage helpers for panel functions: distance from p to the segment ab, and whether p is
// within half_width of it.
double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) noexcept;
bool on_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double half_width) noexcept;

}  // namespace facet::demos
