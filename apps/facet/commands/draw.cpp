// `facet draw SCRIPT -o OUT.png`: runs a draw-language script (docs/draw-language.md) and writes
// the picture.
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "draw/script.hpp"
#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"
#include "facet/core/image_file.hpp"

namespace facet::cli {

void add_draw_command(CLI::App& app, Context& context) {
  struct Options {
    std::string script;
    std::string output;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("draw", "Draw a 2D picture from a script of commands");
  cmd->add_option("script", options->script, "the script file ('-' reads standard input)")
      ->required();
  cmd->add_option("-o,--output", options->output,
                  "output image (.png, .ppm, .pgm); default SCRIPT with .png");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer(
      "The language is described in docs/draw-language.md.\n"
      "Example: facet draw examples/draw/showcase.draw -o showcase.png");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      const bool stdin_script = options->script == "-";
      std::string output = options->output;
      if (output.empty()) {
        if (stdin_script) throw_invalid_argument("--output", "", "is required when reading stdin");
        output = std::filesystem::path(options->script).filename().replace_extension(".png");
      }
      format_for_path(output);  // fail on a bad extension before drawing
      std::string source;
      if (stdin_script) {
        source.assign(std::istreambuf_iterator<char>(std::cin), {});
      } else {
        const std::vector<std::uint8_t> bytes = read_file(options->script, 64ULL << 20);
        source.assign(bytes.begin(), bytes.end());
      }
      const draw::DrawResult result =
          draw::run_script(source, stdin_script ? "<stdin>" : options->script);
      write_image(output, result.image);
      if (options->json) {
        print_json(context.out, {{"output", output},
                                 {"width", result.image.width()},
                                 {"height", result.image.height()},
                                 {"commands", result.commands}});
      } else {
        context.out << output << "\n";
      }
    };
  });
}

}  // namespace facet::cli
