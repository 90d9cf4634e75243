// `facet view`'s viewer: a scene drawn by Facet's renderer (the pipeline, or a hidden-surface
// method) into a GLUT window, turned with a virtual trackball, zoomed and panned, its shading,
// visibility method, multisampling and background changed by keys and a right-button menu.
//
// The trackball is Shoemaker's arcball (the texts' virtual trackball): a drag from p to q
// rotates by the angle between the points over the window's sphere, about p × q, in eye space,
// about the centre of the scene's bounding box. The view matrix is then
//
//   V = T(pan, −zoom) · T(c) · R · T(−c) · V₀,   c the centre in V₀'s eye space,
//
// V₀ the scene's own camera, so that the first frame is exactly what `facet render` draws.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "facet/core/image.hpp"
#include "facet/hsr/hsr_renderer.hpp"
#include "facet/scene/scene.hpp"

namespace facet::cli {

struct ViewerState {
  glm::quat rotation{1, 0, 0, 0};         // R, in eye space
  glm::vec2 pan{0, 0};                    // eye units
  float zoom = 0;                         // eye units towards the centre
  std::optional<scene::Shading> shading;  // every object's (none: the scene's own)
  bool wireframe = false;                 // the triangles' edges over the picture
  std::optional<hsr::HsrMethod> hsr;      // none: the pipeline
  int msaa = 1;                           // 1, 4 or 8
  int background = 0;                     // 0: the scene's; then black, white, grey
};

class Viewer {
 public:
  Viewer(scene::Scene scene, std::string name);

  const ViewerState& state() const noexcept { return state_; }
  ViewerState& state() noexcept { return state_; }

  // The scene at the window's size as the state turns it, and the frame's time.
  ImageRgba8 render(int width, int height, double& milliseconds) const;
  // The view matrix V (above) and the projection for a window of this size.
  glm::mat4 view() const;
  glm::mat4 projection(int width, int height) const;
  const scene::Scene& scene() const noexcept { return scene_; }

  // The arcball: a drag from a to b, in window pixels (y down) of a width × height window.
  void drag_rotate(glm::vec2 a, glm::vec2 b, int width, int height);
  void drag_pan(glm::vec2 a, glm::vec2 b, int width, int height);
  void wheel(int notches);
  void reset();

  // A key's action; false for a key that has none. `screenshot` writes the last picture.
  bool key(unsigned char key, const std::function<void()>& screenshot);
  // The help: every key and what the mouse does.
  static const char* help();
  const std::string& name() const noexcept { return name_; }
  std::string describe() const;  // "gouraud · zbuffer · msaa 4" for the title

 private:
  scene::Scene scene_;
  std::string name_;
  glm::vec3 centre_{0};  // the bounding box's centre, in V₀'s eye space
  float radius_ = 1;     // half its diagonal
  ViewerState state_;
};

}  // namespace facet::cli
