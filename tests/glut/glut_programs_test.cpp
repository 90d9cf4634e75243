// GLUT programs built against Debian's freeglut (examples/glut/, glut/programs/), run in
// processes of their own on Facet through the drop-in libglut, headless, and on freeglut and
// Mesa in an X server of their own (xvfb-run), their frames captured there by the capture
// library (glut/capture/): the pictures they present, how they end, and GLUT's fatal errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "support/paths.hpp"
#include "support/program_run.hpp"

namespace facet {
namespace {

namespace fs = std::filesystem;

fs::path output_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::test_output_dir()) / "glut" / name;
  fs::create_directories(dir);
  return dir;
}

std::string example(const std::string& name) {
  return testing::build_dir() + "/examples/glut/" + name;
}
std::string glsl_example(const std::string& name) {
  return testing::build_dir() + "/examples/glsl/" + name;
}
std::string test_program(const std::string& name) {
  return testing::build_dir() + "/tests/glut/programs/" + name;
}

// simple.c's picture: 500 × 500, white where the square [−0.5, 0.5]² covers pixel centres
// (columns and rows 125 to 374), black elsewhere — exactly, by GL's fill rule.
void expect_white_square(const ImageRgb8& image) {
  ASSERT_EQ(image.width(), 500);
  ASSERT_EQ(image.height(), 500);
  int wrong = 0;
  for (int y = 0; y < 500; ++y) {
    for (int x = 0; x < 500; ++x) {
      const bool inside = x >= 125 && x < 375 && y >= 125 && y < 375;
      const Rgb8 expected = inside ? Rgb8{255, 255, 255} : Rgb8{0, 0, 0};
      if (image(x, y) != expected) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST(GlutPrograms, SimpleDrawsTheTextsWhiteSquareHeadless) {
  const fs::path dir = output_dir("simple");
  const fs::path picture = dir / "frame.png";
  fs::remove(picture);
  // Until its first frame is presented ...
  const testing::ProgramRun one =
      testing::run_program(example("simple"), {}, dir, "frames1", true,
                           {"FACET_GLUT_OUTPUT=" + picture.string(), "FACET_GLUT_FRAMES=1"});
  ASSERT_EQ(one.status, 0) << one.errors;
  expect_white_square(std::get<ImageRgb8>(read_image(picture.string())));
  // ... and, without a frame count, until nothing is left to do: it drew once.
  fs::remove(picture);
  const fs::path numbered = dir / "frame%d.png";
  const testing::ProgramRun all = testing::run_program(example("simple"), {}, dir, "all", true,
                                                       {"FACET_GLUT_OUTPUT=" + numbered.string()});
  ASSERT_EQ(all.status, 0) << all.errors;
  expect_white_square(std::get<ImageRgb8>(read_image((dir / "frame1.png").string())));
  EXPECT_FALSE(fs::exists(dir / "frame2.png"));
}

// xvfb-run's arguments for an X server of this process's own: the first free server number from
// one this process's id picks (a bare -a starts every search at 99, and two tests started at
// once can then race for the same number).
std::vector<std::string> xvfb(const std::vector<std::string>& command) {
  std::vector<std::string> args = {"-a", "-n", std::to_string(100 + getpid() % 20000), "-s",
                                   "-screen 0 1280x1024x24"};
  args.insert(args.end(), command.begin(), command.end());
  return args;
}

// `program`'s first `frames` frames on Debian's freeglut and Mesa, in an X server of its own
// (xvfb-run), written by the capture library (glut/capture/) to `dir`/freeglut%d.ppm, which
// plays FACET_GLUT_EVENTS there too. A program of GL 1.x draws on linear window buffers;
// one with `shaders` on Mesa's own (see below).
testing::ProgramRun run_on_freeglut(const std::string& program,
                                    const std::vector<std::string>& args, const fs::path& dir,
                                    int frames, const std::vector<std::string>& extra = {},
                                    bool shaders = false) {
  std::vector<std::string> env = {"FACET_GLUT_OUTPUT=" + (dir / "freeglut%d.ppm").string(),
                                  "FACET_GLUT_FRAMES=" + std::to_string(frames)};
  env.insert(env.end(), extra.begin(), extra.end());
  // The oracle is not under test: in the sanitizer builds its program runs unchecked (Mesa's
  // and freeglut's leaks at exit, the driver's threads), the capture library before the
  // program's sanitizer runtime.
  env.insert(env.end(), {"ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0",
                         "TSAN_OPTIONS=report_bugs=0"});
  // Mesa gives a GLX window sRGB buffers, for EXT_framebuffer_sRGB, and its glAccum then
  // decodes the colours it reads and encodes those it returns, though GL_FRAMEBUFFER_SRGB is
  // off (OSMesa's linear buffers accumulate as GL says, and as Facet does). Without the
  // extension its window buffers are linear too; no GL 1.x program can tell otherwise. (GL 3.0
  // needs the extension, and without it Mesa's context is 2.1 with GLSL 1.20, which the
  // shader programs' GLSL 1.30 is past; they use no glAccum.)
  if (!shaders) env.push_back("MESA_EXTENSION_OVERRIDE=-GL_EXT_framebuffer_sRGB");
  std::vector<std::string> command = {
      "env", "LD_PRELOAD=" + testing::build_dir() + "/tests/glut/libfacet_freeglut_capture.so",
      program};
  command.insert(command.end(), args.begin(), args.end());
  return testing::run_program("/usr/bin/xvfb-run", xvfb(command), dir, "freeglut", false, env);
}

// The same frames on Facet, headless, to `dir`/facet%d.ppm.
testing::ProgramRun run_on_facet(const std::string& program, const std::vector<std::string>& args,
                                 const fs::path& dir, int frames,
                                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> env = {"FACET_GLUT_OUTPUT=" + (dir / "facet%d.ppm").string(),
                                  "FACET_GLUT_FRAMES=" + std::to_string(frames),
                                  "FACET_GLUT_HEADLESS=1"};
  env.insert(env.end(), extra.begin(), extra.end());
  return testing::run_program(program, args, dir, "facet", true, env);
}

// The same frames on Facet in SDL windows on an X server of their own, read back from the X
// server, to `dir`/window%d.ppm. (The drop-in libraries are the program's alone: the X server
// links the system's libGL. SDL's and X's libraries are not the sanitizers' to check.)
testing::ProgramRun run_in_window(const std::string& program, const std::vector<std::string>& args,
                                  const fs::path& dir, int frames,
                                  const std::vector<std::string>& extra = {}) {
  std::vector<std::string> env = {"FACET_GLUT_OUTPUT=" + (dir / "window%d.ppm").string(),
                                  "FACET_GLUT_FRAMES=" + std::to_string(frames),
                                  "ASAN_OPTIONS=detect_leaks=0", "TSAN_OPTIONS=report_bugs=0"};
  env.insert(env.end(), extra.begin(), extra.end());
  std::vector<std::string> command = {"env", "LD_LIBRARY_PATH=" + testing::build_dir() + "/dropin",
                                      program};
  command.insert(command.end(), args.begin(), args.end());
  return testing::run_program("/usr/bin/xvfb-run", xvfb(command), dir, "window", false, env);
}

ImageRgb8 frame(const fs::path& dir, const std::string& tag, int n) {
  return std::get<ImageRgb8>(read_image((dir / (tag + std::to_string(n) + ".ppm")).string()));
}

// The texts' programs (examples/glut/), each frame compared with freeglut's on Mesa.
struct ExampleCase {
  const char* name;
  int frames;          // presented, and compared
  const char* events;  // FACET_GLUT_EVENTS, played on both (null: none)
  // A pixel differs when a channel differs by more than `tolerance` (0–255); at most
  // `max_differing` pixels may, in each frame.
  int tolerance;
  int max_differing;
  const char* why;                 // what the tolerance allows for
  const char* argument = nullptr;  // the program's one argument (null: none)
  // Why its run in an SDL window is not compared with its headless one (null: it is).
  const char* not_in_window = nullptr;
};

const ExampleCase kExamples[] = {
    {"simple", 1, nullptr, 0, 0, "nothing: the fill rule decides every pixel of the square"},
    {"line_segment", 1, nullptr, 0, 0, "nothing: the diamond rule decides every pixel of the line"},
    {"gasket_points", 1, nullptr, 0, 0, "nothing: GL's rule decides every point's pixel"},
    {"gasket_triangles", 1, nullptr, 0, 0,
     "nothing: the fill rule (left and bottom edges own the centres on them, as in llvmpipe) "
     "decides every pixel, the subdivided edges' many through pixel centres included"},
    {"gasket_3d", 1, nullptr, 0, 0,
     "nothing: flat colours, the z-buffer deciding as llvmpipe's does"},
    {"squares", 6,
     "click left 100 100, wait 1, press left 200 300, move 210 310, move 230 290, "
     "release left 230 290, click middle 5 5, move 40 40, click left 499 0, key q",
     0, 0, "nothing: flat squares on pixel boundaries, each pixel decided by the fill rule"},
    {"reshape", 3, "reshape 600 300, wait 1, reshape 200 400", 0, 0,
     "nothing: flat shapes in each size's world window, the fill rule deciding every pixel"},
    {"rotating_square", 6,
     "wait 3, click middle 5 5, wait 2, click left 5 5, wait 2, click right 5 5", 1, 0,
     "colours interpolated within 1/255 of llvmpipe's; the turned edges' pixels decided by the "
     "fill rule alike; the click that stops the idle function stops the square at the same frame"},
    {"menu_squares", 8,
     "click left 100 100, press left 200 300, move 230 290, release left 230 290, menu 1, "
     "click left 50 60, press left 70 80, move 75 70, menu 2",
     0, 0,
     "nothing: flat squares on pixel boundaries; the menu's clear in the same frame, its exit "
     "ending the program"},
    {"menu_triangle", 12, "wait 3, menu 2, wait 3, menu 4, wait 2, menu 3", 0, 0,
     "nothing: a flat triangle, the fill rule deciding every pixel, the menu's choices in the "
     "same frames"},
};

// `program`'s frames on Facet, each the same as on freeglut and Mesa within c's tolerance (the
// differences written to `dir`/diffN.png where not).
void expect_frames_as_freeglut(const ExampleCase& c, const std::string& program,
                               const std::string& tag, bool shaders = false) {
  const fs::path dir = output_dir(tag);
  std::vector<std::string> events, args;
  if (c.events != nullptr) events.push_back(std::string("FACET_GLUT_EVENTS=") + c.events);
  if (c.argument != nullptr) args.push_back(c.argument);
  const testing::ProgramRun freeglut =
      run_on_freeglut(program, args, dir, c.frames, events, shaders);
  ASSERT_EQ(freeglut.status, 0) << freeglut.errors;
  const testing::ProgramRun facet = run_on_facet(program, args, dir, c.frames, events);
  ASSERT_EQ(facet.status, 0) << facet.errors;
  EXPECT_EQ(facet.output, freeglut.output);
  for (int n = 1; n <= c.frames; ++n) {
    const ImageRgb8 mine = frame(dir, "facet", n), theirs = frame(dir, "freeglut", n);
    const ImageDiff d = compare(mine, theirs, c.tolerance);
    EXPECT_LE(d.differing_pixels, c.max_differing)
        << c.name << " frame " << n << ": " << d.differing_pixels << " pixels differ by more than "
        << c.tolerance << " (largest " << d.max_diff << "); allowed: " << c.why;
    if (d.differing_pixels > c.max_differing)
      write_image((dir / ("diff" + std::to_string(n) + ".png")).string(),
                  diff_image(theirs, mine, c.tolerance));
  }
}

class GlutExample : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(GlutExample, ShowsWhatFreeglutAndMesaShow) {
  const ExampleCase& c = GetParam();
  expect_frames_as_freeglut(c, example(c.name), c.name);
  if (std::string_view(c.name) == "simple")
    expect_white_square(frame(output_dir(c.name), "freeglut", 1));
}

// In a window on a display (SDL2 under Xvfb), the frames the X server shows are the headless
// ones, pixel for pixel, with the script's input given to SDL as a user's would be.
void expect_window_frames_as_headless(const ExampleCase& c, const std::string& program,
                                      const std::string& tag) {
  const fs::path dir = output_dir(tag + "_window");
  std::vector<std::string> events, args;
  if (c.events != nullptr) events.push_back(std::string("FACET_GLUT_EVENTS=") + c.events);
  if (c.argument != nullptr) args.push_back(c.argument);
  const testing::ProgramRun window = run_in_window(program, args, dir, c.frames, events);
  ASSERT_EQ(window.status, 0) << window.errors;
  const testing::ProgramRun headless = run_on_facet(program, args, dir, c.frames, events);
  ASSERT_EQ(headless.status, 0) << headless.errors;
  EXPECT_EQ(window.output, headless.output);
  for (int n = 1; n <= c.frames; ++n) {
    const ImageDiff d = compare(frame(dir, "window", n), frame(dir, "facet", n), 0);
    EXPECT_EQ(d.differing_pixels, 0) << tag << " frame " << n;
  }
}

TEST_P(GlutExample, ShowsTheSameFramesInAWindow) {
  const ExampleCase& c = GetParam();
  expect_window_frames_as_headless(c, example(c.name), c.name);
}

INSTANTIATE_TEST_SUITE_P(Examples, GlutExample, ::testing::ValuesIn(kExamples),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// The texts' shader programs (examples/glsl/), GLEW loading GL's entry points on both.
const ExampleCase kGlslExamples[] = {
    {"triangle", 1, nullptr, 0, 0, "nothing: the fill rule decides every pixel of the triangle"},
    {"rotating_square", 6,
     "wait 3, click middle 5 5, wait 2, click left 5 5, wait 2, click right 5 5", 1, 0,
     "colours interpolated within 1/255 of llvmpipe's; the corners turned by the vertex "
     "shader's cos and sin, the edges' pixels decided by the fill rule alike"},
    {"gasket_points", 1, nullptr, 0, 0, "nothing: GL's rule decides every point's pixel"},
    {"gasket_triangles", 1, nullptr, 0, 0,
     "nothing: the fill rule decides every pixel, the subdivided edges' many through pixel "
     "centres included"},
    {"gasket_3d", 1, nullptr, 0, 0,
     "nothing: flat colours, the z-buffer deciding as llvmpipe's does"},
    {"color_cube", 6, "wait 2, click middle 5 5, wait 1, click right 5 5", 0, 8,
     "flat faces, the fill rule and the z-buffer deciding every pixel; edge pixels where the "
     "corners, turned by Facet's and llvmpipe's own cos and sin, fall on either side of a pixel "
     "centre (measured: 2 pixels)"},
    {"shaded_sphere", 1, nullptr, 2, 0,
     "the lighting at each vertex in float by other formulas than llvmpipe's (normalize, pow), "
     "within 2/255"},
    {"shaded_sphere", 1, nullptr, 2, 0,
     "the lighting at each fragment in float by other formulas than llvmpipe's (normalize, "
     "pow), within 2/255",
     "fragment"},
    {"textured_cube", 4, "wait 1, click left 5 5", 2, 0,
     "texels filtered in float where llvmpipe weighs them in 8 bits, within 2/255"},
    {"wave", 4, nullptr, 1, 0,
     "the heights' sines and the shading's mix in float by other formulas than llvmpipe's, "
     "within 1/255"},
    {"particles", 6, nullptr, 1, 0,
     "each particle's place computed alike, its point's pixels decided by GL's rule; its "
     "colour within 1/255"},
};

// A case's name: the program's, and its argument's.
std::string tag(const ExampleCase& c) {
  return c.argument != nullptr ? std::string(c.name) + "_" + c.argument : c.name;
}

class GlslExample : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(GlslExample, ShowsWhatFreeglutAndMesaShow) {
  const ExampleCase& c = GetParam();
  expect_frames_as_freeglut(c, glsl_example(c.name), "glsl_" + tag(c), true);
}

TEST_P(GlslExample, ShowsTheSameFramesInAWindow) {
  const ExampleCase& c = GetParam();
  expect_window_frames_as_headless(c, glsl_example(c.name), "glsl_" + tag(c));
}

INSTANTIATE_TEST_SUITE_P(Examples, GlslExample, ::testing::ValuesIn(kGlslExamples),
                         [](const auto& param_info) { return tag(param_info.param); });

// GLSL programs of the kind GLSL courses teach (glut/programs/, GLEW loading GL's entry points).
const ExampleCase kGlslPrograms[] = {
    {"toon", 1, nullptr, 1, 8,
     "the diffuse intensity within float round-off of llvmpipe's, so a pixel on a band's "
     "boundary may fall in the next band (measured: 2 pixels)"},
    {"brick", 1, nullptr, 1, 8,
     "the lighting within 1/255; a pixel on a brick's edge, where fract() of the interpolated "
     "position falls on the other side of the step (measured: 3 pixels)"},
    {"lattice", 1, nullptr, 1, 60,
     "the lighting within 1/255; pixels on a hole's edge, where fract() of the interpolated "
     "texture coordinate falls on the other side of the threshold and one discards (measured: "
     "29 pixels)"},
    {"gooch", 1, nullptr, 1, 0, "the blend and the highlight within 1/255"},
    {"mandelbrot", 2, "key +", 1, 400,
     "near the set's boundary an iteration count is decided by the last bit of z² + c, where "
     "llvmpipe may fuse a multiply and an add into one rounding and Facet rounds each (measured: "
     "142 pixels in the first frame)"},
    {"normal_map", 1, nullptr, 4, 0,
     "the normal map filtered in float where llvmpipe weighs texels in 8 bits, the decoded "
     "normals' differences grown by the specular power: within 4/255 (measured: 680 pixels "
     "differ by 2 to 4)"},
    {"environment_map", 1, nullptr, 2, 200,
     "the cube map filtered in float where llvmpipe weighs texels in 8 bits, within 2/255; "
     "reflections that fall within llvmpipe's fixed-point precision of a face's edge or a "
     "checker's take the texel across it (measured: 136 pixels)"},
    {"post_processing", 2, "key p", 3, 0,
     "the scene's lighting within 1/255, which the edge filter's gradients grow to 3/255"},
    {"shadow_map", 1, nullptr, 1, 16,
     "the lighting within 1/255; pixels on a shadow's edge, where the light's depths compared "
     "in 24 bits decide otherwise (measured: 5 pixels)"},
    {"hemisphere", 1, nullptr, 1, 0, "the mix of sky and ground within 1/255"},
    {"fog", 1, nullptr, 1, 0, "the lighting and the fog's exp and mix within 1/255"},
    {"twist", 3, nullptr, 1, 0,
     "the twist's cos and sin and the lighting within 1/255, the turned edges' pixels alike"},
    {"light_map", 1, nullptr, 3, 0,
     "both textures filtered in float where llvmpipe weighs texels in 8 bits (the base "
     "trilinear), their product within 3/255 (measured: 2,194 pixels differ by 2 or 3)"},
    {"stripes", 1, nullptr, 3, 100,
     "the pattern within 3/255, but where an edge's smoothstep over fwidth is steepest the "
     "interpolated coordinates' last bits show: up to 7/255 (measured: 85 pixels)"},
    {"refraction", 1, nullptr, 2, 16,
     "the cube map filtered in float where llvmpipe weighs texels in 8 bits, within 2/255; rays "
     "within llvmpipe's fixed-point precision of a face's edge take the texel across it "
     "(measured: 5 pixels)"},
    {"sprites", 1, nullptr, 2, 0,
     "gl_PointCoord across each sprite's unrounded square as llvmpipe's, the shading and the "
     "blending within 2/255"},
    {"deferred", 2, "key n", 3, 0,
     "the normals stored in 8 bits, read back and lit within 3/255 of llvmpipe's"},
    {"blur", 2, "key b", 1, 0, "the taps filtered and weighed in float, within 1/255"},
    {"spotlight", 1, nullptr, 1, 0, "the spot's cone, attenuation and highlight within 1/255"},
    {"instancing", 1, nullptr, 1, 0,
     "each instance placed and coloured alike, the lighting within 1/255"},
};

class GlslProgram : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(GlslProgram, ShowsWhatFreeglutAndMesaShow) {
  const ExampleCase& c = GetParam();
  expect_frames_as_freeglut(c, test_program(c.name), "glsl_" + tag(c), true);
}

TEST_P(GlslProgram, ShowsTheSameFramesInAWindow) {
  const ExampleCase& c = GetParam();
  expect_window_frames_as_headless(c, test_program(c.name), "glsl_" + tag(c));
}

INSTANTIATE_TEST_SUITE_P(Programs, GlslProgram, ::testing::ValuesIn(kGlslPrograms),
                         [](const auto& param_info) { return tag(param_info.param); });

// GLUT's shapes through a program's own generic attributes (glutSetVertexAttribCoord3 & co.),
// each array in a buffer object, and the bindings freeglut leaves.
TEST(GlutPrograms, ShapesFeedAProgramsOwnAttributes) {
  const ExampleCase c = {"shader_shapes",
                         1,
                         nullptr,
                         1,
                         32,
                         "colours from normals and texture coordinates interpolated within "
                         "1/255 of llvmpipe's; along the wire torus's lines, pixels where the "
                         "colour interpolated along a line or the diamond rule's choice is "
                         "llvmpipe's otherwise (measured: 18 pixels, by up to 11/255)"};
  expect_frames_as_freeglut(c, test_program(c.name), c.name, true);
}

// On a display, a press of the button a menu is attached to opens it over the window, drawn
// by Facet; the entry the button is released over is chosen. Headless, the same presses choose
// the same entry, with nothing drawn (the frames are the program's alone).
TEST(GlutPrograms, AMenuOpensOverTheWindowAndTheMouseChoosesFromIt) {
  const fs::path dir = output_dir("menu_by_mouse");
  const std::vector<std::string> events = {
      "FACET_GLUT_EVENTS=wait 2, press right 20 20, wait 2, move 30 55, wait 2, "
      "release right 30 55, wait 3"};
  constexpr int kFrames = 10;
  const testing::ProgramRun window =
      run_in_window(example("menu_triangle"), {}, dir, kFrames, events);
  ASSERT_EQ(window.status, 0) << window.errors;
  const testing::ProgramRun headless =
      run_on_facet(example("menu_triangle"), {}, dir, kFrames, events);
  ASSERT_EQ(headless.status, 0) << headless.errors;
  // The menu's panel (freeglut's grey), its top left at the press, while the button is held.
  int with_menu = 0;
  for (int n = 1; n <= kFrames; ++n) {
    const ImageRgb8 shown = frame(dir, "window", n), drawn = frame(dir, "facet", n);
    const Rgb8 corner = shown(23, shown.height() - 1 - 23);
    if (corner == Rgb8{217, 217, 217}) {
      ++with_menu;
      EXPECT_NE(drawn(23, drawn.height() - 1 - 23), corner) << "frame " << n;
    } else {
      EXPECT_EQ(compare(shown, drawn, 0).differing_pixels, 0) << "frame " << n;
    }
  }
  EXPECT_GE(with_menu, 3);
  // "Faster" was chosen: the last frames show the triangle moving at twice the speed, alike.
  EXPECT_EQ(
      compare(frame(dir, "window", kFrames), frame(dir, "facet", kFrames), 0).differing_pixels, 0);
  const fs::path plain = output_dir("menu_by_mouse_plain");
  ASSERT_EQ(run_on_facet(example("menu_triangle"), {}, plain, kFrames).status, 0);
  EXPECT_GT(
      compare(frame(dir, "facet", kFrames), frame(plain, "facet", kFrames), 0).differing_pixels, 0);
}

// Facet's own GLUT programs (glut/programs/), each frame compared with freeglut's on Mesa.
const ExampleCase kPrograms[] = {
    {"teapots", 1, nullptr, 1, 0, "", nullptr},
    {"moving_light", 3, "click left 10 10, wait 1, click left 10 10", 1, 0, "", nullptr},
    {"fog_teapots", 3, "key 2, wait 1, key l", 1, 0, "", nullptr},
    {"alpha_blend", 2, "key t", 1, 0, "", nullptr},
    {"checker", 1, nullptr, 1, 4,
     "where a pixel centre lies within llvmpipe's fixed-point precision of a texel boundary, "
     "NEAREST picks the texel across it (measured: 2 pixels)",
     nullptr},
    {"stencil_decal", 1, nullptr, 1, 0, "", nullptr},
    {"pick_squares", 3, "click left 20 20, wait 1, click left 75 75", 1, 0, "", nullptr},
    {"bezier_curve", 1, nullptr, 1, 0, "", nullptr},
    {"accum_antialias", 2, "key a", 1, 8,
     "each pass's lighting within 1/255; an edge pixel whose centre lies within llvmpipe's "
     "fixed-point precision of a jittered edge, covered in one pass by the other face "
     "(measured: 3 pixels, by up to 15/255: one pass of eight)",
     nullptr},
    {"nurbs", 1, nullptr, 1, 48,
     "the same samples of the parameters (GLU_DOMAIN_DISTANCE); the curve's points, evaluated "
     "in double by Facet's GLU and in float by GLU's sample implementation (through Bezier "
     "form), fall on either side of a pixel boundary here and there: a line pixel one row up "
     "or down (measured: 35 pixels)",
     nullptr},
    {"nurbs", 1, nullptr, 1, 48, "as for the polynomial curve (measured: 42 pixels)", "rational"},
    {"robot_arm", 3, "key s, key s, key e, wait 1, key E", 1, 0, "", nullptr},
    {"planet", 3, "key d, key y, key y, wait 1, key Y", 1, 0, "", nullptr},
    {"clip_planes", 1, nullptr, 1, 0, "", nullptr},
    {"quadric_objects", 1, nullptr, 1, 8,
     "lighting within 1/255; line pixels where the vertices — GLU's quadrics computed in double "
     "by Facet, in float by GLU's sample implementation — fall on either side of a pixel "
     "boundary (measured: 3 pixels)",
     nullptr},
    {"vertex_arrays", 3, "key a, wait 1, key a", 1, 0, "", nullptr},
    {"display_list_torus", 3, "key x, wait 1, key y", 1, 0, "", nullptr},
    {"stipple", 1, nullptr, 1, 0, "", nullptr},
    {"polygon_offset", 1, nullptr, 1, 4,
     "lighting within 1/255; a line pixel where the diamond rule leaves the choice to "
     "rounding (measured: 1 pixel)",
     nullptr},
    {"texgen_teapot", 2, "key e", 1, 0, "", nullptr},
    {"feedback_points", 1, nullptr, 1, 0, "", nullptr},
    {"unproject", 1, "click left 100 75, click left 10 20", 1, 4,
     "the printed points identical; a line pixel where the diamond rule leaves the choice to "
     "rounding (measured: 1 pixel)",
     nullptr},
    {"tess_star", 1, nullptr, 1, 0, "", nullptr},
    {"color_material", 4, "click left 5 5, wait 1, click middle 5 5, wait 1, click right 5 5", 1, 0,
     "", nullptr},
    {"mipmap_levels", 1, nullptr, 1, 0, "", nullptr},
    {"lit_scene", 2, "key l", 1, 0, "", nullptr},
    {"motion_blur", 4, "wait 3, key s", 1, 0, "", nullptr},
    {"depth_of_field", 1, nullptr, 1, 4,
     "each pass's lighting within 1/255; an edge pixel whose centre lies within llvmpipe's "
     "fixed-point precision of a jittered edge (measured: 1 pixel, by 2/255)",
     nullptr},
    {"multitexture", 2, "key m", 1, 0, "", nullptr},
    {"cube_map", 2, "key n", 1, 12,
     "where a reflected or normal vector points within llvmpipe's precision of a texel's or a "
     "face's edge, NEAREST picks the texel across it (measured: 6 pixels)",
     nullptr},
    {"texture_subimage", 3, "key s, wait 1, key c", 1, 0, "", nullptr},
    {"spot_light", 4, "special left, wait 1, special up, wait 1, key a", 1, 0, "", nullptr},
    {"material_grid", 1, nullptr, 1, 0, "", nullptr},
    {"pixel_rectangles", 2, "key z", 0, 0,
     "nothing: every zoomed pixel's rows and columns decided by GL's rule, no pixel centre on "
     "an edge",
     nullptr},
    {"logic_op", 6, "press left 30 40, move 100 120, move 150 90, release left 150 90", 0, 4,
     "a corner pixel of a rubber band where the diamond rule at a line's end point decides "
     "otherwise in llvmpipe (measured: 2 pixels); each band erased exactly",
     nullptr},
    {"two_sided", 2, "key t", 1, 0, "", nullptr},
    {"planar_shadow", 3, "special left, wait 1, special up", 2, 0,
     "the lighting within 1/255, and the shadow's blend of it, rounded by llvmpipe's 8-bit "
     "blending, within 2/255",
     nullptr},
    {"texture_3d", 2, "key r", 1, 0, "", nullptr},
    {"viewports", 2, "reshape 400 240", 1, 4,
     "the lighting within 1/255; a wire cube's pixel where the diamond rule leaves the choice "
     "to rounding (measured: 2 pixels)",
     nullptr},
    {"subwindows", 6, "window 2, click left 5 5, wait 1, window 4, click left 3 3", 0, 0,
     "nothing: flat colours and shapes on pixel boundaries in each window, each sub-window's "
     "picture over its parent's at its place",
     nullptr,
     "in an X server the top-level window is drawn once more soon after it is shown, at a "
     "time of the server's (an exposure or visibility change SDL reports), which a headless "
     "run does not have: the same pictures, counted differently"},
    {"shapes", 1, nullptr, 1, 4,
     "the shapes' vertices, normals and triangles identical (computed as freeglut computes "
     "them), the lighting within 1/255 of llvmpipe's; where two of the teapot's patches meet at "
     "the silhouette, a pixel or two (measured: 2)",
     "solid"},
    {"shapes", 1, nullptr, 8, 400,
     "every edge of a wire frame is drawn once for each face it bounds, each time with that "
     "face's normal, at the same depths: which face's colour shows along it is decided by "
     "depth round-off, llvmpipe's and Facet's differently (z-fighting); lines' colours are "
     "interpolated within 8/255 of llvmpipe's, and the diamond rule leaves a pixel or two of "
     "lines through pixel corners to either (measured: 276 pixels, 40 without the depth test)",
     "wire"},
    {"shapes", 1, nullptr, 1, 24,
     "the lighting within 1/255; on the textured teapot, where a pixel centre lies within "
     "llvmpipe's fixed-point precision of a texel boundary, NEAREST picks the texel across it "
     "(measured: 4 pixels); the normals' lines end a pixel sooner or later where llvmpipe's "
     "diamond-exit test at an end point decides otherwise (measured: 13 pixels)",
     "corners"},
};

class GlutProgram : public ::testing::TestWithParam<ExampleCase> {};

TEST_P(GlutProgram, ShowsWhatFreeglutAndMesaShow) {
  const ExampleCase& c = GetParam();
  expect_frames_as_freeglut(c, test_program(c.name), tag(c));
}

TEST_P(GlutProgram, ShowsTheSameFramesInAWindow) {
  const ExampleCase& c = GetParam();
  if (c.not_in_window != nullptr) GTEST_SKIP() << c.not_in_window;
  expect_window_frames_as_headless(c, test_program(c.name), tag(c));
}

INSTANTIATE_TEST_SUITE_P(Programs, GlutProgram, ::testing::ValuesIn(kPrograms),
                         [](const auto& param_info) { return tag(param_info.param); });

// A multisampled window (GLUT_MULTISAMPLE: four samples a pixel, each pixel the average of its
// samples), against the same pictures made on Mesa without multisampling: each as four passes
// with the pixel centres moved to the samples' positions, averaged in the accumulation buffer
// (multisample.c "reference"; llvmpipe's own resolve takes one sample a pixel, so its
// multisampled frames cannot serve). The program's report of its samples is freeglut's.
TEST(GlutPrograms, AMultisampledWindowAveragesItsSamplesAsFourShiftedPassesWould) {
  const fs::path dir = output_dir("multisample"), mesa = output_dir("multisample_mesa"),
                 reference = output_dir("multisample_reference");
  const std::vector<std::string> events = {"FACET_GLUT_EVENTS=key m"};
  const std::string program = test_program("multisample");
  const testing::ProgramRun freeglut = run_on_freeglut(program, {}, mesa, 2, events);
  ASSERT_EQ(freeglut.status, 0) << freeglut.errors;
  const testing::ProgramRun passes = run_on_freeglut(program, {"reference"}, reference, 2, events);
  ASSERT_EQ(passes.status, 0) << passes.errors;
  const testing::ProgramRun facet = run_on_facet(program, {}, dir, 2, events);
  ASSERT_EQ(facet.status, 0) << facet.errors;
  EXPECT_EQ(facet.output, freeglut.output);
  EXPECT_NE(facet.output.find("samples 4"), std::string::npos) << facet.output;
  // Multisampled: the edges' pixels are a quarter, a half or three quarters of their colour,
  // each the same as the four passes' average within a rounding, but where a sample lies
  // within llvmpipe's fixed-point precision of an edge (measured: 7 pixels, by one sample).
  const ImageRgb8 mine = frame(dir, "facet", 1);
  int blended = 0;
  for (int y = 0; y < mine.height(); ++y)
    for (int x = 0; x < mine.width(); ++x) {
      const Rgb8 p = mine(x, y);
      for (const std::uint8_t c : {p.r, p.g, p.b})
        if (c != 0 && c != 255) {
          ++blended;
          break;
        }
    }
  EXPECT_GT(blended, 2000);
  ImageDiff d = compare(mine, frame(reference, "freeglut", 1), 1);
  EXPECT_LE(d.differing_pixels, 16)
      << d.differing_pixels << " pixels differ (largest " << d.max_diff << ")";
  // GL_MULTISAMPLE off: drawn as single-sampled, every sample of a pixel alike. The 1.5-pixel
  // lines are then 2 pixels wide, spans of GL's rule where llvmpipe draws a wide line as a
  // quadrilateral: their ends, and columns whose centre falls near a pixel boundary, differ
  // (measured: 28 pixels; and 2 of the fan's where a pixel centre lies on an edge).
  d = compare(frame(dir, "facet", 2), frame(reference, "freeglut", 2), 0);
  EXPECT_LE(d.differing_pixels, 40) << d.differing_pixels << " pixels differ";
  // In an SDL window, as headless.
  expect_window_frames_as_headless({"multisample", 2, "key m", 0, 0, ""}, program, "multisample");
}

// Drawing into the front buffer of a double-buffered window (glDrawBuffer(GL_FRONT), rubber
// bands by XOR, GL_FRONT_AND_BACK): each glFlush shows the front buffer, and what it shows is
// what the same drawing shows in a single-buffered window, on Facet and on freeglut (whose
// double-buffered GLX windows under Xvfb keep a front buffer of their own that a swap leaves
// stale: front_buffer.c). A marker drawn into both buffers is read back from each.
TEST(GlutPrograms, TheFrontBufferOfADoubleBufferedWindowShowsWhatASingleBufferedOneWould) {
  const fs::path dir = output_dir("front_buffer"), single = output_dir("front_buffer_single");
  constexpr const char* kScript =
      "key f, key r, press left 30 30, move 120 90, move 200 150, release left 200 150";
  const std::vector<std::string> events = {std::string("FACET_GLUT_EVENTS=") + kScript};
  const std::string program = test_program("front_buffer");
  constexpr int kFrames = 6;
  const testing::ProgramRun freeglut =
      run_on_freeglut(program, {"single"}, single, kFrames, events);
  ASSERT_EQ(freeglut.status, 0) << freeglut.errors;
  const testing::ProgramRun one = run_on_facet(program, {"single"}, single, kFrames, events);
  ASSERT_EQ(one.status, 0) << one.errors;
  EXPECT_EQ(one.output, freeglut.output);
  const testing::ProgramRun two = run_on_facet(program, {}, dir, kFrames, events);
  ASSERT_EQ(two.status, 0) << two.errors;
  EXPECT_EQ(two.output, "front 255 255 0\nback 255 255 0\n");
  for (int n = 1; n <= kFrames; ++n) {
    const ImageRgb8 shown = frame(dir, "facet", n);
    EXPECT_EQ(compare(shown, frame(single, "facet", n), 0).differing_pixels, 0) << "frame " << n;
    EXPECT_EQ(compare(shown, frame(single, "freeglut", n), 0).differing_pixels, 0) << "frame " << n;
  }
  expect_window_frames_as_headless({"front_buffer", kFrames, kScript, 0, 0, ""}, program,
                                   "front_buffer");
}

TEST(GlutPrograms, AMalformedHeadlessVariableIsOneLineAndExit2) {
  const fs::path dir = output_dir("bad_variables");
  const testing::ProgramRun run =
      testing::run_program(example("simple"), {}, dir, "frames", true, {"FACET_GLUT_FRAMES=two"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.errors,
            "facet glut: FACET_GLUT_FRAMES=two is not a whole number of frames \u2265 1\n");
}

// A script of input reaches the program's callbacks in order, on the virtual clock: each frame
// presented moves it 1000/60 ms on (the program prints after its swap), a wait runs from the
// frame it begins after, and an idle program's clock jumps to its timer.
TEST(GlutPrograms, TheInputScriptReachesTheCallbacksOnTheVirtualClock) {
  const fs::path dir = output_dir("input_echo");
  const testing::ProgramRun run = testing::run_program(
      test_program("input_echo"), {}, dir, "facet", true,
      {"FACET_GLUT_EVENTS=key shift+a special f1 click left 10 20 move 5 6 press right 7 8 "
       "move 9 9 release right 9 9 click middle 1 1 menu 5 reshape 64 32 wait 30 key q"});
  ASSERT_EQ(run.status, 0) << run.errors;
  EXPECT_EQ(run.output,
            "    0 reshape 40x30\n"
            "   16 display\n"
            "   16 key 97 at 0,0 modifiers 1\n"
            "   16 special 1 at 0,0\n"
            "   16 mouse 0 down at 10,20\n"
            "   16 mouse 0 up at 10,20\n"
            "   16 passive 5,6\n"
            "   16 mouse 2 down at 7,8\n"
            "   16 motion 9,9\n"
            "   16 mouse 2 up at 9,9\n"
            "   16 menu 5\n"
            "   16 reshape 64x32\n"
            "   33 display\n"
            "  250 timer 7\n"
            "  516 key 113 at 1,1 modifiers 0\n");
}

// The fonts' metrics are GLUT's: every width, length and height, and where text leaves the
// raster position and the modelview matrix, as freeglut prints them; Facet's glyphs (its own)
// are drawn inside the boxes those metrics give.
TEST(GlutPrograms, TheFontsHaveGlutsMetrics) {
  const fs::path dir = output_dir("font_metrics");
  const std::string program = test_program("font_metrics");
  const testing::ProgramRun freeglut = run_on_freeglut(program, {}, dir, 1);
  ASSERT_EQ(freeglut.status, 0) << freeglut.errors;
  const testing::ProgramRun facet = run_on_facet(program, {}, dir, 1);
  ASSERT_EQ(facet.status, 0) << facet.errors;
  EXPECT_EQ(facet.output, freeglut.output);
  EXPECT_EQ(facet.output.find("none lit"), std::string::npos) << facet.output;
  EXPECT_EQ(facet.output.find("some outside its box"), std::string::npos) << facet.output;
  EXPECT_NE(facet.output.find("none outside its box"), std::string::npos);
}

// The rest of GLUT's API says and does what freeglut's does (glut_api.c prints it), and the
// program's own error and warning handlers get GLUT's messages as freeglut gives them.
TEST(GlutPrograms, TheRestOfTheApiIsFreegluts) {
  const fs::path dir = output_dir("glut_api");
  const std::string program = test_program("glut_api");
  for (const char* argument : {"", "error", "warning"}) {
    SCOPED_TRACE(argument);
    std::vector<std::string> args;
    if (*argument != '\0') args.push_back(argument);
    const testing::ProgramRun freeglut = run_on_freeglut(program, args, dir, 100);
    const testing::ProgramRun facet = run_on_facet(program, args, dir, 100);
    EXPECT_EQ(facet.output, freeglut.output);
    if (std::string_view(argument) == "error") {
      // (freeglut 3.4 crashes after the program's error handler returns; Facet exits 1.)
      EXPECT_EQ(facet.status, 1);
      continue;
    }
    EXPECT_EQ(facet.status, freeglut.status) << facet.errors;
    // (freeglut also warns that it found no spaceball daemon to ask; Facet has none to look
    // for.)
    std::string expected = freeglut.errors;
    const std::string spaceball = "fgInitialiseSpaceball failed\n\n";
    if (const std::size_t at = expected.find(spaceball); at != std::string::npos)
      expected.erase(expected.rfind("freeglut (", at),
                     at + spaceball.size() - expected.rfind("freeglut (", at));
    EXPECT_EQ(facet.errors, expected);
  }
}

// A script choosing a value no menu of the window has: one line naming it, exit 2.
TEST(GlutPrograms, AMenuChoiceNoMenuHasIsOneLineAndExit2) {
  const fs::path dir = output_dir("input_echo_bad_menu");
  const testing::ProgramRun run = testing::run_program(test_program("input_echo"), {}, dir, "facet",
                                                       true, {"FACET_GLUT_EVENTS=menu 6"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.errors,
            "facet glut: FACET_GLUT_EVENTS: no menu of window 1 has an entry of value 6\n");
}

// freeglut's own message and status, and Facet's the same.
void expect_fatal_as_freeglut(const std::string& program, const std::string& message) {
  const fs::path dir = output_dir(program);
  const testing::ProgramRun freeglut =
      testing::run_program(test_program(program), {}, dir, "freeglut", false);
  const testing::ProgramRun facet =
      testing::run_program(test_program(program), {}, dir, "facet", true);
  EXPECT_EQ(freeglut.status, 1);
  EXPECT_EQ(facet.status, 1);
  EXPECT_EQ(facet.errors, freeglut.errors);
  EXPECT_NE(facet.errors.find(message), std::string::npos) << facet.errors;
}

TEST(GlutPrograms, ACallBeforeGlutInitIsFatalAsInFreeglut) {
  expect_fatal_as_freeglut("no_init",
                           "Function <glutCreateWindow> called without first calling 'glutInit'.");
}

// (freeglut's glutInit needs a display: here it runs in an X server of its own.)
TEST(GlutPrograms, ACallWithoutACurrentWindowIsFatalAsInFreeglut) {
  const fs::path dir = output_dir("no_window");
  const std::string program = test_program("no_window");
  const testing::ProgramRun freeglut =
      testing::run_program("/usr/bin/xvfb-run", xvfb({program}), dir, "freeglut", false,
                           {"ASAN_OPTIONS=detect_leaks=0", "TSAN_OPTIONS=report_bugs=0"});
  const testing::ProgramRun facet = testing::run_program(program, {}, dir, "facet", true);
  EXPECT_EQ(freeglut.status, 1);
  EXPECT_EQ(facet.status, 1);
  EXPECT_EQ(facet.errors, freeglut.errors);
  EXPECT_EQ(facet.errors, "freeglut (" + program +
                              "):  ERROR:  Function <glutSwapBuffers> called with no current "
                              "window defined.\n");
}

// A context GLUT cannot make: freeglut's message (its format, as glutCreateWindow reports a
// context its driver refuses) and exit 1.
TEST(GlutPrograms, AContextVersionFacetLacksIsRefused) {
  const fs::path dir = output_dir("core_profile");
  const std::string program = test_program("core_profile");
  const testing::ProgramRun facet = testing::run_program(program, {}, dir, "facet", true);
  EXPECT_EQ(facet.status, 1);
  EXPECT_EQ(facet.errors, "freeglut (" + program +
                              "): Unable to create OpenGL 3.2 context (flags 0, profile 1)\n");
}

}  // namespace
}  // namespace facet
