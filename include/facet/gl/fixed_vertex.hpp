// A vertex as the fixed-function pipeline takes it: its object-space position and every current
// attribute it was given (glVertex takes a copy of the current values, GL 1.5 §2.7). Every source
// of vertices (VertexSource: immediate mode's arrays, the client's arrays, a display list's
// copies) gives its vertices to the shaders as these, so all reach the renderer the same way
// (fixed_function.cpp).
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/gl/limits.hpp"

namespace facet::gl {

struct FixedVertex {
  glm::vec4 position{0, 0, 0, 1};  // object coordinates
  glm::vec4 color{1, 1, 1, 1};
  glm::vec4 secondary_color{0, 0, 0, 1};
  glm::vec3 normal{0, 0, 1};
  float fog_coord = 0;
  std::array<glm::vec4, kMaxTextureUnits> tex_coords{};
  bool edge_flag = true;
  // Which of the draw's materials lights it (Context::draw_materials): glMaterial between
  // glBegin and glEnd changes the material of the vertices after it.
  std::uint16_t material = 0;
};

}  // namespace facet::gl
