// `facet bench triangles`: the pipeline's throughput on a repeatable triangle workload.
#include <memory>
#include <optional>
#include <string>

#include "bench/triangle_bench.hpp"
#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_limits.hpp"
#include "facet/core/thread_pool.hpp"

namespace facet::cli {

void add_bench_command(CLI::App& app, Context& context) {
  CLI::App* bench = app.add_subcommand("bench", "Measure Facet's speed");
  bench->require_subcommand(1);
  struct Options {
    bench::TriangleWorkload workload;
    int threads = -1;
    int frames = 10;
    std::string shading = "gouraud";
    int lights = 4;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = bench->add_subcommand("triangles", "Draw N random triangles per frame");
  cmd->add_option("--count", options->workload.count, "triangles per frame (default 100000)");
  cmd->add_option("--size", options->workload.leg, "leg length in pixels (default 10)");
  cmd->add_option("--width", options->workload.width, "frame width (default 1920)");
  cmd->add_option("--height", options->workload.height, "frame height (default 1080)");
  cmd->add_option("--threads", options->threads, "worker threads (default: all cores; 0: none)");
  cmd->add_option("--frames", options->frames, "frames to time (default 10)");
  cmd->add_option("--shading", options->shading,
                  "flat, gouraud (default; both interpolate vertex colours) or phong (lit per "
                  "fragment)");
  cmd->add_option("--lights", options->lights, "point lights for phong, 1 to 8 (default 4)");
  cmd->add_flag("--json", options->json, "print JSON instead of text");
  cmd->footer("Example: facet bench triangles --count 100000 --size 10 --threads 2 --frames 20");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      const bench::TriangleWorkload& w = options->workload;
      if (w.count < 1 || w.count > 10000000)
        throw_invalid_argument("--count", w.count, "must be in [1, 10000000]");
      if (!(w.leg >= 0.1 && w.leg <= 4096))
        throw_invalid_argument("--size", w.leg, "must be in [0.1, 4096] pixels");
      check_image_size(w.width, w.height, {}, "frame");
      if (options->frames < 1 || options->frames > 100000)
        throw_invalid_argument("--frames", options->frames, "must be in [1, 100000]");
      if (options->threads < -1 || options->threads > 256)
        throw_invalid_argument("--threads", options->threads, "must be in [0, 256]");
      const std::optional<bench::BenchShading> shading =
          bench::parse_bench_shading(options->shading);
      if (!shading)
        throw_invalid_argument("--shading", options->shading, "must be flat, gouraud or phong");
      if (options->lights < 1 || options->lights > 8)
        throw_invalid_argument("--lights", options->lights, "must be in [1, 8]");
      const int threads = options->threads < 0 ? ThreadPool::hardware_threads() : options->threads;
      const bench::TriangleTiming t =
          bench::time_facet_triangles(w, threads, options->frames, {*shading, options->lights});
      if (options->json) {
        print_json(context.out,
                   {{"seconds_per_frame", t.seconds_per_frame},
                    {"mtris_per_second", t.mtris_per_second},
                    {"threads", threads},
                    {"count", w.count},
                    {"size", w.leg},
                    {"width", w.width},
                    {"height", w.height},
                    {"frames", options->frames},
                    {"shading", options->shading},
                    {"lights", *shading == bench::BenchShading::kPhong ? options->lights : 0}});
      } else {
        context.out << w.count << " triangles (legs " << w.leg << " px) at " << w.width << "x"
                    << w.height << ", " << threads << " threads, " << options->shading
                    << (*shading == bench::BenchShading::kPhong
                            ? str_cat(" with ", options->lights, " lights")
                            : std::string())
                    << ": " << t.seconds_per_frame * 1e3 << " ms per frame, " << t.mtris_per_second
                    << " M triangles/s\n";
      }
    };
  });
}

}  // namespace facet::cli
