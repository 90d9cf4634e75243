// A draw with a linked GLSL program: the program's vertex shader over the draw's vertices in
// batches of interpreter lanes, the pipeline's primitive assembly, clipping, set-up and tiled
// rasterization as for every draw, and its fragment shader over the rasterizer's lanes. The
// caller (GL) sets the renderer's state and gives the attributes through a fetch function.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include <glm/vec4.hpp>

#include "facet/glsl/program.hpp"
#include "facet/glsl/textures.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/primitive_assembly.hpp"

namespace facet::pipeline {
class Renderer;
}

namespace facet::glsl {

// Fills lanes [0, count) of the vertex stage's inputs (slot s of lane l at
// inputs[s · kMaxLanes + l]) with the attributes of vertices first + l of instance `instance`;
// gl_VertexID and gl_InstanceID are the draw's to fill.
using FetchVertices = void (*)(const void* context, std::size_t first, int count, int instance,
                               std::uint32_t* inputs);

struct ProgramDraw {
  const Program* program = nullptr;
  const std::uint32_t* vertex_uniforms = nullptr;    // the vertex stage's uniform slots
  const std::uint32_t* fragment_uniforms = nullptr;  // the fragment stage's
  const Textures* textures = nullptr;                // the texture units the samplers name
  FetchVertices fetch = nullptr;
  const void* fetch_context = nullptr;
  std::size_t vertex_count = 0;
  std::size_t first_vertex = 0;            // gl_VertexID of vertex 0
  std::span<const std::uint32_t> indices;  // none: vertices 0 … vertex_count − 1
  pipeline::Primitive primitive = pipeline::Primitive::kTriangles;
  std::optional<std::uint32_t> restart_index;
  int instances = 1;
  int base_instance = 0;
  // Points sized by the vertex shader's gl_PointSize (GL_VERTEX_PROGRAM_POINT_SIZE), within
  // [1, max_point_size]; else the renderer state's size. gl_PointCoord's t up from the bottom
  // (GL_POINT_SPRITE_COORD_ORIGIN GL_LOWER_LEFT) rather than down from the top.
  bool program_point_size = false;
  float max_point_size = 255;
  bool point_coord_lower_left = false;
  // Back faces take gl_BackColor and gl_BackSecondaryColor (GL_VERTEX_PROGRAM_TWO_SIDE).
  bool two_side = false;
  // The user clip planes on (bit i: GL_CLIP_PLANEi, alias GL_CLIP_DISTANCEi) and their
  // eye-space equations. A vertex shader writing gl_ClipDistance gives each plane's distances,
  // one writing gl_ClipVertex has it clipped by the equations; one writing neither has
  // gl_Position clipped by the renderer state's clip-space planes.
  unsigned clip_planes = 0;
  std::array<glm::vec4, 8> eye_planes{};
};

// Draws d into fb with the renderer's state. Throws what Renderer::draw throws for indices past
// the vertices.
void draw(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const ProgramDraw& d);

}  // namespace facet::glsl
