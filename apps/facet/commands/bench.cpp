// `facet bench triangles`: the pipeline's throughput on a repeatable triangle workload.
// `facet bench hsr`: the hidden-surface methods' time against the polygon count.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "bench/hsr_bench.hpp"
#include "bench/triangle_bench.hpp"
#include "commands/command.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/core/image_limits.hpp"
#include "facet/core/thread_pool.hpp"

namespace facet::cli {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// The growth the texts lead one to expect on this workload (constant covered area).
const char* expected_growth(hsr::HsrMethod m) {
  switch (m) {
    case hsr::HsrMethod::kZBuffer:
      return "n (fill fixed)";
    case hsr::HsrMethod::kPainter:
      return "n log n";
    case hsr::HsrMethod::kDepthSort:
      return "n log n .. n^2";
    case hsr::HsrMethod::kBsp:
      return "n log n .. n^2 (splits)";
    case hsr::HsrMethod::kWarnock:
      return "n (edges to pixels)";
    case hsr::HsrMethod::kScanline:
      return "n + rows x active";
    case hsr::HsrMethod::kRayCast:
      return "n log n + pixels log n";
  }
  return "";
}

void add_bench_hsr(CLI::App* bench, Context& context) {
  struct Options {
    std::string counts = "100,1000,10000,100000";
    std::string methods = "zbuffer,painter,depth-sort,bsp,warnock,scanline,raycast";
    int width = 640, height = 480, repeats = 1;
    double budget = 60;
    std::string chart;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      bench->add_subcommand("hsr", "Time each hidden-surface method against the polygon count");
  cmd->add_option("--counts", o->counts, "polygon counts (default 100,1000,10000,100000)");
  cmd->add_option("--methods", o->methods, "methods to time (default: all seven)");
  cmd->add_option("--width", o->width, "frame width (default 640)");
  cmd->add_option("--height", o->height, "frame height (default 480)");
  cmd->add_option("--repeats", o->repeats, "runs per measurement, the best kept (default 1)");
  cmd->add_option("--budget", o->budget,
                  "skip larger counts for a method once a run takes longer (seconds, default 60)");
  cmd->add_option("--chart", o->chart, "also draw the timings as a log-log chart (.png)");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer("Example: facet bench hsr --counts 100,1000,10000 --chart docs/images/hsr-bench.png");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      std::vector<int> counts;
      for (double v : parse_numbers({o->counts}, "--counts")) {
        if (v != std::floor(v) || v < 1 || v > 1000000)
          throw_invalid_argument("--counts", v, "must be whole, 1 to 1000000");
        counts.push_back(static_cast<int>(v));
      }
      std::sort(counts.begin(), counts.end());
      std::vector<hsr::HsrMethod> methods;
      for (const std::string& name : split_list(o->methods)) {
        const auto m = hsr::parse_hsr_method(name);
        if (!m)
          throw_invalid_argument(
              "--methods", name,
              "is not a method (zbuffer, painter, depth-sort, bsp, warnock, scanline, raycast)");
        methods.push_back(*m);
      }
      check_image_size(o->width, o->height, {}, "frame");
      if (o->repeats < 1 || o->repeats > 100)
        throw_invalid_argument("--repeats", o->repeats, "must be in [1, 100]");
      if (!o->chart.empty()) format_for_path(o->chart);
      const bench::HsrTimings t =
          bench::time_hsr(counts, methods, o->width, o->height, o->repeats, o->budget);
      if (!o->chart.empty()) write_image(o->chart, bench::hsr_chart(t));
      if (o->json) {
        nlohmann::json rows = nlohmann::json::array();
        for (std::size_t m = 0; m < methods.size(); ++m) {
          nlohmann::json seconds = nlohmann::json::array();
          for (const auto& s : t.seconds[m])
            seconds.push_back(s ? nlohmann::json(*s) : nlohmann::json());
          const auto k = bench::growth_exponent(counts, t.seconds[m]);
          rows.push_back({{"method", std::string(hsr::to_string(methods[m]))},
                          {"seconds", seconds},
                          {"growth_exponent", k ? nlohmann::json(*k) : nlohmann::json()},
                          {"expected", expected_growth(methods[m])}});
        }
        print_json(
            context.out,
            {{"counts", counts}, {"width", o->width}, {"height", o->height}, {"methods", rows}});
        return;
      }
      std::ostream& out = context.out;
      char cell[64];
      out << "random triangles covering " << o->width << "x" << o->height
          << " three deep; ms per frame\n";
      std::snprintf(cell, sizeof cell, "%-11s", "method");
      out << cell;
      for (int n : counts) {
        std::snprintf(cell, sizeof cell, "%12d", n);
        out << cell;
      }
      out << "   growth (measured, expected)\n";
      for (std::size_t m = 0; m < methods.size(); ++m) {
        std::snprintf(cell, sizeof cell, "%-11s", std::string(hsr::to_string(methods[m])).c_str());
        out << cell;
        for (const auto& s : t.seconds[m]) {
          if (s) {
            std::snprintf(cell, sizeof cell, "%12.2f", *s * 1e3);
          } else {
            std::snprintf(cell, sizeof cell, "%12s", "-");
          }
          out << cell;
        }
        const auto k = bench::growth_exponent(counts, t.seconds[m]);
        if (k) {
          std::snprintf(cell, sizeof cell, "   n^%.2f", *k);
          out << cell;
        } else {
          out << "   -";
        }
        out << ", " << expected_growth(methods[m]) << "\n";
      }
      if (!o->chart.empty()) out << o->chart << "\n";
    };
  });
}

}  // namespace

void add_bench_command(CLI::App& app, Context& context) {
  CLI::App* bench = app.add_subcommand("bench", "Measure Facet's speed");
  bench->require_subcommand(1);
  add_bench_hsr(bench, context);
  struct Options {
    bench::TriangleWorkload workload;
    int threads = -1;
    int frames = 10;
    std::string shading = "gouraud";
    int lights = 4;
    std::string texture;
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
  cmd->add_option("--texture", options->texture,
                  "modulate the colours by a 256x256 texture, 1.5 texels per pixel: nearest, "
                  "bilinear or trilinear (flat and gouraud only)");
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
      bench::BenchShader shader{*shading, options->lights, std::nullopt};
      if (!options->texture.empty()) {
        shader.texture = bench::bench_sampler(options->texture);
        if (!shader.texture)
          throw_invalid_argument("--texture", options->texture,
                                 "must be nearest, bilinear or trilinear");
        if (*shading == bench::BenchShading::kPhong)
          throw_invalid_argument("--texture", options->texture,
                                 "goes with flat or gouraud shading");
      }
      const int threads = options->threads < 0 ? ThreadPool::hardware_threads() : options->threads;
      const bench::TriangleTiming t =
          bench::time_facet_triangles(w, threads, options->frames, shader);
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
                    {"texture", options->texture.empty() ? "none" : options->texture},
                    {"lights", *shading == bench::BenchShading::kPhong ? options->lights : 0}});
      } else {
        context.out << w.count << " triangles (legs " << w.leg << " px) at " << w.width << "x"
                    << w.height << ", " << threads << " threads, " << options->shading
                    << (*shading == bench::BenchShading::kPhong
                            ? str_cat(" with ", options->lights, " lights")
                            : std::string())
                    << (options->texture.empty() ? std::string()
                                                 : str_cat(", ", options->texture, " texture"))
                    << ": " << t.seconds_per_frame * 1e3 << " ms per frame, " << t.mtris_per_second
                    << " M triangles/s\n";
      }
    };
  });
}

}  // namespace facet::cli
