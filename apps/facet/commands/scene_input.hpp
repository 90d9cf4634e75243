// What `facet render` and `facet view` share: the scene an input names, and a scene drawn by
// one of the hidden-surface methods instead of the pipeline.
#pragma once

#include <optional>
#include <string>

#include "commands/options.hpp"
#include "facet/core/image.hpp"
#include "facet/hsr/hsr_renderer.hpp"
#include "facet/scene/scene.hpp"

namespace facet::cli {

// A scene file (.json), a model (.obj, .ply) framed by a camera of its own, or, for "" and
// "teapot", the default scene; at `size` where given (a model's default 960 × 720, the
// default scene's 960 × 540), the teapot's patches divided `tessellation` times a side.
scene::Scene scene_from_input(const std::string& input, const std::optional<Size>& size,
                              int tessellation);

// The scene through one of the hidden-surface methods: back faces dropped first (`cull`),
// Warnock's areas outlined (`show_subdivision`).
ImageRgba8 hidden_surfaces(const scene::Scene& s, hsr::HsrMethod method, bool cull,
                           bool show_subdivision);

}  // namespace facet::cli
