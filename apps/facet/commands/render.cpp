// `facet render [SCENE.json | MODEL.obj]`: renders a scene file, a model framed by a camera of
// its own, or (with no argument) the default scene, through the 3D pipeline.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/geom/obj_reader.hpp"
#include "facet/scene/scene_file.hpp"
#include "facet/scene/scene_renderer.hpp"

namespace facet::cli {

void add_render_command(CLI::App& app, Context& context) {
  struct Options {
    std::string input;
    std::string output;
    std::string size;
    int threads = -1;
    int msaa = 1;
    std::string shading;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "Render a 3D scene (JSON) or an OBJ model");
  cmd->add_option("input", options->input,
                  "a scene file (.json, docs/scene-format.md) or a model (.obj); default: the "
                  "built-in scene (the colour cube and the Sierpinski gasket)");
  cmd->add_option("-o,--output", options->output,
                  "output image (.png, .ppm, .pgm); default INPUT with .png, or default.png");
  cmd->add_option("--size", options->size, "image size WIDTHxHEIGHT (overrides the scene's)");
  cmd->add_option("--threads", options->threads,
                  "worker threads; 0 renders on the calling thread (default: all cores)");
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1 (default), 4 or 8");
  cmd->add_option("--shading", options->shading,
                  "shade every object unlit, flat, gouraud or phong (default: as the scene says)");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer("Example: facet render examples/scenes/cube.json -o cube.png --size 800x600");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      if (options->threads < -1 || options->threads > 256)
        throw_invalid_argument("--threads", options->threads, "must be in [0, 256]");
      if (options->msaa != 1 && options->msaa != 4 && options->msaa != 8)
        throw_invalid_argument("--msaa", options->msaa, "must be 1, 4 or 8");
      std::string output = options->output;
      if (output.empty()) {
        output = options->input.empty() ? "default.png"
                                        : std::filesystem::path(options->input)
                                              .filename()
                                              .replace_extension(".png")
                                              .string();
      }
      format_for_path(output);  // fail on a bad extension before rendering
      std::optional<scene::Shading> shading;
      if (!options->shading.empty()) {
        shading = scene::parse_shading(options->shading);
        if (!shading) {
          throw_invalid_argument("--shading", options->shading,
                                 "must be unlit, flat, gouraud or phong");
        }
      }
      std::optional<Size> size;
      if (!options->size.empty()) size = parse_size(options->size, "--size");
      scene::Scene s;
      const std::string ext = std::filesystem::path(options->input).extension().string();
      if (options->input.empty()) {
        s = size ? scene::default_scene(size->width, size->height) : scene::default_scene();
      } else if (ext == ".obj" || ext == ".OBJ") {
        auto mesh = std::make_shared<const geom::Mesh>(geom::read_obj(options->input));
        mesh->validate();
        s = scene::scene_for_mesh(mesh, size ? size->width : 960, size ? size->height : 720);
      } else {
        s = scene::load_scene(options->input, size ? scene::SizeOverride{size->width, size->height}
                                                   : scene::SizeOverride{});
      }
      if (shading) {
        for (scene::Object& o : s.objects) o.shading = *shading;
      }
      const ImageRgba8 image = scene::render_scene(s, {options->threads, options->msaa});
      write_image(output, image);
      if (options->json) {
        print_json(context.out, {{"output", output},
                                 {"width", image.width()},
                                 {"height", image.height()},
                                 {"objects", s.objects.size()}});
      } else {
        context.out << output << "\n";
      }
    };
  });
}

}  // namespace facet::cli
