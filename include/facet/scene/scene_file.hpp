// The scene file (JSON; docs/scene-format.md): size, background, camera (perspective, ortho or
// explicit matrices), lights and the lighting model, and a tree of objects with meshes,
// transforms, colours, materials and shading.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "facet/scene/scene.hpp"

namespace facet::scene {

// "unlit", "flat", "gouraud" or "phong"; nullopt for anything else.
std::optional<Shading> parse_shading(std::string_view name);

// A size that replaces the file's before the camera's aspect ratio is derived from it.
struct SizeOverride {
  int width = 0, height = 0;  // 0: keep the file's
};

// Throws Error: kIo when a file cannot be read; kInput naming the file, the line (for JSON
// syntax) or the member path (such as objects[2].transform[0].rotate) and what was wrong.
Scene load_scene(const std::string& path, const SizeOverride& size = {});
// `base_dir` resolves relative mesh file names.
Scene parse_scene(std::string_view json, const std::string& name, const std::string& base_dir,
                  const SizeOverride& size = {});

}  // namespace facet::scene
