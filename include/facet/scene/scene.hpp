// Scene — what `facet render` draws: an image size and background, a camera (view and
// projection matrices), and objects, each a mesh with a model matrix, a colour and a shading
// mode. A scene file's node hierarchy arrives here flattened, every object carrying the product
// of its ancestors' transforms.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::scene {

enum class Shading { kUnlit };

struct Camera {
  glm::mat4 view{1};
  glm::mat4 projection{1};
};

struct Object {
  std::shared_ptr<const geom::Mesh> mesh;
  glm::mat4 model{1};
  glm::vec4 color{1, 1, 1, 1};  // multiplies the vertex colours (white when the mesh has none)
  Shading shading = Shading::kUnlit;
};

struct Scene {
  int width = 640, height = 480;
  glm::vec4 background{0, 0, 0, 1};
  Camera camera;
  std::vector<Object> objects;
};

// The default scene of `facet render` and `make run`: the colour cube of the texts, turned to
// show three faces, beside the 3D Sierpinski gasket.
Scene default_scene(int width = 960, int height = 540);

// A scene that frames a model: a perspective camera looking at its bounding box's centre from
// the front and a little above, at a distance that fits the box in view.
Scene scene_for_mesh(std::shared_ptr<const geom::Mesh> mesh, int width, int height);

}  // namespace facet::scene
