// `facet render` and `facet bench triangles` from the command line, and the golden pictures of
// the default scene and examples/scenes.
#include <filesystem>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "facet/scene/scene_file.hpp"
#include "facet/scene/scene_renderer.hpp"
#include "support/golden.hpp"
#include "support/temp_dir.hpp"

namespace facet::cli {
namespace {

// Runs the CLI with --json at the end and parses what it printed.
nlohmann::json json_of(std::vector<std::string> args) {
  args.push_back("--json");
  std::ostringstream out, err;
  const int status = run(args, out, err);
  EXPECT_EQ(status, kExitOk) << err.str();
  return status == kExitOk ? nlohmann::json::parse(out.str()) : nlohmann::json();
}

TEST(Render, DefaultSceneSceneFilesAndModels) {
  const facet::testing::TempDir dir;
  const std::string out = dir.file("default.png");
  const nlohmann::json d = json_of({"render", "-o", out, "--size", "96x54", "--threads", "1"});
  EXPECT_EQ(d["width"], 96);
  EXPECT_EQ(d["objects"], 2);
  EXPECT_EQ(read_image_info(out).height, 54);
  // Multisampling smooths edges but leaves interiors alone.
  const std::string smooth = dir.file("smooth.png");
  json_of({"render", "-o", smooth, "--size", "96x54", "--msaa", "4"});
  const ImageRgba8 aliased = to_rgba8(read_image(out)), antialiased = to_rgba8(read_image(smooth));
  const ImageDiff diff = compare(aliased, antialiased, 0);
  EXPECT_GT(diff.differing_pixels, 50);
  EXPECT_LT(diff.differing_fraction, 0.5);
  const std::string obj = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const nlohmann::json m = json_of({"render", obj, "-o", dir.file("tri.png"), "--size", "40x30"});
  EXPECT_EQ(m["objects"], 1);
  // The framing camera puts the model in the middle of the picture, lit by the default white
  // lights (grey, brighter than the background).
  const AnyImage image = read_image(dir.file("tri.png"));
  const ImageRgba8 rgba = to_rgba8(image);
  const Rgba8 centre = rgba(20, 15);
  EXPECT_EQ(centre.r, centre.g);
  EXPECT_EQ(centre.g, centre.b);
  EXPECT_GT(centre.r, 100);
  // --shading unlit shows the vertex colours (white) instead.
  json_of({"render", obj, "-o", dir.file("unlit.png"), "--size", "40x30", "--shading", "unlit"});
  EXPECT_EQ(to_rgba8(read_image(dir.file("unlit.png")))(20, 15), (Rgba8{255, 255, 255, 255}));
}

TEST(Render, BadInputIsReportedAndWritesNothing) {
  const facet::testing::TempDir dir;
  const std::string bad =
      dir.write("bad.json", "{\"objects\": [{\"mesh\": \"cube\", \"color\": [2, 0, 0]}]}");
  const std::string out = dir.file("bad.png");
  std::string err;
  EXPECT_EQ(testing::status_of({"render", bad, "-o", out}, &err), kExitInput);
  EXPECT_NE(err.find("objects[0].color[0]: colour components are in [0, 1]"), std::string::npos)
      << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string broken = dir.write("broken.obj", "v 0 0 0\nf 1 1 7\n");
  EXPECT_EQ(testing::status_of({"render", broken, "-o", out}, &err), kExitInput);
  EXPECT_NE(err.find("broken.obj:2:"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--size", "100000x10"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--threads", "-5"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--msaa", "2"}), kExitUsage);
}

TEST(Render, BenchTrianglesReportsItsFigures) {
  const nlohmann::json b =
      testing::run_json({"bench", "triangles", "--count", "200", "--size", "8", "--width", "128",
                         "--height", "96", "--frames", "2", "--threads", "0", "--shading", "flat"});
  EXPECT_GT(b["seconds_per_frame"].get<double>(), 0);
  EXPECT_GT(b["mtris_per_second"].get<double>(), 0);
  EXPECT_EQ(b["threads"], 0);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--count", "0"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--shading", "phong"}), kExitUsage);
}

// The pictures are deterministic; the tolerance of one level on a few pixels allows a compiler
// to contract floating-point expressions differently.
TEST(Render, GoldenScenes) {
  const scene::Scene s = scene::default_scene(480, 270);
  FACET_EXPECT_GOLDEN(scene::render_scene(s, {2}), "render_default_scene",
                      facet::testing::GoldenTolerance{1, 32});
  const std::string cubes = std::string(FACET_EXAMPLES_DIR) + "/scenes/cubes.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(cubes, {400, 300}), {2}),
                      "render_cubes", facet::testing::GoldenTolerance{1, 32});
  // Flat, Gouraud and Phong spheres on a Phong floor, under directional, point and spot lights.
  const std::string lit = std::string(FACET_EXAMPLES_DIR) + "/scenes/lit.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(lit, {450, 210}), {2}), "render_lit",
                      facet::testing::GoldenTolerance{1, 32});
}

}  // namespace
}  // namespace facet::cli
