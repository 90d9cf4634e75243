// `facet demo [NAME]`: renders one of the built-in demo pictures to an image file.
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "demos/demo.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"

namespace facet::cli {

void add_demo_command(CLI::App& app, Context& context) {
  struct Options {
    std::string name;
    std::string output;
    std::string size;
    int threads = -1;
    bool list = false;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("demo", "Render a built-in demo picture");
  cmd->add_option("name", options->name,
                  std::string("which demo (default ") + std::string(demos::default_demo().name) +
                      "; see --list)");
  cmd->add_option("-o,--output", options->output,
                  "output image (.png, .ppm, .pgm); default NAME.png");
  cmd->add_option("--size", options->size, "image size WIDTHxHEIGHT (default: the demo's own)");
  cmd->add_option("--threads", options->threads,
                  "worker threads; 0 renders on the calling thread (default: all cores)");
  cmd->add_flag("--list", options->list, "list the demos and exit");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer("Example: facet demo color-plate -o plate.png --size 1920x720");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      if (options->list) {
        nlohmann::json list = nlohmann::json::array();
        for (const demos::Demo& d : demos::all_demos()) {
          if (options->json) {
            list.push_back({{"name", d.name},
                            {"description", d.description},
                            {"width", d.default_width},
                            {"height", d.default_height}});
          } else {
            context.out << d.name << "  " << d.description << " (" << d.default_width << "x"
                        << d.default_height << ")\n";
          }
        }
        if (options->json) print_json(context.out, list);
        return;
      }
      const demos::Demo* demo =
          options->name.empty() ? &demos::default_demo() : demos::find_demo(options->name);
      if (demo == nullptr) {
        throw_invalid_argument("demo", options->name, "no such demo (see facet demo --list)");
      }
      Size size{demo->default_width, demo->default_height};
      if (!options->size.empty()) size = parse_size(options->size, "--size");
      const std::string output =
          options->output.empty() ? std::string(demo->name) + ".png" : options->output;
      format_for_path(output);  // fail on a bad extension before rendering
      if (options->threads < -1 || options->threads > 256) {
        throw_invalid_argument("--threads", options->threads, "must be in [0, 256]");
      }
      ThreadPool pool(options->threads < 0 ? ThreadPool::hardware_threads() : options->threads);
      const ImageRgba8 image = demo->render(size.width, size.height, pool);
      write_image(output, image);
      if (options->json) {
        print_json(context.out, {{"demo", demo->name},
                                 {"output", output},
                                 {"width", size.width},
                                 {"height", size.height}});
      } else {
        context.out << output << "\n";
      }
    };
  });
}

}  // namespace facet::cli
