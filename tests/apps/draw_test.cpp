// `facet draw`: the language's commands against the raster and clip modules they reach, errors
// with line numbers, and the golden pictures of examples/draw.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "draw/script.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_compare.hpp"
#include "facet/core/image_file.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/bspline.hpp"
#include "facet/geom/interpolating_splines.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/dda_line.hpp"
#include "support/golden.hpp"
#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace facet::draw {
namespace {

ImageRgba8 draw(const std::string& script) {
  return run_script(script, "test").image;
}

std::string error_of(const std::string& script) {
  try {
    run_script(script, "test.draw");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << script;
  return "";
}

int count(const ImageRgba8& image, Rgba8 c) {
  int n = 0;
  for (const Rgba8& p : image.pixels()) n += p == c;
  return n;
}

const Rgba8 kWhite{255, 255, 255, 255}, kBlack{0, 0, 0, 255}, kRed{255, 0, 0, 255};

TEST(Draw, AlgorithmLinesPlotTheirOwnPixels) {
  const ImageRgba8 image = draw("canvas 40 30 white\ncolor black\nline bresenham 2 3 35 21\n");
  ImageRgba8 expected(40, 30, kWhite);
  raster::bresenham_line(2, 3, 35, 21, [&](int x, int y) { expected(x, y) = kBlack; });
  EXPECT_EQ(std::vector<Rgba8>(image.pixels().begin(), image.pixels().end()),
            std::vector<Rgba8>(expected.pixels().begin(), expected.pixels().end()));
  // Far-away endpoints are clipped to the canvas first: this returns at once.
  const ImageRgba8 far =
      draw("canvas 40 30\nline dda -1e9 -1e9 1e9 1e9\nline midpoint -1e12 15 1e12 15\n");
  EXPECT_EQ(far(20, 20), kBlack);
  EXPECT_EQ(far(5, 15), kBlack);
}

TEST(Draw, AttributesReachTheCanvas) {
  const ImageRgba8 image = draw(
      "canvas 60 40 black\n"
      "color red\nwidth 6\ncap square\nline 10 20 50 20\n"  // covers x 7..53, y 17..23
      "color 0,0,255\npattern checker 4 white black shape\nrect 0 0 8 8\n");
  EXPECT_EQ(image(7, 20), kRed);
  EXPECT_EQ(image(52, 22), kRed);
  EXPECT_EQ(image(6, 20), kBlack);
  EXPECT_EQ(image(0, 0), kBlack);  // the checker's first quarter is the background colour
  EXPECT_EQ(image(0, 6), kWhite);  // the next row of squares starts with the foreground
}

TEST(Draw, PolygonFillRulesAndSeedFills) {
  const std::string star = "polygon 10 10 50 10 15 40 30 0 45 40";
  const ImageRgba8 even = draw("canvas 60 50 white\ncolor black\n" + star + " evenodd\n");
  const ImageRgba8 nonzero = draw("canvas 60 50 white\ncolor black\n" + star + " nonzero\n");
  EXPECT_GT(count(nonzero, kBlack), count(even, kBlack));  // the pentagon in the middle
  const ImageRgba8 filled =
      draw("canvas 40 40 white\ncolor black\ncircle 20 20 10\ncolor red\nboundary 20 20 4 black\n");
  EXPECT_EQ(filled(20, 20), kRed);
  EXPECT_EQ(filled(2, 2), kWhite);
  const ImageRgba8 flooded = draw("canvas 20 20 white\ncolor red\nflood 3 3 8\n");
  EXPECT_EQ(count(flooded, kRed), 400);
}

// Every line clipper gives the same picture; polygons clip the same by Sutherland–Hodgman and
// by Weiler–Atherton against a window.
TEST(Draw, ClipCommandsUseTheTextbookClippers) {
  const std::string lines =
      "line 0 0 79 59\nline -20 30 100 35\nline 40 -10 45 100\nline 5 50 70 2\n";
  const ImageRgba8 reference = draw("canvas 80 60\nclip window 10 10 60 45\n" + lines);
  auto near_black = [](const ImageRgba8& image, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (image.view().contains(x + dx, y + dy) && image(x + dx, y + dy) == kBlack) return true;
      }
    }
    return false;
  };
  for (const char* algo : {"cohen-sutherland", "cyrus-beck", "nln", "midpoint"}) {
    const ImageRgba8 image = draw(
        std::string("canvas 80 60\nclip window 10 10 60 45\nclip lines ") + algo + "\n" + lines);
    if (std::string(algo) != "midpoint") {
      EXPECT_EQ(compare(image, reference).differing_pixels, 0) << algo;
      continue;
    }
    // Midpoint subdivision finds the crossings to within 1e-13, not exactly: an endpoint a hair
    // left of x = 10 starts the line from pixel 9, which shifts its pixels by at most one.
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 80; ++x) {
        if (image(x, y) == kBlack) {
          EXPECT_TRUE(near_black(reference, x, y)) << x << "," << y;
        }
        if (reference(x, y) == kBlack) {
          EXPECT_TRUE(near_black(image, x, y)) << x << "," << y;
        }
      }
    }
  }
  EXPECT_EQ(reference(5, 5), kWhite);  // outside the window
  EXPECT_EQ(reference(30, 22), kBlack);
  const std::string polygon = "polygon 0 0 70 5 35 58 nonzero\n";
  const ImageRgba8 sh = draw("canvas 80 60\nclip window 10 10 60 45\n" + polygon);
  const ImageRgba8 wa =
      draw("canvas 80 60\nclip window 10 10 60 45\nclip polygons weiler-atherton\n" + polygon);
  EXPECT_EQ(compare(sh, wa).differing_pixels, 0);
  // Clipping the polygon keeps exactly its pixels inside the window.
  const ImageRgba8 whole = draw("canvas 80 60\n" + polygon);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      const bool inside = x >= 10 && x < 60 && y >= 10 && y < 45;
      ASSERT_EQ(sh(x, y), inside ? whole(x, y) : kWhite) << x << "," << y;
    }
  }
  // A concave clip polygon works for Weiler–Atherton and is refused where convexity is needed.
  const std::string concave = "clip polygon 10 10 70 10 70 50 40 20 10 50\n";
  EXPECT_NO_THROW(draw("canvas 80 60\n" + concave + "clip polygons weiler-atherton\n" + polygon));
  EXPECT_NE(error_of("canvas 80 60\n" + concave + "line 0 0 10 10\n").find("convex"),
            std::string::npos);
}

TEST(Draw, ErrorsNameTheLine) {
  EXPECT_EQ(error_of("canvas 10 10\n\n# comment\nline 0 0 1\n"), "test.draw:4: line: missing y1");
  EXPECT_EQ(error_of("circle 1 1 1\n").rfind("test.draw:1: circle: comes before", 0), 0u);
  EXPECT_EQ(error_of("canvas 10 10\nwobble\n"),
            "test.draw:2: wobble: unknown command (see docs/draw-language.md)");
  EXPECT_NE(error_of("canvas 10 10\ncolor #12345\n").find("test.draw:2:"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\ntext 1 1 \"open\n").find("unterminated"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\nflood 10 10\n").find("outside"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\nwidth 0\n").find("line width"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\nline 0 0 1 1 1\n").find("unexpected '1'"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\ncircle 5 5 -1\n").find("radius"), std::string::npos);
  EXPECT_NE(error_of("canvas 10 10\nfont \"no/such.ttf\"\n").find("no/such.ttf"),
            std::string::npos);
  EXPECT_NE(error_of("# nothing\n").find("no 'canvas"), std::string::npos);
  EXPECT_NE(error_of("canvas 40000 10\n").find("[1, 32768]"), std::string::npos);
}

TEST(Draw, CommandLineWritesNothingOnError) {
  const facet::testing::TempDir dir;
  const std::string good = dir.write("good.draw", "canvas 8 8 red\n");
  const std::string bad = dir.write("bad.draw", "canvas 8 8\nline 0 0\n");
  const std::string out = dir.file("out.png");
  const nlohmann::json result = cli::testing::run_json({"draw", good, "-o", out});
  EXPECT_EQ(result["width"], 8);
  EXPECT_EQ(read_image_info(out).width, 8);
  std::string err;
  const std::string bad_out = dir.file("bad.png");
  EXPECT_EQ(cli::testing::status_of({"draw", bad, "-o", bad_out}, &err), cli::kExitInput);
  EXPECT_NE(err.find("bad.draw:2: line: missing x1"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(bad_out));
  EXPECT_EQ(cli::testing::status_of({"draw", dir.file("missing.draw"), "-o", bad_out}),
            cli::kExitInput);
}

std::string polyline_command(const std::vector<glm::dvec3>& line) {
  std::string s = "polyline";
  char number[64];
  for (const glm::dvec3& p : line) {
    std::snprintf(number, sizeof number, " %.17g %.17g", p.x, p.y);
    s += number;
  }
  return s + "\n";
}

// Every channel of every pixel within `tolerance` levels.
void expect_same(const ImageRgba8& a, const ImageRgba8& b, int tolerance = 0) {
  ASSERT_EQ(a.width(), b.width());
  int worst = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (auto channel : {&Rgba8::r, &Rgba8::g, &Rgba8::b, &Rgba8::a})
        worst = std::max(worst, std::abs(a(x, y).*channel - b(x, y).*channel));
  EXPECT_LE(worst, tolerance);
}

// A curve command draws exactly the polyline the geom module flattens it to, with the current
// stroke; the control polygon adds its own marks and leaves the stroke state alone.
TEST(Draw, CurvesAreTheirFlattenedPolylines) {
  const std::string head = "canvas 120 90 white\nwidth 3\nantialias on\ncolor navy\n";
  const std::vector<glm::dvec3> p = {{10, 10, 0}, {30, 80, 0}, {90, 85, 0}, {110, 20, 0}};
  expect_same(draw(head + "bezier 10 10 30 80 90 85 110 20\n"),
              draw(head + polyline_command(geom::flatten_bezier(p, 0.2))));
  expect_same(draw(head + "curve-tolerance 2\nbezier 10 10 30 80 90 85 110 20\n"),
              draw(head + polyline_command(geom::flatten_bezier(p, 2))));
  geom::BSpline c{3, geom::clamped_knots(4, 3), p, {}};
  expect_same(draw(head + "bspline 10 10 30 80 90 85 110 20\n"),
              draw(head + polyline_command(geom::flatten_bspline(c, 0.2))));
  c.weights = {1, 3, 0.5, 1};
  expect_same(draw(head + "nurbs knots \"0 0 0 0 1 1 1 1\" 10 10 1 30 80 3 90 85 0.5 110 20 1\n"),
              draw(head + polyline_command(geom::flatten_bspline(c, 0.2))));
  const auto segments = geom::catmull_rom(p);
  std::vector<glm::dvec3> joined;
  for (const auto& s : segments) {
    const std::vector<glm::dvec3> part = geom::flatten_bezier(s, 0.2);
    joined.insert(joined.end(), part.begin() + (joined.empty() ? 0 : 1), part.end());
  }
  expect_same(draw(head + "catmull-rom 10 10 30 80 90 85 110 20\n"),
              draw(head + polyline_command(joined)));
  // Hermite p0 = (10, 10), p1 = (110, 20), tangents 3(p1 − p0) of the Bezier curve above.
  expect_same(draw(head + "hermite 10 10 60 210 110 20 60 -195\n"),
              draw(head + "bezier 10 10 30 80 90 85 110 20\n"), 1);
  // The control polygon: grey marks on the points, the curve's stroke unchanged afterwards.
  const ImageRgba8 marked =
      draw(head +
           "control-polygon 0,200,0\nbezier 10 10 30 80 90 85 110 20\ncontrol-polygon off\n"
           "line 5 45 115 45\n");
  EXPECT_EQ(marked(30, 80), (Rgba8{0, 200, 0, 255}));
  EXPECT_EQ(marked(90, 85), (Rgba8{0, 200, 0, 255}));
  EXPECT_EQ(marked(60, 45), (Rgba8{0, 0, 128, 255}));  // still 3 wide, navy
  EXPECT_EQ(marked(60, 44), (Rgba8{0, 0, 128, 255}));
}

TEST(Draw, CurveErrorsNameTheArgument) {
  EXPECT_NE(error_of("canvas 9 9\nbspline 1 1 2 2 3 3")
                .find("test.draw:2: bspline: degree 3 needs "
                      "at least 4 points"),
            std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\nnurbs knots \"0 1 x\" 1 1 1 2 2 1").find("'x' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\nnurbs degree 1 1 1 1 2 2 -1").find("weight"), std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\nnurbs degree 1 knots \"0 1 2\" 1 1 1 2 2 1").find("knots"),
            std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\ncurve-tolerance 0").find("[0.01, 100]"), std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\nhermite 1 1 2 2 3 3").find("at least 2"), std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\ncardinal 2 1 1 2 2").find("[-1, 1]"), std::string::npos);
  EXPECT_NE(error_of("canvas 9 9\nbezier 1 1").find("at least 2 points"), std::string::npos);
}

// The example pictures. Rendering is deterministic (no threads, no clocks); the tolerance of one
// level on a few pixels allows for a compiler contracting a floating-point expression
// differently.
TEST(Draw, GoldenExamples) {
  for (const char* name : {"strokes", "text", "showcase", "curves"}) {
    const std::string path = facet::testing::examples_dir() + "/draw/" + name + ".draw";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    const std::string script((std::istreambuf_iterator<char>(in)), {});
    const ImageRgba8 image = run_script(script, path).image;
    FACET_EXPECT_GOLDEN(image, std::string("draw_") + name, facet::testing::GoldenTolerance{1, 64});
  }
}

}  // namespace
}  // namespace facet::draw
