// Building the input of the hidden-surface methods: a mesh's triangles through a model-view-
// projection matrix, clipped to the view volume in homogeneous space by the pipeline's clipper,
// divided by w and mapped to the window (x, y in [0, width) × [0, height), depth (z + 1)/2).
#pragma once

#include <span>

#include <glm/mat4x4.hpp>

#include "facet/geom/mesh.hpp"
#include "facet/hsr/screen_polygon.hpp"

namespace facet::hsr {

// Appends the mesh's visible pieces to scene.triangles (a clipped triangle fanned from its first
// vertex). `colors`: one per vertex, or empty for the mesh's own colours (white without them).
void add_mesh(HsrScene& scene, const geom::Mesh& mesh, const glm::dmat4& mvp,
              std::span<const glm::dvec4> colors = {});

}  // namespace facet::hsr
