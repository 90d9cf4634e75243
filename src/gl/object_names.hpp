// Names of GL objects kept in a map from name to object (framebuffers, renderbuffers, samplers):
// glGen*'s n unused names, lowest first, each entered with what `make` gives.
#pragma once

#include <GL/gl.h>

namespace facet::gl {

template <typename Map, typename Make>
void generate_names(Map& map, GLsizei n, GLuint* names, Make&& make) {
  GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (map.contains(next)) ++next;
    map.emplace(next, make());
    names[i] = next;
  }
}

}  // namespace facet::gl
