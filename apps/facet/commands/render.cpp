// `facet render [SCENE.json | MODEL.obj | MODEL.ply]`: renders a scene file, a model framed by a
// camera of its own, or (with no argument) the default scene, through the 3D pipeline.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "commands/scene_input.hpp"
#include "facet/core/any_image.hpp"
#include "facet/core/dither.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/core/timing.hpp"
#include "facet/hsr/hsr_renderer.hpp"
#include "facet/pipeline/convolution.hpp"
#include "facet/scene/scene_file.hpp"
#include "facet/scene/scene_renderer.hpp"

namespace facet::cli {
namespace {

// --dither: an ordered dither (size: Bayer's matrix), error diffusion (size 0) or a halftone.
struct Dither {
  bool halftone = false;
  int size = 0;
};

std::optional<Dither> parse_dither(const std::string& name, int levels) {
  if (levels < 2 || levels > 256) throw_invalid_argument("--levels", levels, "must be in [2, 256]");
  if (name.empty()) return std::nullopt;
  if (name == "floyd-steinberg") return Dither{};
  for (int n : {2, 4, 8, 16}) {
    if (name == str_cat("bayer", n)) return Dither{false, n};
  }
  for (int n : {2, 3, 4}) {
    if (name == str_cat("halftone", n)) return Dither{true, n};
  }
  throw_invalid_argument("--dither", name,
                         "must be bayer2, bayer4, bayer8, bayer16, floyd-steinberg, halftone2, "
                         "halftone3 or halftone4");
}

}  // namespace

void add_render_command(CLI::App& app, Context& context) {
  struct Options {
    std::string input;
    std::string output;
    std::string size;
    int threads = -1;
    int msaa = 1;
    std::string shading;
    int tessellation = 12;
    bool srgb = false;
    double gamma = 0;
    std::string dither;
    int levels = 2;
    std::string hsr;
    bool cull = false, show_subdivision = false;
    int passes = 0;
    bool jitter = false, motion_blur = false;
    double aperture = 0, focus = 0;
    std::string convolve;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "Render a 3D scene (JSON) or an OBJ model");
  cmd->add_option(
      "input", options->input,
      "a scene file (.json, docs/scene-format.md), a model (.obj, .ply), or teapot; default: "
      "the built-in scene (the Utah teapot)");
  cmd->add_option("-o,--output", options->output,
                  "output image (.png, .ppm, .pgm); default INPUT with .png, or default.png");
  cmd->add_option("--size", options->size, "image size WIDTHxHEIGHT (overrides the scene's)");
  cmd->add_option("--threads", options->threads,
                  "worker threads; 0 renders on the calling thread (default: all cores)");
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1 (default), 4 or 8");
  cmd->add_option("--shading", options->shading,
                  "shade every object unlit, flat, gouraud or phong (default: as the scene says)");
  cmd->add_option("--tessellation", options->tessellation,
                  "divisions per side of each teapot patch, 1 to 64 (default 12)");
  cmd->add_flag("--srgb", options->srgb, "encode the linear colours with the sRGB curve");
  cmd->add_option("--gamma", options->gamma, "encode the linear colours with v^(1/GAMMA)");
  cmd->add_option("--dither", options->dither,
                  "reduce the image to --levels per channel: bayer2, bayer4, bayer8, bayer16 "
                  "(ordered), floyd-steinberg; or halftone2, halftone3, halftone4 (a gray image "
                  "n times larger of n-by-n dot patterns)");
  cmd->add_option("--levels", options->levels, "levels per channel for --dither (default 2)");
  cmd->add_option("--hsr", options->hsr,
                  "decide visibility by zbuffer, painter, depth-sort, bsp, warnock, scanline or "
                  "raycast (the hsr module, one sample per pixel) instead of the pipeline");
  cmd->add_flag("--cull-back-faces", options->cull, "with --hsr: drop back faces first");
  cmd->add_flag("--show-subdivision", options->show_subdivision,
                "with --hsr warnock: outline the areas it decided");
  cmd->add_option("--passes", options->passes,
                  "accumulation-buffer passes, 2 to 256, for --jitter, --aperture and "
                  "--motion-blur (default 16 when one is given)");
  cmd->add_flag("--jitter", options->jitter,
                "antialias by accumulating passes jittered within each pixel");
  cmd->add_option("--aperture", options->aperture,
                  "depth of field: the lens diameter in scene units (with --focus)");
  cmd->add_option("--focus", options->focus, "depth of field: the eye distance in focus");
  cmd->add_flag("--motion-blur", options->motion_blur,
                "blur the objects that have a \"motion\" over the shutter's passes");
  cmd->add_option(
      "--convolve", options->convolve,
      "filter the image by convolution in the accumulation buffer: box3, gaussian3, "
      "gaussian5, sharpen, edges, emboss, or rows of weights like \"1,2,1;2,4,2;1,2,1\"");
  cmd->add_flag("--json", options->json,
                "print JSON instead of text (with render_ms, the time from the scene in memory to "
                "the image)");
  cmd->footer(
      "Example: facet render examples/scenes/cube.json -o cube.png --size 800x600\n"
      "         facet render examples/scenes/textures.json --jitter --aperture 0.4 --focus 8.5\n"
      "         facet render examples/scenes/cubes.json --hsr bsp -o bsp.png");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      if (options->threads < -1 || options->threads > 256)
        throw_invalid_argument("--threads", options->threads, "must be in [0, 256]");
      if (options->msaa != 1 && options->msaa != 4 && options->msaa != 8)
        throw_invalid_argument("--msaa", options->msaa, "must be 1, 4 or 8");
      std::string output = options->output;
      if (output.empty()) {
        output = options->input.empty()       ? "default.png"
                 : options->input == "teapot" ? "teapot.png"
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
      scene::RenderOptions render{options->threads, options->msaa};
      scene::Accumulation& accumulation = render.accumulation;
      accumulation.jitter = options->jitter;
      accumulation.motion_blur = options->motion_blur;
      if (options->aperture != 0 || options->focus != 0) {
        if (!(options->aperture > 0 && options->aperture <= 1e6))
          throw_invalid_argument("--aperture", options->aperture,
                                 "must be in (0, 1e6] with --focus");
        if (!(options->focus > 0 && options->focus <= 1e6))
          throw_invalid_argument("--focus", options->focus, "must be in (0, 1e6] with --aperture");
        accumulation.aperture = static_cast<float>(options->aperture);
        accumulation.focal_distance = static_cast<float>(options->focus);
      }
      const bool effect = options->jitter || options->motion_blur || options->aperture != 0;
      if (options->passes != 0 && !effect)
        throw_invalid_argument("--passes", options->passes,
                               "needs --jitter, --aperture or --motion-blur");
      if (options->passes != 0 && (options->passes < 2 || options->passes > 256))
        throw_invalid_argument("--passes", options->passes, "must be in [2, 256]");
      if (effect) accumulation.passes = options->passes != 0 ? options->passes : 16;
      if (!options->convolve.empty()) {
        render.convolution = pipeline::parse_kernel(options->convolve);
        if (!render.convolution)
          throw_invalid_argument("--convolve", options->convolve,
                                 "must be box3, gaussian3, gaussian5, sharpen, edges, emboss or "
                                 "rows of weights (odd sides up to 15) like 1,2,1;2,4,2;1,2,1");
      }
      if (options->srgb && options->gamma != 0)
        throw_invalid_argument("--gamma", options->gamma, "conflicts with --srgb");
      if (options->srgb) render.encoding = scene::OutputEncoding::kSrgb;
      std::optional<hsr::HsrMethod> method;
      if (!options->hsr.empty()) {
        method = hsr::parse_hsr_method(options->hsr);
        if (!method)
          throw_invalid_argument(
              "--hsr", options->hsr,
              "must be zbuffer, painter, depth-sort, bsp, warnock, scanline or raycast");
        if (options->msaa != 1 || options->srgb || options->gamma != 0 || effect ||
            render.convolution)
          throw_invalid_argument(
              "--hsr", options->hsr,
              "takes no --msaa, --srgb, --gamma, --convolve or accumulation passes");
      }
      if ((options->cull || options->show_subdivision) && !method)
        throw_invalid_argument(options->cull ? "--cull-back-faces" : "--show-subdivision", "",
                               "needs --hsr");
      if (options->show_subdivision && method != hsr::HsrMethod::kWarnock)
        throw_invalid_argument("--show-subdivision", "", "needs --hsr warnock");
      if (options->gamma != 0) {
        if (!(options->gamma > 0 && options->gamma <= 10))
          throw_invalid_argument("--gamma", options->gamma, "must be in (0, 10]");
        render.encoding = scene::OutputEncoding::kGamma;
        render.gamma = options->gamma;
      }
      const std::optional<Dither> dither = parse_dither(options->dither, options->levels);
      std::optional<Size> size;
      if (!options->size.empty()) size = parse_size(options->size, "--size");
      scene::Scene s = scene_from_input(options->input, size, options->tessellation);
      if (shading) {
        for (scene::Object& o : s.objects) {
          if (!o.keep_shading) o.shading = *shading;
        }
      }
      // The frame's time: from the scene in memory to the image, without reading the input
      // or encoding and writing the output.
      ImageRgba8 image;
      const double render_ms =
          1e3 * seconds_of([&] {
            image = method ? hidden_surfaces(s, *method, options->cull, options->show_subdivision)
                           : scene::render_scene(s, render);
          });
      AnyImage written;
      if (!dither)
        written = std::move(image);
      else if (dither->halftone)
        written = halftone(to_gray8(image), dither->size);
      else if (dither->size)
        written = ordered_dither(image, options->levels, dither->size);
      else
        written = floyd_steinberg(image, options->levels);
      write_image(output, written);
      if (options->json) {
        print_json(context.out, {{"output", output},
                                 {"width", width_of(written)},
                                 {"height", height_of(written)},
                                 {"objects", s.objects.size()},
                                 {"render_ms", render_ms}});
      } else {
        context.out << output << "\n";
      }
    };
  });
}

}  // namespace facet::cli
