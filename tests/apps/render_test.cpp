// `facet render` and `facet bench triangles` from the command line, and the golden pictures of
// the default scene and examples/scenes.
#include <filesystem>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "facet/core/any_image.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "facet/scene/scene_file.hpp"
#include "facet/scene/scene_renderer.hpp"
#include "support/golden.hpp"
#include "support/paths.hpp"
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
  EXPECT_EQ(d["objects"], 3);  // the teapot, its shadow and the ground
  ASSERT_TRUE(d["render_ms"].is_number());
  EXPECT_GT(d["render_ms"].get<double>(), 0.0);  // the frame's time, in milliseconds
  // `facet render teapot` is the same scene, at a chosen tessellation.
  const nlohmann::json t = json_of(
      {"render", "teapot", "-o", dir.file("teapot.png"), "--size", "96x54", "--tessellation", "3"});
  EXPECT_EQ(t["objects"], 3);
  // --shading changes the teapot and the ground, not the shadow, which stays unlit.
  json_of({"render", "teapot", "-o", dir.file("flat.png"), "--size", "96x54", "--tessellation", "3",
           "--shading", "flat"});
  const scene::Scene teapot = scene::default_scene(96, 54, 3);
  ASSERT_TRUE(teapot.objects[1].keep_shading);
  EXPECT_EQ(teapot.objects[1].shading, scene::Shading::kUnlit);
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
  EXPECT_EQ(testing::status_of({"render", "teapot", "-o", out, "--tessellation", "0"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--dither", "bayer3"}, &err), kExitUsage);
  EXPECT_NE(err.find("--dither"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--levels", "1"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--gamma", "-1"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--gamma", "2", "--srgb"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--passes", "4"}, &err), kExitUsage);
  EXPECT_NE(err.find("needs --jitter, --aperture or --motion-blur"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--jitter", "--passes", "1"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--aperture", "0.5"}, &err), kExitUsage);
  EXPECT_NE(err.find("--focus"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--jitter", "--hsr", "bsp"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--convolve", "blur"}, &err), kExitUsage);
  EXPECT_NE(err.find("--convolve"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--convolve", "1,2;3,4"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"render", "-o", out, "--convolve", "box3", "--hsr", "bsp"}),
            kExitUsage);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// `facet composite`: the images' weighted sum in the accumulation buffer, rounded once —
// the average by default — and inputs that cannot be added are refused with nothing written.
TEST(Composite, AddsImagesWithWeights) {
  const facet::testing::TempDir dir;
  auto write = [&](const std::string& name, Rgba8 c, int w = 3, int h = 2) {
    ImageRgba8 image(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) image(x, y) = c;
    const std::string path = dir.file(name);
    write_image(path, ByteImageView(image));
    return path;
  };
  const std::string a = write("a.png", {10, 20, 30, 255}), b = write("b.png", {11, 20, 40, 255}),
                    c = write("c.png", {12, 50, 0, 255}), wide = write("wide.png", {0, 0, 0, 0}, 4);
  const std::string out = dir.file("out.png");
  auto pixel = [&] { return to_rgba8(ByteImageView(read_image(out)))(2, 1); };
  EXPECT_EQ(testing::status_of({"composite", a, b, c, "-o", out}), kExitOk);
  EXPECT_EQ(pixel(), (Rgba8{11, 30, 23, 255}));  // 70/3 = 23.3
  EXPECT_EQ(testing::status_of({"composite", a, b, c, "-o", out, "--weights", "1,-1,0.5"}),
            kExitOk);
  EXPECT_EQ(pixel(), (Rgba8{5, 25, 0, 128}));  // blue −10 clamps; alpha 255·0.5
  std::filesystem::remove(out);
  std::string err;
  EXPECT_EQ(testing::status_of({"composite", a, wide, "-o", out}, &err), kExitInput);
  EXPECT_NE(err.find("4x2, but"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"composite", a, "-o", out}), kExitUsage);
  EXPECT_EQ(testing::status_of({"composite", a, b, "-o", out, "--weights", "1"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"composite", a, b, "-o", out, "--weights", "1,20"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"composite", a, dir.file("none.png"), "-o", out}), kExitInput);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Render, AccumulationPassesFromTheCommandLine) {
  const facet::testing::TempDir dir;
  const std::string out = dir.file("aa.png");
  const nlohmann::json j = testing::run_json(
      {"render", "--jitter", "--size", "64x36", "--threads", "1", "--passes", "4", "-o", out});
  EXPECT_EQ(j["width"], 64);
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(Render, EncodingsDitherAndHalftone) {
  const facet::testing::TempDir dir;
  const std::vector<std::string> base = {"render", "--size", "64x36", "--threads", "1"};
  const auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.push_back("-o");
    args.push_back(dir.file(name));
    args.insert(args.end(), extra.begin(), extra.end());
    json_of(args);
    return read_image(dir.file(name));
  };
  const ImageRgba8 linear = to_rgba8(render("linear.png", {}));
  const ImageRgba8 srgb = to_rgba8(render("srgb.png", {"--srgb"}));
  // sRGB brightens the background's dark linear grey.
  EXPECT_GT(srgb(0, 0).r, linear(0, 0).r + 40);
  // Two levels per channel: every channel 0 or 255, the mean close to the original's.
  for (const std::string d : {"bayer4", "floyd-steinberg"}) {
    const ImageRgba8 two = to_rgba8(render(d + ".png", {"--dither", d}));
    double mean = 0, original = 0;
    for (std::size_t i = 0; i < two.pixel_count(); ++i) {
      const Rgba8 p = two.pixels()[i];
      ASSERT_TRUE((p.r == 0 || p.r == 255) && (p.g == 0 || p.g == 255)) << d;
      mean += p.r;
      original += linear.pixels()[i].r;
    }
    EXPECT_NEAR(mean / original, 1, 0.1) << d;
  }
  // A 3 × 3 halftone: a gray image three times the size.
  const ImageFileInfo info = read_image_info(dir.file("linear.png"));
  render("halftone.png", {"--dither", "halftone3"});
  const ImageFileInfo h = read_image_info(dir.file("halftone.png"));
  EXPECT_EQ(h.width, 3 * info.width);
  EXPECT_EQ(h.channels, 1);
}

TEST(Render, BenchTrianglesReportsItsFigures) {
  const nlohmann::json b =
      testing::run_json({"bench", "triangles", "--count", "200", "--size", "8", "--width", "128",
                         "--height", "96", "--frames", "2", "--threads", "0", "--shading", "flat"});
  EXPECT_GT(b["seconds_per_frame"].get<double>(), 0);
  EXPECT_GT(b["mtris_per_second"].get<double>(), 0);
  EXPECT_EQ(b["threads"], 0);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--count", "0"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--shading", "gloss"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--shading", "phong", "--lights", "9"}),
            kExitUsage);
  const nlohmann::json p =
      testing::run_json({"bench", "triangles", "--count", "100", "--size", "8", "--width", "64",
                         "--height", "48", "--frames", "1", "--shading", "phong", "--lights", "3"});
  EXPECT_EQ(p["lights"], 3);
  EXPECT_GT(p["mtris_per_second"].get<double>(), 0);
  const nlohmann::json t =
      testing::run_json({"bench", "triangles", "--count", "100", "--size", "8", "--width", "64",
                         "--height", "48", "--frames", "1", "--texture", "trilinear"});
  EXPECT_EQ(t["texture"], "trilinear");
  EXPECT_GT(t["mtris_per_second"].get<double>(), 0);
  EXPECT_EQ(testing::status_of({"bench", "triangles", "--texture", "anisotropic"}), kExitUsage);
  EXPECT_EQ(
      testing::status_of({"bench", "triangles", "--texture", "nearest", "--shading", "phong"}),
      kExitUsage);
}

// The pictures are deterministic; the tolerance of one level on a few pixels allows a compiler
// to contract floating-point expressions differently.
TEST(Render, GoldenScenes) {
  const scene::Scene s = scene::default_scene(480, 270);
  FACET_EXPECT_GOLDEN(scene::render_scene(s, {2}), "render_default_scene",
                      facet::testing::GoldenTolerance{1, 32});
  const std::string cubes = facet::testing::examples_dir() + "/scenes/cubes.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(cubes, {400, 300}), {2}),
                      "render_cubes", facet::testing::GoldenTolerance{1, 32});
  // Flat, Gouraud and Phong spheres on a Phong floor, under directional, point and spot lights.
  const std::string lit = facet::testing::examples_dir() + "/scenes/lit.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(lit, {450, 210}), {2}), "render_lit",
                      facet::testing::GoldenTolerance{1, 32});
}

// The lit scene under each of its three lights alone.
TEST(Render, GoldenLightTypes) {
  const std::string lit = facet::testing::examples_dir() + "/scenes/lit.json";
  const scene::Scene s = scene::load_scene(lit, {300, 140});
  ASSERT_EQ(s.lights.size(), 3u);
  const char* names[3] = {"render_light_directional", "render_light_point", "render_light_spot"};
  for (std::size_t i = 0; i < 3; ++i) {
    scene::Scene one = s;
    one.lights = {s.lights[i]};
    FACET_EXPECT_GOLDEN(scene::render_scene(one, {2}), names[i],
                        facet::testing::GoldenTolerance{1, 32});
  }
}

// Fog in each mode (the scene's exp2, then linear and exp at comparable depths), and translucent
// glass spheres and an unlit veil over opaque objects.
TEST(Render, GoldenFogAndTransparency) {
  const std::string fog = facet::testing::examples_dir() + "/scenes/fog.json";
  scene::Scene s = scene::load_scene(fog, {320, 160});
  ASSERT_TRUE(s.fog.has_value());
  FACET_EXPECT_GOLDEN(scene::render_scene(s, {2}), "render_fog_exp2",
                      facet::testing::GoldenTolerance{1, 32});
  s.fog->mode = shading::FogMode::kLinear;
  s.fog->start = 2;
  s.fog->end = 24;
  FACET_EXPECT_GOLDEN(scene::render_scene(s, {2}), "render_fog_linear",
                      facet::testing::GoldenTolerance{1, 32});
  s.fog->mode = shading::FogMode::kExponential;
  s.fog->density = 0.1f;
  FACET_EXPECT_GOLDEN(scene::render_scene(s, {2}), "render_fog_exp",
                      facet::testing::GoldenTolerance{1, 32});
  const std::string glass = facet::testing::examples_dir() + "/scenes/transparency.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(glass, {400, 200}), {2}),
                      "render_transparency", facet::testing::GoldenTolerance{1, 32});
}

// Subdivision surfaces (Catmull–Clark from the cube's quads at 1 and 4 levels, Loop from its
// triangles) and GLUT's torus and GLU's cone.
TEST(Render, GoldenSurfaces) {
  const std::string surfaces = facet::testing::examples_dir() + "/scenes/surfaces.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(surfaces, {480, 210}), {2}),
                      "render_surfaces", facet::testing::GoldenTolerance{1, 32});
}

// Textures in the scene file: a trilinear checkerboard floor, sphere, box and the teapot's own
// patch coordinates, lit (Phong and Gouraud) and modulated.
TEST(Render, GoldenTextures) {
  const std::string textures = facet::testing::examples_dir() + "/scenes/textures.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(textures, {480, 270}), {2}),
                      "render_textures", facet::testing::GoldenTolerance{1, 32});
}

// Environment mapping: a mirror ball and a glass ball, each with a cube map rendered from its
// centre, among lit, textured and shadowed objects.
TEST(Render, GoldenEnvironment) {
  const std::string scene = facet::testing::examples_dir() + "/scenes/environment.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(scene, {480, 270}), {2}),
                      "render_environment", facet::testing::GoldenTolerance{1, 32});
}

// A slide projector (projective texturing) shadowed on Phong and Gouraud objects, a sphere-mapped
// mirror, and a normal map made from a height map.
TEST(Render, GoldenMapping) {
  const std::string scene = facet::testing::examples_dir() + "/scenes/mapping.json";
  FACET_EXPECT_GOLDEN(scene::render_scene(scene::load_scene(scene, {480, 270}), {2}),
                      "render_mapping", facet::testing::GoldenTolerance{1, 32});
}

// The accumulation buffer's effects on the textured scene: jittered antialiasing, depth of field
// focused on the objects, the spinning globe's motion blur and an edge-finding convolution.
TEST(Render, GoldenAccumulationEffects) {
  const std::string textures = facet::testing::examples_dir() + "/scenes/textures.json";
  const scene::Scene s = scene::load_scene(textures, {240, 135});
  scene::RenderOptions options{2};
  options.accumulation = {.passes = 9, .jitter = true};
  FACET_EXPECT_GOLDEN(scene::render_scene(s, options), "render_accum_jitter",
                      facet::testing::GoldenTolerance{1, 16});
  options.accumulation = {.passes = 9, .jitter = true, .aperture = 0.6f, .focal_distance = 8.5f};
  FACET_EXPECT_GOLDEN(scene::render_scene(s, options), "render_accum_depth_of_field",
                      facet::testing::GoldenTolerance{1, 16});
  options.accumulation = {.passes = 9, .motion_blur = true};
  FACET_EXPECT_GOLDEN(scene::render_scene(s, options), "render_accum_motion_blur",
                      facet::testing::GoldenTolerance{1, 16});
  // Image filtering by convolution: the edges kernel, one pass per tap.
  options.accumulation = {};
  options.convolution = pipeline::parse_kernel("edges");
  FACET_EXPECT_GOLDEN(scene::render_scene(s, options), "render_accum_convolution",
                      facet::testing::GoldenTolerance{1, 16});
}

// `facet mesh`: built-in shapes and files, subdivided, written and read back, with the counts.
TEST(MeshCommand, CountsConvertsAndSubdivides) {
  const facet::testing::TempDir dir;
  const auto cube = testing::run_json({"mesh", "cube", "--json"});
  EXPECT_EQ(cube["vertices"], 8);
  EXPECT_EQ(cube["edges"], 12);
  EXPECT_EQ(cube["faces"], 6);
  EXPECT_EQ(cube["euler_characteristic"], 2);
  EXPECT_EQ(testing::run_json({"mesh", "torus", "--json"})["euler_characteristic"], 0);
  const std::string blob = dir.file("blob.obj");
  const auto cc = testing::run_json(
      {"mesh", "cube", "--subdivide", "catmull-clark", "--levels", "2", "-o", blob, "--json"});
  EXPECT_EQ(cc["faces"], 96);  // quads
  EXPECT_EQ(cc["triangles"], 192);
  EXPECT_EQ(cc["euler_characteristic"], 2);
  // The written file read back, to PLY (text), then Loop-subdivided from the PLY.
  const std::string ply = dir.file("blob.ply");
  const auto back = testing::run_json({"mesh", blob, "-o", ply, "--ascii", "--json"});
  EXPECT_EQ(back["triangles"], 192);
  EXPECT_EQ(back["vertices"], 98);
  const auto loop = testing::run_json({"mesh", ply, "--subdivide", "loop", "--json"});
  EXPECT_EQ(loop["faces"], 192 * 4);
  EXPECT_EQ(loop["vertices"], 98 + 288);
  std::string err;
  EXPECT_EQ(testing::status_of({"mesh", "pyramid"}, &err), kExitUsage);
  EXPECT_NE(err.find("neither a built-in shape"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"mesh", "cube", "-o", dir.file("x.stl")}), kExitUsage);
  EXPECT_EQ(testing::status_of({"mesh", "cube", "--subdivide", "sqrt3"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"mesh", "gasket", "--subdivide", "loop"}, &err), kExitUsage);
  EXPECT_NE(err.find("separate fans"), std::string::npos) << err;
  EXPECT_EQ(testing::status_of({"mesh", dir.file("none.ply")}), kExitInput);
  // The adaptive teapot: finer for a smaller tolerance.
  const auto coarse = testing::run_json({"mesh", "teapot", "--tolerance", "0.05", "--json"});
  const auto fine = testing::run_json({"mesh", "teapot", "--tolerance", "0.005", "--json"});
  EXPECT_LT(coarse["triangles"].get<int>(), fine["triangles"].get<int>());
  EXPECT_EQ(testing::status_of({"mesh", "cube", "--tolerance", "0.1"}), kExitUsage);
  EXPECT_EQ(testing::status_of({"mesh", "teapot", "--tolerance", "2"}), kExitUsage);
}

}  // namespace
}  // namespace facet::cli
