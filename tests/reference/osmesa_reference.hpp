// Mesa's OSMesa (llvmpipe) as an oracle for the 3D pipeline: triangles given in window
// coordinates, drawn with GL 1.x vertex arrays into an RGBA image with row 0 at the bottom.
#pragma once

#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/image.hpp"

namespace facet::reference {

struct OsmesaVertex {
  glm::vec3 position;  // window x, y in pixels; z in [−1, 1]
  glm::vec4 color;
};

// GL enums are given as their values, so that users need not include GL's headers.
struct OsmesaOptions {
  bool flat = false;  // glShadeModel(GL_FLAT): the last vertex's colour
  bool depth_test = false;
  unsigned depth_func = 0x0201;  // GL_LESS
  float clear_depth = 1;
  unsigned logic_op = 0;  // 0: off; else glLogicOp's GL_CLEAR (0x1500) … GL_SET (0x150F)
};

// Throws Error (kIo) when no OSMesa context can be made.
ImageRgba8 osmesa_triangles(int width, int height, std::span<const OsmesaVertex> vertices,
                            glm::vec4 clear_color, const OsmesaOptions& options = {});

}  // namespace facet::reference
