// What `facet render` and `facet view` share (scene_input.hpp).
#include "commands/scene_input.hpp"

#include <memory>
#include <utility>

#include "facet/core/error.hpp"
#include "facet/geom/mesh_file.hpp"
#include "facet/hsr/back_face.hpp"
#include "facet/hsr/warnock.hpp"
#include "facet/scene/hsr_scene.hpp"
#include "facet/scene/scene_file.hpp"

namespace facet::cli {

scene::Scene scene_from_input(const std::string& input, const std::optional<Size>& size,
                              int tessellation) {
  if (tessellation < 1 || tessellation > 64)
    throw_invalid_argument("--tessellation", tessellation, "must be in [1, 64]");
  if (input.empty() || input == "teapot")
    return scene::default_scene(size ? size->width : 960, size ? size->height : 540, tessellation);
  if (geom::is_mesh_path(input)) {
    auto mesh = std::make_shared<const geom::Mesh>(geom::read_mesh(input));
    mesh->validate();
    return scene::scene_for_mesh(mesh, size ? size->width : 960, size ? size->height : 720);
  }
  return scene::load_scene(
      input, size ? scene::SizeOverride{size->width, size->height} : scene::SizeOverride{});
}

ImageRgba8 hidden_surfaces(const scene::Scene& s, hsr::HsrMethod method, bool cull,
                           bool show_subdivision) {
  hsr::HsrScene h = scene::hsr_scene(s);
  if (cull) h = hsr::cull_back_faces(h);
  if (!show_subdivision) return hsr::render_hsr(h, method);
  const hsr::PolygonSet set = hsr::polygons_of(h);
  hsr::WarnockResult r = hsr::render_warnock(h, set, true);
  hsr::draw_subdivision(r.image, r.areas);
  return std::move(r.image);
}

}  // namespace facet::cli
