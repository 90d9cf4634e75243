// The CLI in-process: exit statuses, one-line errors, and the output of each command.
#include "cli.hpp"

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "facet/core/file_io.hpp"
#include "facet/core/image_file.hpp"
#include "support/temp_dir.hpp"

namespace facet::cli {
namespace {

using facet::testing::TempDir;

struct Result {
  int status;
  std::string out;
  std::string err;
};

Result run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int status = run(args, out, err);
  return {status, out.str(), err.str()};
}

// An error is exactly one line starting with "facet: ".
void expect_one_line_error(const Result& r, int status, const std::string& needle) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(r.err.rfind("facet: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(Cli, HelpAndVersion) {
  Result r = run_cli({"--help"});
  EXPECT_EQ(r.status, kExitOk);
  for (const char* command : {"convert", "demo", "info", "trace"}) {
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
  }
  r = run_cli({"--version"});
  EXPECT_EQ(r.status, kExitOk);
  EXPECT_EQ(r.out.rfind("facet 0.", 0), 0u) << r.out;
  for (const char* command : {"convert", "demo", "info", "trace"}) {
    r = run_cli({command, "--help"});
    EXPECT_EQ(r.status, kExitOk) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
  }
  r = run_cli({"trace", "color", "--help"});
  EXPECT_NE(r.out.find("--from"), std::string::npos);
  EXPECT_EQ(run_cli({}).status, kExitUsage);
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  expect_one_line_error(run_cli({"frobnicate"}), kExitUsage, "frobnicate");
  expect_one_line_error(run_cli({"convert", "only-one.png"}), kExitUsage, "output");
  expect_one_line_error(run_cli({"info", "--bogus", "x.png"}), kExitUsage, "--bogus");
  expect_one_line_error(run_cli({"trace"}), kExitUsage, "subcommand");
  expect_one_line_error(run_cli({"trace", "color", "--from", "rgb", "--to", "hsb", "1", "0", "0"}),
                        kExitUsage, "--to = hsb: unknown colour model");
  expect_one_line_error(run_cli({"trace", "color", "--from", "rgb", "--to", "hsv", "1", "x", "0"}),
                        kExitUsage, "colour component = x: not a finite number");
  expect_one_line_error(run_cli({"trace", "color", "--from", "rgb", "--to", "hsv", "1", "2", "0"}),
                        kExitUsage, "rgb component G = 2");
  expect_one_line_error(run_cli({"demo", "no-such-demo"}), kExitUsage, "no such demo");
  expect_one_line_error(run_cli({"demo", "--size", "0x10"}), kExitUsage, "--size");
  expect_one_line_error(run_cli({"demo", "--size", "wide"}), kExitUsage, "WIDTHxHEIGHT");
  expect_one_line_error(run_cli({"demo", "--size", "40000x10"}), kExitUsage, "limit");
  expect_one_line_error(run_cli({"demo", "-o", "x.gif"}), kExitUsage, "unknown image extension");
  expect_one_line_error(run_cli({"demo", "--threads", "-5"}), kExitUsage, "--threads");
}

TEST(Cli, InputErrorsExitOneAndNameTheFile) {
  TempDir dir;
  expect_one_line_error(run_cli({"info", dir.file("missing.png")}), kExitInput,
                        "missing.png: cannot open");
  const std::string bad = dir.write("bad.ppm", "P6 4 4 255\n\x01\x02");
  expect_one_line_error(run_cli({"info", bad}), kExitInput, "bad.ppm:");
  expect_one_line_error(run_cli({"convert", bad, dir.file("out.png")}), kExitInput,
                        "truncated pixel data");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.png"))) << "no output on failure";
  expect_one_line_error(run_cli({"convert", dir.write("t.txt", "text"), dir.file("o.png")}),
                        kExitInput, "not a PNG or Netpbm");
  expect_one_line_error(run_cli({"demo", "-o", dir.file("no/dir/x.png"), "--size", "8x8"}),
                        kExitInput, "cannot create");
  EXPECT_EQ(dir.listing(), "bad.ppm t.txt");
}

TEST(Cli, ConvertBetweenFormats) {
  TempDir dir;
  const std::string ppm = dir.write("in.ppm", "P3 2 1 255\n255 0 0  0 0 255\n");
  ASSERT_EQ(run_cli({"convert", ppm, dir.file("a.png")}).status, kExitOk);
  Result r = run_cli({"convert", dir.file("a.png"), dir.file("b.pgm"), "--plain"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const auto bytes = read_file(dir.file("b.pgm"));
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "P2\n2 1\n255\n76 29\n");
  ASSERT_EQ(run_cli({"convert", dir.file("a.png"), dir.file("c.ppm")}).status, kExitOk);
  const auto rgb = std::get<ImageRgb8>(read_image(dir.file("c.ppm")));
  EXPECT_EQ(rgb(0, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(rgb(1, 0), (Rgb8{0, 0, 255}));
}

TEST(Cli, InfoAsTextAndJson) {
  TempDir dir;
  const std::string pgm = dir.write("g.pgm", "P2 3 2 65535\n0 0 0 0 0 0\n");
  Result r = run_cli({"info", pgm});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_EQ(r.out, pgm + ": PGM (plain), 3x2, 1 channel (gray8), 16-bit samples, maxval 65535\n");
  r = run_cli({"info", "--json", pgm});
  ASSERT_EQ(r.status, kExitOk);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 3);
  EXPECT_EQ(j["height"], 2);
  EXPECT_EQ(j["format"], "PGM");
  EXPECT_EQ(j["channels"], 1);
}

TEST(Cli, TraceColorShowsTheSteps) {
  Result r = run_cli({"trace", "color", "--from", "rgb", "--to", "hsv", "0.2", "0.4", "0.6"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("1. max: largest of R, G, B  [max = 0.6]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("min = 0.2"), std::string::npos);
  EXPECT_NE(r.out.find("delta = 0.4"), std::string::npos);
  EXPECT_NE(r.out.find("sector: B is the maximum"), std::string::npos);
  EXPECT_NE(r.out.find("result: hsv (H = 210, S = 0.666667, V = 0.6)"), std::string::npos) << r.out;
  // Comma-separated values, negative values, and JSON.
  r = run_cli({"trace", "color", "--from", "yiq", "--to", "rgb", "--json", "1,0,0"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["from"], "yiq");
  EXPECT_NEAR(j["result"]["R"].get<double>(), 1.0, 1e-9);
  EXPECT_FALSE(j["steps"].empty());
  EXPECT_EQ(
      run_cli({"trace", "color", "--from", "yiq", "--to", "rgb", "0.5", "-0.1", "0.1"}).status,
      kExitOk);
}

TEST(Cli, DemoListAndRender) {
  Result r = run_cli({"demo", "--list"});
  ASSERT_EQ(r.status, kExitOk);
  for (const char* name : {"color-plate", "hsv-wheel", "rgb-cube", "chromaticity"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  TempDir dir;
  const std::string out = dir.file("plate.png");
  r = run_cli({"demo", "-o", out, "--size", "96x40", "--threads", "2"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_EQ(r.out, out + "\n");
  const ImageFileInfo info = read_image_info(out);
  EXPECT_EQ(info.width, 96);
  EXPECT_EQ(info.height, 40);
  r = run_cli({"demo", "rgb-cube", "-o", dir.file("cube.ppm"), "--size", "32x32", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["demo"], "rgb-cube");
}

}  // namespace
}  // namespace facet::cli
