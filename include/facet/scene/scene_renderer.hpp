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

#include "facet/core/image.hpp"
#include "facet/scene/scene.hpp"

namespace facet::scene {

enum class OutputEncoding { kLinear, kSrgb, kGamma };

struct RenderOptions {
  int threads = -1;  // −1: the hardware's threads; 0: the calling thread only
  int samples = 1;   // multisampling: 1, 4 or 8 samples per pixel
  OutputEncoding encoding = OutputEncoding::kLinear;
  double gamma = 2.2;  // kGamma: each colour channel becomes v^(1/γ); γ in (0, 10]
};

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options = {});

}  // namespace facet::scene
