// The GL test programs (tests/gl/programs/), each a C program built against Debian's Mesa, run
// twice in processes of their own: as built, on Mesa's OSMesa (llvmpipe), and with
// LD_LIBRARY_PATH at Facet's drop-in libraries, on Facet. What they print must be the same, and
// their pictures the same within each program's stated tolerance. On failure both pictures and
// a diff image are written to the build's test-output/gl/.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "facet/core/pnm.hpp"
#include "support/paths.hpp"
#include "support/program_run.hpp"

namespace facet {
namespace {

namespace fs = std::filesystem;

struct ProgramCase {
  const char* name;
  // A pixel differs when a channel differs by more than `tolerance` (0–255); at most
  // `max_differing` pixels may.
  int tolerance;
  int max_differing;
  const char* why;  // what the tolerance allows for
};

// What each program is allowed to differ by, and why.
const ProgramCase kPrograms[] = {
    {"point_parameters", 0, 0,
     "nothing: each point's derived size, rounded to whole pixels, is Mesa's"},
    {"sampler_objects", 3, 6,
     "trilinear filtering in float where llvmpipe weighs texels in 8 bits, within 3/255 "
     "(measured: 4,713 pixels differ by 1, 255 by 2, 51 by 3); far down the nearest-filtered "
     "floor, coordinates that fall on a texel boundary (measured: 3 pixels)"},
    {"shadow_map", 1, 0,
     "the light's depths copied and compared as llvmpipe compares them, nearest and linear, the "
     "depth images kept at Mesa's precision: every pixel in or out of the shadow alike; the "
     "lighting within 1/255 (measured: 27 pixels differ by 1)"},
    {"primitives", 0, 24,
     "one line of the loop, drawn right to left through pixel boundaries: where the diamond rule "
     "leaves the pixel open, llvmpipe's choice depends on the direction (measured: 20 pixels)"},
    {"depth_cubes", 2, 0,
     "colours interpolated in float by other formulas than llvmpipe's, within 2/255"},
    {"triangle_primitives", 1, 30,
     "colours within 1/255 (interpolation round-off); the polygon's outline in line mode, whose "
     "lines pass through pixel boundaries (measured: 25 pixels)"},
    {"clip_stipple", 1, 0,
     "lighting within 1/255 (measured: 11 pixels differ by 1); stipples and clip planes exactly"},
    {"accum", 1, 6,
     "colours within 1/255; a line's end pixels in one or two of the eight jittered passes, "
     "where llvmpipe's diamond-exit test at an end point decides otherwise (measured: 4 pixels, "
     "each off by one pass's eighth)"},
    {"alpha_test", 0, 0, "nothing: alphas compared in 8 bits, as Mesa compares them"},
    {"evaluators", 10, 24,
     "the patches' points, normals and colours evaluated in double (Facet's geom evaluators) "
     "where Mesa evaluates them in float: shading within 10/255 where the surface turns away "
     "fast (measured: 111 pixels differ by 2 to 10); line end pixels and, where the patch is "
     "seen edge-on, nearest texels across a boundary (measured: 16 pixels)"},
    {"feedback", 0, 0,
     "nothing: the feedback buffers are identical (clipped polygons split as Mesa's draw module "
     "splits them), the picture too"},
    {"fog", 1, 0, "fog and colours within 1/255"},
    {"framebuffer_objects", 2, 0,
     "the scene's texture mipmapped and filtered in float where llvmpipe weighs texels in 8 "
     "bits, a linear blit's weights, the samples' colours in float: within 2/255 (measured: 2,338 "
     "pixels differ by 1, 62 by 2); the four-sample edges exactly, the samples where llvmpipe "
     "places them in a framebuffer object"},
    {"glsl_fragment_depth_clip", 1, 0,
     "nothing but rounding: the shader's depths tested, clamped and stored as llvmpipe's, the "
     "clip distances' edges where llvmpipe's; colours within 1/255"},
    {"glsl_instancing", 0, 0,
     "nothing: instances, divisors, restarts, base vertices, gl_VertexID and gl_PointSize as "
     "Mesa's"},
    {"glsl_lighting", 2, 0,
     "lighting per fragment in float by other formulas than llvmpipe's (pow, normalize), within "
     "2/255 (measured: 236 pixels differ by 1, 3 by 2)"},
    {"glsl_shaders", 1, 0,
     "varyings interpolated and the fixed-function state lit in float by other formulas than "
     "llvmpipe's, within 1/255"},
    {"glsl_textures", 2, 0,
     "the levels of detail from the quads' derivatives as llvmpipe takes them, texels filtered "
     "in float where llvmpipe weighs them in 8 bits: within 2/255 (measured: 15,326 pixels differ "
     "by 1, 6 by 2)"},
    {"lighting", 1, 0,
     "the lighting equation in float by other formulas than llvmpipe's, within 1/255 "
     "(measured: 4,272 of 153,600 pixels differ by 1)"},
    {"mipmaps", 4, 0,
     "the levels GLU builds from power-of-two images identical; trilinear filtering through "
     "llvmpipe's level of detail and 8-bit weights, and an image GLU enlarged with other weights "
     "than Facet's, within 4/255 (measured: 91 pixels differ by 3 or 4)"},
    {"nurbs", 16, 250,
     "the surfaces sampled at the sample implementation's rate but on a grid of their own (it "
     "rings its patches with strips at half the rate), so per-vertex lighting and colours differ "
     "a little across the surface and silhouettes and outlines by a pixel or so: within 16/255 "
     "but where the silhouettes, the outlines and the specular highlight fall apart (measured: "
     "161 pixels)"},
    {"occlusion_queries", 0, 0,
     "nothing: the counts identical, the squares on pixel edges in flat colours"},
    {"picking", 1, 0,
     "hit records identical; the scene's colours within 1/255 (measured: 207 pixels differ by "
     "1)"},
    {"pixels", 1, 0,
     "colours within 1/255: blending and the expansion of 5-6-5 pixels (measured: 227 pixels "
     "differ by 1)"},
    {"quadrics", 1, 24,
     "colours within 1/255; line pixels where the vertices — Facet's quadric meshes computed in "
     "double, GLU's sample implementation in float — fall on either side of a pixel boundary "
     "(measured: 13 pixels)"},
    {"display_lists", 0, 0, "nothing: flat and smooth colours that round alike"},
    {"vertex_arrays", 1, 0, "colours within 1/255 (interpolation round-off)"},
    {"two_sided", 1, 0, "lighting within 1/255 (measured: 85 pixels differ by 1)"},
    {"attrib_stack", 0, 0, "nothing: squares on pixel edges in flat colours"},
    {"tessellation", 0, 0,
     "nothing: the regions, their outlines and the edges flagged on their boundaries cover the "
     "pixels GLU's sample implementation's do, the callbacks the same areas and loops"},
    {"state_queries", 0, 0, "nothing: a quad on pixel edges in one colour"},
    {"texture_units", 1, 80,
     "texels within 1/255; where a pixel centre lies within llvmpipe's fixed-point precision of "
     "a texel boundary, NEAREST picks the texel across it (measured: 69 pixels, in the copied, "
     "minified texture, the 3D texture and the cube map)"},
    {"textures", 1, 0,
     "texels filtered and combined in float, within 1/255 of llvmpipe's (measured: 8,649 of "
     "65,536 pixels differ by 1)"},
};

// A GL program's run: its exit status, what it printed and the picture it wrote.
struct GlRun : testing::ProgramRun {
  ImageRgb8 image;
};

// Runs `program` with the output picture's path as its argument, stdout and stderr to files
// named after `tag`; on Facet when `dropin` is set (LD_LIBRARY_PATH at the drop-in libraries),
// else on the system's GL; `extra` adds to the environment.
GlRun run_program(const std::string& program, const fs::path& dir, bool dropin,
                  const std::string& tag_name = "", const std::vector<std::string>& extra = {}) {
  const std::string tag = !tag_name.empty() ? tag_name : dropin ? "facet" : "mesa";
  const fs::path picture = dir / (tag + ".ppm");
  fs::remove(picture);
  GlRun run{testing::run_program(testing::build_dir() + "/tests/gl/programs/" + program,
                                 {picture.string()}, dir, tag, dropin, extra),
            {}};
  if (run.status == 0 && fs::exists(picture)) run.image = std::get<ImageRgb8>(read_pnm(picture));
  return run;
}

class GlProgram : public ::testing::TestWithParam<ProgramCase> {};

TEST_P(GlProgram, RendersAsMesaDoes) {
  const ProgramCase& c = GetParam();
  const fs::path dir = fs::path(testing::test_output_dir()) / "gl" / c.name;
  fs::create_directories(dir);
  const GlRun mesa = run_program(c.name, dir, false);
  const GlRun facet = run_program(c.name, dir, true);
  ASSERT_EQ(mesa.status, 0) << c.name << " failed on Mesa";
  ASSERT_EQ(facet.status, 0) << c.name << " failed on Facet";
  EXPECT_EQ(facet.output, mesa.output) << c.name << " printed differently on Facet";
  ASSERT_EQ(facet.image.width(), mesa.image.width());
  ASSERT_EQ(facet.image.height(), mesa.image.height());
  const ImageDiff diff = compare(mesa.image, facet.image, c.tolerance);
  EXPECT_LE(diff.differing_pixels, c.max_differing)
      << c.name << ": " << diff.differing_pixels << " pixels differ by more than " << c.tolerance
      << " (largest difference " << diff.max_diff << "); allowed: " << c.why << "; see " << dir;
  if (diff.differing_pixels > c.max_differing)
    write_image((dir / "diff.png").string(), diff_image(mesa.image, facet.image, c.tolerance));
}

// FACET_GL_DEBUG=1: one line on stderr for each error, naming the entry point; none without it.
TEST(GlEnvironment, DebugPrintsEachErrorWithItsFunction) {
  const fs::path dir = fs::path(testing::test_output_dir()) / "gl" / "debug";
  fs::create_directories(dir);
  const GlRun quiet = run_program("state_queries", dir, true, "quiet");
  const GlRun debug = run_program("state_queries", dir, true, "debug", {"FACET_GL_DEBUG=1"});
  ASSERT_EQ(quiet.status, 0);
  ASSERT_EQ(debug.status, 0);
  EXPECT_EQ(quiet.errors.find("facet gl:"), std::string::npos) << quiet.errors;
  for (const char* line :
       {"facet gl: glEnable: GL_INVALID_ENUM: capability 0x1234 is not accepted",
        "facet gl: glViewport: GL_INVALID_VALUE: a size is negative",
        "facet gl: glPopMatrix: GL_STACK_UNDERFLOW",
        "facet gl: glMatrixMode: GL_INVALID_OPERATION: called between glBegin and glEnd"})
    EXPECT_NE(debug.errors.find(line), std::string::npos) << line << " not in:\n" << debug.errors;
  EXPECT_EQ(debug.output, quiet.output);  // printing changes nothing else
}

// FACET_THREADS: any number of worker threads, none included, draws the same pixels.
TEST(GlEnvironment, EveryThreadCountDrawsTheSamePixels) {
  const fs::path dir = fs::path(testing::test_output_dir()) / "gl" / "threads";
  fs::create_directories(dir);
  for (const char* program : {"depth_cubes", "lighting", "triangle_primitives", "vertex_arrays"}) {
    const GlRun none = run_program(program, dir, true, "threads0", {"FACET_THREADS=0"});
    ASSERT_EQ(none.status, 0) << program;
    ASSERT_GT(none.image.width(), 0) << program;
    for (const char* threads : {"FACET_THREADS=1", "FACET_THREADS=3"}) {
      const GlRun some = run_program(program, dir, true, "threads", {threads});
      ASSERT_EQ(some.status, 0) << program;
      EXPECT_TRUE(compare(none.image, some.image).identical()) << program << " with " << threads;
      EXPECT_EQ(some.output, none.output) << program;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Programs, GlProgram, ::testing::ValuesIn(kPrograms),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace facet
