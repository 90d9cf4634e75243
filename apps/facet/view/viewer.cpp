// `facet view`'s viewer (viewer.hpp).
#include "view/viewer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/norm.hpp>

#include "commands/scene_input.hpp"
#include "facet/core/timing.hpp"
#include "facet/raster/canvas.hpp"
#include "facet/scene/scene_renderer.hpp"

namespace facet::cli {
namespace {

constexpr std::array<glm::vec4, 3> kBackgrounds = {glm::vec4{0, 0, 0, 1}, glm::vec4{1, 1, 1, 1},
                                                   glm::vec4{0.5f, 0.5f, 0.5f, 1}};
constexpr std::array<hsr::HsrMethod, 7> kMethods = {
    hsr::HsrMethod::kZBuffer, hsr::HsrMethod::kPainter, hsr::HsrMethod::kDepthSort,
    hsr::HsrMethod::kBsp,     hsr::HsrMethod::kWarnock, hsr::HsrMethod::kScanline,
    hsr::HsrMethod::kRayCast};

// A window point on the arcball's unit sphere: x right, y up, z towards the eye; a point
// outside the ball's circle on its rim.
glm::vec3 on_ball(glm::vec2 p, int width, int height) {
  const float r = 0.5f * static_cast<float>(std::min(width, height));
  glm::vec3 v{(p.x - 0.5f * static_cast<float>(width)) / r,
              (0.5f * static_cast<float>(height) - p.y) / r, 0};
  const float d = v.x * v.x + v.y * v.y;
  if (d > 1) return v / std::sqrt(d);
  v.z = std::sqrt(1 - d);
  return v;
}

const char* shading_name(scene::Shading s) {
  switch (s) {
    case scene::Shading::kUnlit:
      return "unlit";
    case scene::Shading::kFlat:
      return "flat";
    case scene::Shading::kGouraud:
      return "gouraud";
    case scene::Shading::kPhong:
      return "phong";
  }
  return "";
}

}  // namespace

Viewer::Viewer(scene::Scene scene, std::string name)
    : scene_(std::move(scene)), name_(std::move(name)) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const scene::Object& o : scene_.objects) {
    if (!o.mesh) continue;
    const glm::mat4 to_eye = scene_.camera.view * o.model;
    for (const glm::vec3& p : o.mesh->positions) {
      const glm::vec3 e = glm::vec3(to_eye * glm::vec4(p, 1));
      lo = glm::min(lo, e);
      hi = glm::max(hi, e);
    }
  }
  if (lo.x <= hi.x) {
    centre_ = (lo + hi) / 2.0f;
    radius_ = std::max(1e-3f, glm::length(hi - lo) / 2);
  }
}

glm::mat4 Viewer::view() const {
  const glm::mat4 about_centre = glm::translate(glm::mat4(1), centre_) *
                                 glm::mat4_cast(state_.rotation) *
                                 glm::translate(glm::mat4(1), -centre_);
  const glm::mat4 moved = glm::translate(glm::mat4(1), glm::vec3(state_.pan, state_.zoom));
  return moved * about_centre * scene_.camera.view;
}

glm::mat4 Viewer::projection(int width, int height) const {
  // The scene's projection, its width scaled for the window's shape.
  const float scene_aspect = static_cast<float>(scene_.width) / static_cast<float>(scene_.height);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  return glm::scale(glm::mat4(1), glm::vec3(scene_aspect / aspect, 1, 1)) *
         scene_.camera.projection;
}

ImageRgba8 Viewer::render(int width, int height, double& milliseconds) const {
  scene::Scene s = scene_;
  s.width = width;
  s.height = height;
  s.camera.view = view();
  s.camera.projection = projection(width, height);
  if (state_.background != 0)
    s.background = kBackgrounds[static_cast<std::size_t>(state_.background - 1)];
  if (state_.shading) {
    for (scene::Object& o : s.objects)
      if (!o.keep_shading) o.shading = *state_.shading;
  }
  ImageRgba8 image;
  milliseconds = 1e3 * seconds_of([&] {
                   image = state_.hsr ? hidden_surfaces(s, *state_.hsr, false, false)
                                      : scene::render_scene(s, {-1, state_.msaa});
                 });
  if (state_.wireframe) {
    // Every triangle's edges over the picture, through the same matrices.
    const glm::mat4 to_clip = s.camera.projection * s.camera.view;
    const Rgba8 ink = state_.background == 2 ? Rgba8{0, 0, 0, 255} : Rgba8{255, 255, 255, 255};
    for (const scene::Object& o : s.objects) {
      if (!o.mesh) continue;
      const glm::mat4 m = to_clip * o.model;
      std::vector<glm::dvec2> at(o.mesh->positions.size());
      std::vector<bool> in_front(at.size());
      for (std::size_t i = 0; i < at.size(); ++i) {
        const glm::vec4 c = m * glm::vec4(o.mesh->positions[i], 1);
        in_front[i] = c.w > 1e-6f;
        at[i] = {(c.x / c.w + 1) * 0.5 * width, (c.y / c.w + 1) * 0.5 * height};
      }
      const std::vector<std::uint32_t>& idx = o.mesh->indices;
      for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = idx[t + static_cast<std::size_t>(k)];
          const std::uint32_t b = idx[t + static_cast<std::size_t>((k + 1) % 3)];
          if (in_front[a] && in_front[b]) raster::draw_line(image, at[a], at[b], ink);
        }
      }
    }
  }
  return image;
}

void Viewer::drag_rotate(glm::vec2 a, glm::vec2 b, int width, int height) {
  const glm::vec3 p = on_ball(a, width, height), q = on_ball(b, width, height);
  const glm::vec3 axis = glm::cross(p, q);
  if (glm::length2(axis) < 1e-12f) return;
  const float angle = std::acos(std::clamp(glm::dot(p, q), -1.0f, 1.0f));
  state_.rotation = glm::normalize(glm::angleAxis(angle, glm::normalize(axis)) * state_.rotation);
}

void Viewer::drag_pan(glm::vec2 a, glm::vec2 b, int width, int height) {
  // A pixel of the window at the centre's depth.
  const float per_pixel = 2 * radius_ / static_cast<float>(std::min(width, height));
  state_.pan += glm::vec2(b.x - a.x, a.y - b.y) * per_pixel;
}

void Viewer::wheel(int notches) {
  state_.zoom += 0.1f * radius_ * static_cast<float>(notches);
}

void Viewer::reset() {
  const ViewerState kept = state_;
  state_ = ViewerState{};
  state_.shading = kept.shading;
  state_.wireframe = kept.wireframe;
  state_.hsr = kept.hsr;
  state_.msaa = kept.msaa;
  state_.background = kept.background;
}

bool Viewer::key(unsigned char key, const std::function<void()>& screenshot) {
  switch (key) {
    case '0':
      state_.shading.reset();
      return true;
    case '1':
    case '2':
    case '3':
    case '4':
      state_.shading = static_cast<scene::Shading>(key - '1');
      return true;
    case 'w':
      state_.wireframe = !state_.wireframe;
      return true;
    case 'h': {
      // The pipeline, then each hidden-surface method in turn.
      if (!state_.hsr) {
        state_.hsr = kMethods[0];
      } else {
        const auto it = std::find(kMethods.begin(), kMethods.end(), *state_.hsr);
        if (it + 1 == kMethods.end())
          state_.hsr.reset();
        else
          state_.hsr = *(it + 1);
      }
      return true;
    }
    case 'm':
      state_.msaa = state_.msaa == 1 ? 4 : state_.msaa == 4 ? 8 : 1;
      return true;
    case 'b':
      state_.background = (state_.background + 1) % 4;
      return true;
    case 'r':
      reset();
      return true;
    case '+':
    case '=':
      wheel(1);
      return true;
    case '-':
      wheel(-1);
      return true;
    case 's':
      screenshot();
      return true;
    default:
      return false;
  }
}

const char* Viewer::help() {
  return "Mouse: left drag turns the scene (a virtual trackball), middle drag or shift + left\n"
         "drag pans, the wheel zooms, the right button opens the menu.\n"
         "Keys: 1 unlit, 2 flat, 3 Gouraud, 4 Phong, 0 the scene's own shading; w wireframe;\n"
         "h the next visibility method (the pipeline's z-buffer, then painter, depth-sort, bsp,\n"
         "warnock, scanline, raycast); m multisampling 1, 4, 8; b background; + and - zoom;\n"
         "arrows turn; r resets the view; s writes a screenshot (its path printed); q or Esc\n"
         "quits. The title shows the frame's time.";
}

std::string Viewer::describe() const {
  std::ostringstream s;
  s << (state_.shading ? shading_name(*state_.shading) : "scene shading") << " · "
    << (state_.hsr ? std::string(hsr::to_string(*state_.hsr)) : std::string("pipeline"));
  if (!state_.hsr && state_.msaa > 1) s << " · msaa " << state_.msaa;
  if (state_.wireframe) s << " · wireframe";
  return s.str();
}

}  // namespace facet::cli
