// What shaders exchange with the pipeline. A vertex shader is any callable taking a vertex (and
// optionally the instance index) and returning a ShadedVertex<N>: the clip-space position and N
// float varyings. A fragment shader takes a Fragment<N> and writes the colour, returning false
// to discard. Both are template parameters of Renderer::draw, so they are inlined into the
// rasterizer's loops; uniforms are whatever the callables capture.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace facet::pipeline {

template <int N>
struct ShadedVertex {
  glm::vec4 position{0, 0, 0, 1};  // clip space
  std::array<float, N> varyings{};
};

// How a varying is interpolated across a primitive: perspective-correct (smooth), taken from the
// provoking vertex (flat), or linearly in window space (noperspective).
enum class Interpolation : std::uint8_t { kSmooth, kFlat, kNoPerspective };

template <int N>
struct VaryingLayout {
  std::array<Interpolation, N> modes{};  // all smooth by default
};

template <int N>
struct Fragment {
  glm::vec4 frag_coord;  // window x, y at the pixel centre, depth z, and 1/w (gl_FragCoord)
  bool front_facing = true;
  glm::vec2 point_coord{0, 0};  // where in a point the fragment lies, (0, 0) at its top left
  std::array<float, N> varyings{};
};

}  // namespace facet::pipeline
