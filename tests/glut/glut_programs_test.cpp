// GLUT programs built against Debian's freeglut (examples/glut/, glut/programs/), run in
// processes of their own on Facet through the drop-in libglut, headless: the pictures they
// present, how they end, and GLUT's fatal errors — those checked against freeglut itself,
// which reports them before it needs a display.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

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
       "move 9 9 release right 9 9 reshape 64 32 wait 30 key q"});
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
            "   16 reshape 64x32\n"
            "   33 display\n"
            "  250 timer 7\n"
            "  516 key 113 at 9,9 modifiers 0\n");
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

// (freeglut's glutInit needs a display, so here the message is freeglut's format: the program's
// name as glutInit was given it, then the message.)
TEST(GlutPrograms, ACallWithoutACurrentWindowIsFatalAsInFreeglut) {
  const fs::path dir = output_dir("no_window");
  const std::string program = test_program("no_window");
  const testing::ProgramRun facet = testing::run_program(program, {}, dir, "facet", true);
  EXPECT_EQ(facet.status, 1);
  EXPECT_EQ(facet.errors, "freeglut (" + program +
                              "):  ERROR:  Function <glutSwapBuffers> called with no current "
                              "window defined.\n");
}

}  // namespace
}  // namespace facet
