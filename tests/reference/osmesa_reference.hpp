// Mesa's OSMesa (llvmpipe) as an oracle for the 3D pipeline: triangles given in window
// coordinates, and lit meshes, drawn with GL 1.x vertex arrays into an RGBA image with row 0 at
// the bottom.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include <glm/mat4x4.hpp>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/image.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "facet/shading/fog.hpp"
#include "facet/shading/light.hpp"
#include "facet/shading/lighting.hpp"
#include "facet/shading/material.hpp"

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

// A mesh lit by GL's fixed-function lighting (one material for both sides, lights already in eye
// coordinates), drawn with the depth test, smooth or flat.
struct OsmesaLitScene {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;
  std::span<const std::uint32_t> indices;
  glm::mat4 projection{1}, modelview{1};
  std::span<const shading::Light> lights;  // at most 8
  shading::Material material;
  shading::LightingModel model;  // its reflection model must be Blinn–Phong, GL's
  bool flat = false;
  std::optional<shading::Fog> fog;                  // GL_FOG with GL_FOG_HINT GL_NICEST
  std::span<const glm::vec2> texcoords;             // with `texture`: one per position
  const struct OsmesaTexturing* texture = nullptr;  // one unit applied to the lit colour
};

// Triangles in clip coordinates (identity matrices) with texture coordinates (s, t, r, q) and a
// colour, textured by one unit with GL's fixed function.
struct OsmesaTexturedVertex {
  glm::vec4 position;  // clip space
  glm::vec4 texcoord{0, 0, 0, 1};
  glm::vec4 color{1, 1, 1, 1};
};

struct OsmesaTexturing {
  const pipeline::Texture* texture = nullptr;  // every stored level (and face) is uploaded
  pipeline::Sampler sampler;
  pipeline::TextureFunction function = pipeline::TextureFunction::kModulate;
  glm::vec4 env_color{0, 0, 0, 0};
};

// Creates, binds, fills and enables the unit's texture in the current context; returns its name.
unsigned bind_osmesa_texture(const OsmesaTexturing& texturing);

ImageRgba8 osmesa_textured(int width, int height, std::span<const OsmesaTexturedVertex> vertices,
                           const OsmesaTexturing& texturing, glm::vec4 clear_color);

// The mipmap levels Mesa generates (GL_GENERATE_MIPMAP) from a 2D texture's level 0, read back
// as floats.
std::vector<pipeline::TextureLevel> osmesa_generated_mipmaps(const pipeline::Texture& texture);

// Facet's lighting equation (lighting.hpp: directional, point and spot lights, either reflection
// model, a local or infinite viewer) per fragment as a GLSL 1.20 program, made current in the
// calling thread's OSMesa context, with vertex attribute 0 the positions and 1 the normals.
struct OsmesaPhongInputs {
  const void* positions = nullptr;
  int position_stride = 0;  // bytes; 0: tightly packed vec3s
  const void* normals = nullptr;
  int normal_stride = 0;
  glm::mat4 projection{1}, modelview{1};
  glm::mat3 normal_matrix{1};
  shading::SurfaceLighting lighting;  // 1 to 8 lights
};
void use_osmesa_phong(const OsmesaPhongInputs& inputs);

// Makes an RGBA context with a 24-bit depth buffer over a w × h image (llvmpipe on the calling
// thread), calls draw() in it and returns the image. Throws Error (kIo) when no context can be
// made.
ImageRgba8 render_in_osmesa(int width, int height, const std::function<void()>& draw);

// Throw Error (kIo) when no OSMesa context can be made.
ImageRgba8 osmesa_triangles(int width, int height, std::span<const OsmesaVertex> vertices,
                            glm::vec4 clear_color, const OsmesaOptions& options = {});
ImageRgba8 osmesa_lit(int width, int height, const OsmesaLitScene& scene, glm::vec4 clear_color);
// The same scene through the GLSL program above (fog is not applied).
ImageRgba8 osmesa_phong(int width, int height, const OsmesaLitScene& scene, glm::vec4 clear_color);

}  // namespace facet::reference
