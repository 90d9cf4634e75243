// A scene as the hidden-surface methods take it (hsr module): every object's triangles through
// its camera into window space, coloured per vertex before visibility is decided — unlit: the
// vertex colour times the object's; flat: lit once per face, at its centroid with its face
// normal; Gouraud and Phong: lit at each vertex (per-pixel Phong is the pipeline's; here it is
// Gouraud). Fog and blending are the pipeline's too and are left out.
#pragma once

#include "facet/hsr/screen_polygon.hpp"
#include "facet/scene/scene.hpp"

namespace facet::scene {

hsr::HsrScene hsr_scene(const Scene& scene);

}  // namespace facet::scene
