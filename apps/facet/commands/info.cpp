// `facet info FILE...`: what each image file holds, as text or JSON.
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/image_file.hpp"

namespace facet::cli {

void add_info_command(CLI::App& app, Context& context) {
  struct Options {
    std::vector<std::string> files;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("info", "Print the size, format and channels of images");
  cmd->add_option("files", options->files, "PNG, PPM, PGM or PBM files")->required();
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      nlohmann::json all = nlohmann::json::array();
      for (const std::string& file : options->files) {
        const ImageFileInfo info = read_image_info(file);
        if (options->json) {
          all.push_back({{"file", file},
                         {"format", to_string(info.file_format)},
                         {"encoding", info.encoding},
                         {"width", info.width},
                         {"height", info.height},
                         {"channels", info.channels},
                         {"pixel_format", to_string(info.pixel_format)},
                         {"bit_depth", info.bit_depth},
                         {"maxval", info.maxval}});
          continue;
        }
        context.out << file << ": " << to_string(info.file_format) << " (" << info.encoding << "), "
                    << info.width << "x" << info.height << ", " << info.channels
                    << (info.channels == 1 ? " channel" : " channels") << " ("
                    << to_string(info.pixel_format) << "), " << info.bit_depth
                    << "-bit samples, maxval " << info.maxval << "\n";
      }
      if (options->json) print_json(context.out, options->files.size() == 1 ? all[0] : all);
    };
  });
}

}  // namespace facet::cli
