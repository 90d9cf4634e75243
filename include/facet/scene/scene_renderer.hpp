// Drawing a scene with the pipeline, with depth testing: each object's mesh unlit (vertex colour
// times object colour, through projection · view · model) or lit by the built-in shaders
// (lit_shaders.hpp), fogged when the scene has fog. Opaque objects are drawn first; then the
// translucent ones, farthest first by the eye depth of their bounding box's centre, each one's
// triangles sorted back to front by their centroids, blended with (α, 1 − α) and without depth
// writes, so they hide nothing behind them and are hidden by what is in front.
//
// The pipeline's colours are linear; the image can be encoded for display with the sRGB curve or
// a gamma (then the framebuffer holds floats, so the encoding loses no precision).
#pragma once

#include <glm/vec2.hpp>

#include <memory>

#include "facet/core/image.hpp"
#include "facet/pipeline/convolution.hpp"
#include "facet/scene/scene.hpp"

namespace facet::scene {

enum class OutputEncoding { kLinear, kSrgb, kGamma };

// Multi-pass effects through the accumulation buffer (pipeline/accumulation_buffer.hpp): the
// scene is drawn `passes` times and each pass added with weight 1/passes. Every pass may move
// the projection by a sub-pixel offset (jittered antialiasing: the offsets stratified over the
// pixel), the eye across a lens of the given aperture keeping the plane at `focal_distance` in
// focus (depth of field: the texts' sheared frusta), and the moving objects to their place at
// that pass's shutter time (motion blur).
struct Accumulation {
  int passes = 1;  // 1 to 256
  bool jitter = false;
  float aperture = 0;        // lens diameter in eye units; 0: a pinhole
  float focal_distance = 1;  // eye distance of the plane in focus (> 0)
  bool motion_blur = false;
};

struct RenderOptions {
  int threads = -1;  // −1: the hardware's threads; 0: the calling thread only
  int samples = 1;   // multisampling: 1, 4 or 8 samples per pixel
  OutputEncoding encoding = OutputEncoding::kLinear;
  double gamma = 2.2;  // kGamma: each colour channel becomes v^(1/γ); γ in (0, 10]
  Accumulation accumulation;
  // The finished image filtered by convolution through the accumulation buffer
  // (pipeline/convolution.hpp), before the encoding.
  std::optional<pipeline::Kernel> convolution;
};

// The sub-pixel offset (in pixels, within (−½, ½)²) of pass i of n: the centres of a k × k grid
// when n = k², else the Halton (2, 3) sequence.
glm::vec2 jitter_offset(int i, int n) noexcept;
// The lens offset of pass i of n on the unit disc (Vogel's sunflower: even and unbiased).
glm::vec2 lens_offset(int i, int n) noexcept;
// The scene as pass i of n sees it: the camera jittered and moved across the lens, the moving
// objects at their shutter time (i + ½)/n.
Scene pass_scene(const Scene& scene, const Accumulation& a, int i);

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options = {});

// The scene seen from `center` in the six directions of a cube map's faces (90° views, each
// face's image oriented as GL's cube-map table reads it), `size` texels a side, mipmapped, with
// `exclude` (the object the map is for) left out and environments drawn as plain Phong. Throws
// kInvalidArgument for a size outside [4, 2048].
std::shared_ptr<pipeline::Texture> render_cube_map(const Scene& scene, glm::vec3 center, int size,
                                                   const Object* exclude = nullptr,
                                                   int threads = -1);

}  // namespace facet::scene
