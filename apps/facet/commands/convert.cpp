// `facet convert IN OUT`: reads any supported image and writes it in the format that OUT's
// extension names.
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "facet/core/image_file.hpp"

namespace facet::cli {

void add_convert_command(CLI::App& app, Context& context) {
  struct Options {
    std::string input;
    std::string output;
    bool plain = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert an image between PNG and PPM/PGM; the output's extension picks the format");
  cmd->add_option("input", options->input, "input image: PNG, PPM, PGM or PBM")->required();
  cmd->add_option("output", options->output, "output image: .png, .ppm, .pnm or .pgm")->required();
  cmd->add_flag("--plain", options->plain, "write plain (ASCII) Netpbm, P3 or P2, instead of raw");
  cmd->footer(
      "PPM output drops alpha; PGM output takes the Rec. 601 luma of colour images.\n"
      "Example: facet convert photo.png photo.ppm");
  cmd->callback([options, &context] {
    context.action = [options] {
      format_for_path(options->output);  // an unknown extension fails before any reading
      const AnyImage image = read_image(options->input);
      WriteOptions write;
      write.pnm_encoding = options->plain ? PnmEncoding::kPlain : PnmEncoding::kRaw;
      write_image(options->output, image, write);
    };
  });
}

}  // namespace facet::cli
