// `facet composite IN... -o OUT`: compositing in the accumulation buffer — the images added with
// weights at double precision (ACCUM each, then RETURN), so that a sum of many faint layers
// loses nothing to 8-bit rounding along the way; the result is clamped and rounded once.
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/any_image.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/pipeline/accumulation_buffer.hpp"
#include "facet/pipeline/framebuffer.hpp"

namespace facet::cli {

void add_composite_command(CLI::App& app, Context& context) {
  struct Options {
    std::vector<std::string> inputs;
    std::string output;
    std::vector<std::string> weights;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "composite",
      "Add images with weights in the accumulation buffer (high-precision compositing)");
  cmd->add_option("inputs", options->inputs, "two or more images of one size")->required();
  cmd->add_option("-o,--output", options->output, "output image (.png, .ppm, .pgm)")->required();
  cmd->add_option("--weights", options->weights,
                  "one weight per image, in [-16, 16] (default: 1/N each, the average)")
      ->delimiter(',');
  cmd->footer(
      "Each channel of the output is clamp(Σ weight_i · image_i) (alpha too).\n"
      "Example: facet composite a.png b.png c.png -o mean.png\n"
      "         facet composite scene.png glow.png --weights 1,0.5 -o lit.png");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      format_for_path(options->output);  // a bad extension fails before any reading
      const std::size_t n = options->inputs.size();
      if (n < 2) throw Error(ErrorKind::kInvalidArgument, "composite: needs two or more images");
      std::vector<double> weights(n, 1.0 / static_cast<double>(n));
      if (!options->weights.empty()) {
        weights = parse_numbers(options->weights, "--weights");
        if (weights.size() != n)
          throw_invalid_argument("--weights", weights.size(),
                                 str_cat("must give one weight for each of the ", n, " images"));
        for (const double w : weights)
          if (!(w >= -16 && w <= 16))
            throw_invalid_argument("--weights", w, "each must be in [-16, 16]");
      }
      std::unique_ptr<pipeline::AccumulationBuffer> sum;
      std::unique_ptr<pipeline::Framebuffer> fb;
      for (std::size_t i = 0; i < n; ++i) {
        const std::string& path = options->inputs[i];
        auto image = std::make_shared<ImageRgba8>(to_rgba8(ByteImageView(read_image(path))));
        if (!fb) {
          fb = std::make_unique<pipeline::Framebuffer>(image->width(), image->height());
          sum = std::make_unique<pipeline::AccumulationBuffer>(image->width(), image->height());
          sum->clear(glm::dvec4(0));
        } else if (image->width() != fb->width() || image->height() != fb->height()) {
          throw Error(ErrorKind::kInput,
                      str_cat(path, ": ", image->width(), "x", image->height(), ", but ",
                              options->inputs[0], " is ", fb->width(), "x", fb->height()));
        }
        fb->attach_color(0, image);
        sum->apply(pipeline::AccumOp::kAccum, static_cast<float>(weights[i]), *fb);
      }
      auto out = std::make_shared<ImageRgba8>(fb->width(), fb->height());
      fb->attach_color(0, out);
      sum->apply(pipeline::AccumOp::kReturn, 1, *fb);
      write_image(options->output, ByteImageView(*out));
      context.out << options->output << "\n";
    };
  });
}

}  // namespace facet::cli
