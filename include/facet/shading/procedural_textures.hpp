// Textures made by a formula rather than read from an image: the texts' checkerboard.
#pragma once

#include <glm/vec3.hpp>

#include "facet/pipeline/texture.hpp"

namespace facet::shading {

struct Checkerboard {
  int size = 64;   // texels per side
  int square = 8;  // texels per square side
  glm::vec3 dark{0, 0, 0}, light{1, 1, 1};
};

// An RGB8 checkerboard. The default is the texts' 64×64 image, texel (i, j) (row i, column j)
// light where exactly one of i & 8 and j & 8 is zero: c = ((i & 0x8) == 0) ^ ((j & 0x8) == 0),
// so texel (0, 0) is dark. Throws kInvalidArgument for a size outside the texture limits or a
// square below 1.
pipeline::Texture checkerboard_texture(const Checkerboard& board = {});

// A height map of round bumps, `count` × `count` of them: h = |sin(π·count·s)·sin(π·count·t)|²
// in red (RGBA32F, mipmapped). Throws kInvalidArgument for a size outside [4, 4096] or a count
// outside [1, size / 4].
pipeline::Texture bumps_texture(int size = 128, int count = 8);

}  // namespace facet::shading
