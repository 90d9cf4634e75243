// `facet render --hsr` and `facet trace depth-sort|warnock|bsp` on the example scenes: every
// method's picture agrees with the hsr z-buffer's away from the boundaries of visible regions;
// the traces hold the order, the tests, the quadtree and the tree.
#include <filesystem>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "facet/core/image_file.hpp"
#include "facet/hsr/hsr_renderer.hpp"
#include "facet/scene/hsr_scene.hpp"
#include "facet/scene/scene_file.hpp"
#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace facet::cli {
namespace {

const std::string kCubes = facet::testing::examples_dir() + "/scenes/cubes.json";
const std::string kLit = facet::testing::examples_dir() + "/scenes/lit.json";

// Differing pixels away from any boundary of the reference's visible regions (a pixel whose 8
// neighbours show its colour), and all differing pixels.
std::pair<int, int> differences(const ImageRgba8& a, const ImageRgba8& b) {
  int away = 0, all = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (a(x, y) == b(x, y)) continue;
      ++all;
      bool boundary = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = std::clamp(x + dx, 0, a.width() - 1),
                    v = std::clamp(y + dy, 0, a.height() - 1);
          boundary = boundary || !(a(u, v) == a(x, y));
        }
      away += !boundary;
    }
  }
  return {away, all};
}

TEST(HsrScenes, EveryMethodAgreesOnTheExampleScenes) {
  for (const std::string& path : {kCubes, kLit}) {
    const hsr::HsrScene h = scene::hsr_scene(scene::load_scene(path, {200, 150}));
    EXPECT_GT(h.triangles.size(), 10u);
    const ImageRgba8 reference = hsr::render_hsr(h, hsr::HsrMethod::kZBuffer);
    for (hsr::HsrMethod m :
         {hsr::HsrMethod::kDepthSort, hsr::HsrMethod::kBsp, hsr::HsrMethod::kWarnock,
          hsr::HsrMethod::kScanline, hsr::HsrMethod::kRayCast}) {
      const auto [away, all] = differences(reference, hsr::render_hsr(h, m));
      EXPECT_EQ(away, 0) << path << " " << hsr::to_string(m);
      EXPECT_LE(all, 200 * 150 / 200) << path << " " << hsr::to_string(m);
    }
  }
}

TEST(HsrScenes, RenderAndTraceCommands) {
  const facet::testing::TempDir dir;
  for (const char* m :
       {"zbuffer", "painter", "depth-sort", "bsp", "warnock", "scanline", "raycast"}) {
    const std::string out = dir.file(std::string(m) + ".png");
    testing::run_json({"render", kCubes, "--hsr", m, "--size", "80x60", "-o", out});
    EXPECT_EQ(read_image_info(out).width, 80);
  }
  const std::string sub = dir.file("sub.png");
  testing::run_json({"render", kCubes, "--hsr", "warnock", "--show-subdivision",
                     "--cull-back-faces", "--size", "80x60", "-o", sub});
  std::string err;
  EXPECT_EQ(testing::status_of({"render", kCubes, "--hsr", "octree"}, &err), kExitUsage);
  EXPECT_NE(err.find("--hsr"), std::string::npos);
  EXPECT_EQ(testing::status_of({"render", kCubes, "--show-subdivision"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", kCubes, "--hsr", "bsp", "--show-subdivision"}),
            kExitUsage);
  EXPECT_EQ(testing::status_of({"render", kCubes, "--hsr", "bsp", "--msaa", "4"}), kExitUsage);

  const auto d = testing::run_json({"trace", "depth-sort", kCubes, "--size", "80x60"});
  EXPECT_EQ(d["order"].size(), d["polygons"].size() - 2 * d["splits"].get<std::size_t>());
  bool tested = false;
  for (const auto& e : d["events"])
    tested = tested || (e["event"] == "cleared" && e.contains("test"));
  EXPECT_TRUE(tested);
  const auto w = testing::run_json({"trace", "warnock", kCubes, "--size", "32x24"});
  EXPECT_EQ(w["areas"][0]["area"], nlohmann::json::parse("[0, 0, 32, 24]"));
  EXPECT_EQ(w["areas"][0]["decision"], "subdivided");
  const auto b =
      testing::run_json({"trace", "bsp", kCubes, "--size", "80x60", "--eye", "40,30,-5"});
  EXPECT_EQ(b["order"].size(), b["pieces"].size());
  EXPECT_EQ(b["eye"], nlohmann::json::parse("[40, 30, -5, 1]"));
  EXPECT_EQ(testing::status_of({"trace", "bsp", kCubes, "--heuristic", "random"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"trace", "warnock", dir.file("none.json")}), kExitInput);
}

// The benchmark's table as JSON, and its chart.
TEST(HsrScenes, BenchmarkTableAndChart) {
  const facet::testing::TempDir dir;
  const std::string chart = dir.file("chart.png");
  const auto j = testing::run_json({"bench", "hsr", "--counts", "40,400,4000", "--width", "96",
                                    "--height", "64", "--chart", chart});
  EXPECT_EQ(j["counts"], nlohmann::json::parse("[40, 400, 4000]"));
  ASSERT_EQ(j["methods"].size(), 7u);
  for (const auto& m : j["methods"]) {
    EXPECT_EQ(m["seconds"].size(), 3u);
    EXPECT_TRUE(m["growth_exponent"].is_number()) << m["method"];
    EXPECT_FALSE(m["expected"].get<std::string>().empty());
  }
  EXPECT_EQ(read_image_info(chart).width, 800);
  EXPECT_EQ(testing::status_of({"bench", "hsr", "--methods", "zbuffer,octree"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"bench", "hsr", "--counts", "0"}), kExitUsage);
}

}  // namespace
}  // namespace facet::cli
