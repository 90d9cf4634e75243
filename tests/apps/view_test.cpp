// `facet view`, headless (FACET_GLUT_HEADLESS=1) in a process of its own, its input a script:
// the first frame is `facet render`'s picture; the keys change the shading, the visibility
// method and the wireframe as they say; a drag turns the scene and r puts it back; s writes the
// picture shown and prints its path; bad options are one line and exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "commands/scene_input.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "facet/scene/scene.hpp"
#include "facet/scene/scene_renderer.hpp"
#include "support/paths.hpp"
#include "support/program_run.hpp"

namespace facet::cli {
namespace {

namespace fs = std::filesystem;

// Each test's own folder (the tests run at once).
fs::path output_dir() {
  const fs::path dir = fs::path(facet::testing::test_output_dir()) / "view" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

facet::testing::ProgramRun view(const std::vector<std::string>& args, int frames,
                                const std::string& events = "") {
  std::vector<std::string> env = {"FACET_GLUT_HEADLESS=1",
                                  "FACET_GLUT_OUTPUT=" + (output_dir() / "frame%d.ppm").string(),
                                  "FACET_GLUT_FRAMES=" + std::to_string(frames)};
  if (!events.empty()) env.push_back("FACET_GLUT_EVENTS=" + events);
  return facet::testing::run_program(facet::testing::build_dir() + "/apps/facet/facet", args,
                                     output_dir(), "view", false, env);
}

ImageRgb8 frame(int n) {
  return std::get<ImageRgb8>(
      read_image((output_dir() / ("frame" + std::to_string(n) + ".ppm")).string()));
}

ImageRgb8 rgb(const ImageRgba8& image) {
  ImageRgb8 out(image.width(), image.height());
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Rgba8 p = image(x, y);
      out(x, y) = {p.r, p.g, p.b};
    }
  return out;
}

std::int64_t differing(const ImageRgb8& a, const ImageRgb8& b) {
  return compare(a, b, 0).differing_pixels;
}

const std::vector<std::string> kTeapot = {"view",   "teapot",         "--size",
                                          "160x90", "--tessellation", "4"};

TEST(View, TheFirstFrameIsTheRenderersPicture) {
  const facet::testing::ProgramRun viewed = view(kTeapot, 1);
  ASSERT_EQ(viewed.status, 0) << viewed.errors;
  const scene::Scene s = scene::default_scene(160, 90, 4);
  EXPECT_EQ(differing(frame(1), rgb(scene::render_scene(s))), 0);
}

TEST(View, KeysAndTheMouseChangeWhatIsShown) {
  const facet::testing::ProgramRun viewed =
      view(kTeapot, 7,
           "key 2, wait 1, key 0, key h, wait 1, key h, key h, key h, key h, key h, key h, key h, "
           "press left 80 45, move 100 50, release left 100 50, wait 1, key r, wait 1, key w, "
           "wait 1, key s");
  ASSERT_EQ(viewed.status, 0) << viewed.errors;
  scene::Scene s = scene::default_scene(160, 90, 4);
  const ImageRgb8 first = frame(1);
  // 2: flat shading (the shadow keeps its own).
  scene::Scene flat = s;
  for (scene::Object& o : flat.objects)
    if (!o.keep_shading) o.shading = scene::Shading::kFlat;
  EXPECT_EQ(differing(frame(2), rgb(scene::render_scene(flat))), 0);
  // h: the hsr module's z-buffer instead of the pipeline.
  EXPECT_EQ(differing(frame(3), rgb(hidden_surfaces(s, hsr::HsrMethod::kZBuffer, false, false))),
            0);
  // Seven h's later, the pipeline again, and the drag has turned the scene ...
  EXPECT_GT(differing(frame(4), first), 100);
  // ... until r.
  EXPECT_EQ(differing(frame(5), first), 0);
  // w: the triangles' edges, in white, over the picture.
  const ImageRgb8 wire = frame(6);
  int white = 0;
  for (int y = 0; y < wire.height(); ++y)
    for (int x = 0; x < wire.width(); ++x) white += wire(x, y) == Rgb8{255, 255, 255} ? 1 : 0;
  EXPECT_GT(white, 500);
  // s: the picture shown, written, its path printed.
  ASSERT_FALSE(viewed.output.empty());
  const std::string path = viewed.output.substr(0, viewed.output.find('\n'));
  EXPECT_TRUE(path.starts_with("facet-view-") && path.ends_with(".png")) << path;
  ASSERT_TRUE(fs::exists(path)) << path;
  const AnyImage shot = read_image(path);
  fs::remove(path);
  EXPECT_EQ(differing(rgb(std::get<ImageRgba8>(shot)), wire), 0);
}

TEST(View, BadOptionsAreOneLineAndExit2) {
  const facet::testing::ProgramRun viewed = view({"view", "--msaa", "3"}, 1);
  EXPECT_EQ(viewed.status, 2);
  EXPECT_NE(viewed.errors.find("--msaa"), std::string::npos) << viewed.errors;
  EXPECT_EQ(std::count(viewed.errors.begin(), viewed.errors.end(), '\n'), 1) << viewed.errors;
  const facet::testing::ProgramRun missing = view({"view", "no-such-scene.json"}, 1);
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.errors.find("no-such-scene.json"), std::string::npos) << missing.errors;
}

}  // namespace
}  // namespace facet::cli
