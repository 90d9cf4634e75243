// Drawing a scene with the pipeline: each object's mesh through a vertex shader that applies
// projection · view · model, and the unlit fragment shader (vertex colour times object colour),
// with depth testing.
#pragma once

#include "facet/core/image.hpp"
#include "facet/scene/scene.hpp"

namespace facet::scene {

struct RenderOptions {
  int threads = -1;  // −1: the hardware's threads; 0: the calling thread only
  int samples = 1;   // multisampling: 1, 4 or 8 samples per pixel
};

ImageRgba8 render_scene(const Scene& scene, const RenderOptions& options = {});

}  // namespace facet::scene
