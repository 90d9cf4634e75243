// Helpers for pipeline tests: vertices given in pixel coordinates with a colour, drawn through a
// pass-through vertex shader and a shader writing the interpolated colour.
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "facet/pipeline/renderer.hpp"

namespace facet::testing {

struct ColoredVertex {
  glm::vec4 position;  // clip space
  glm::vec4 color;
};

// Four varyings: the colour.
inline pipeline::ShadedVertex<4> pass_through(const ColoredVertex& v) {
  pipeline::ShadedVertex<4> out;
  out.position = v.position;
  out.varyings = {v.color.r, v.color.g, v.color.b, v.color.a};
  return out;
}

inline bool vertex_color(const pipeline::Fragment<4>& f, glm::vec4& color) {
  color = {f.varyings[0], f.varyings[1], f.varyings[2], f.varyings[3]};
  return true;
}

// The type of vertex_color and of the tests' other shaders that are plain functions.
using ColorFunction = bool (*)(const pipeline::Fragment<4>&, glm::vec4&);

// Pixel coordinates (x, y in [0, W] × [0, H]) to clip space for an identity-w orthographic view.
inline glm::vec4 pixel(double x, double y, int w, int h, double z = 0) {
  return {static_cast<float>(2 * x / w - 1), static_cast<float>(2 * y / h - 1),
          static_cast<float>(z), 1};
}

template <typename FragmentShader = ColorFunction>
void draw(pipeline::Renderer& r, pipeline::Framebuffer& fb, const std::vector<ColoredVertex>& v,
          pipeline::Primitive p = pipeline::Primitive::kTriangles,
          FragmentShader fs = &vertex_color) {
  pipeline::DrawCall<ColoredVertex> call;
  call.vertices = v;
  call.primitive = p;
  r.draw(fb, call, &pass_through, fs);
}

}  // namespace facet::testing

// Compiled once for the tests, in pipeline_draw.cpp.
FACET_EXTERN_FRAGMENT_STAGE(4, facet::testing::ColorFunction);
