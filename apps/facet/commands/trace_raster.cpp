// `facet trace line|circle|ellipse`: the decision tables of the scan-conversion algorithms and
// every pixel they plot, in plotting order.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/dda_line.hpp"
#include "facet/raster/midpoint_circle.hpp"
#include "facet/raster/midpoint_ellipse.hpp"
#include "facet/raster/midpoint_line.hpp"
#include "facet/raster/polygon_fill.hpp"

namespace facet::cli {
namespace {

void print_result(Context& context, bool json, const std::string& algorithm, const Trace& trace,
                  const std::vector<glm::ivec2>& pixels) {
  if (json) {
    nlohmann::json p = nlohmann::json::array();
    for (glm::ivec2 v : pixels) p.push_back({v.x, v.y});
    print_json(context.out,
               {{"algorithm", algorithm}, {"pixels", p}, {"steps", steps_to_json(trace)}});
    return;
  }
  context.out << algorithm << "\n";
  print_steps(context.out, trace, "  ");
  context.out << pixels.size() << " pixels:";
  for (glm::ivec2 v : pixels) context.out << " (" << v.x << ", " << v.y << ")";
  context.out << "\n";
}

glm::ivec2 parse_center(const std::string& text) {
  if (text.empty()) return {0, 0};
  const auto v = parse_points(text, 2, "--center");
  if (v.size() != 1 || v[0][0] != std::floor(v[0][0]) || v[0][1] != std::floor(v[0][1])) {
    throw_invalid_argument("--center", text, "expected integer X,Y");
  }
  return {static_cast<int>(v[0][0]), static_cast<int>(v[0][1])};
}

}  // namespace

void add_trace_raster(CLI::App& parent, Context& context) {
  struct LineOptions {
    std::string algo = "bresenham";
    std::vector<double> coords;
    bool json = false;
  };
  auto line = std::make_shared<LineOptions>();
  CLI::App* l = parent.add_subcommand("line", "Scan-convert a line, showing the decision table");
  l->add_option("--algo", line->algo, "dda, bresenham (default) or midpoint");
  l->add_option("coords", line->coords, "X0 Y0 X1 Y1")->required()->expected(4);
  l->add_flag("--json", line->json, "print JSON instead of text");
  l->footer("Example: facet trace line --algo bresenham 20 10 30 18");
  l->callback([line, &context] {
    context.action = [line, &context] {
      const auto& c = line->coords;
      Trace trace;
      std::vector<glm::ivec2> pixels;
      auto integer = [&](double v, const char* what) {
        if (v != std::floor(v))
          throw_invalid_argument(what, v, "must be an integer for " + line->algo);
        return static_cast<int>(v);
      };
      if (line->algo == "dda") {
        pixels = raster::dda_line_pixels(c[0], c[1], c[2], c[3], &trace);
      } else if (line->algo == "bresenham" || line->algo == "midpoint") {
        const int x0 = integer(c[0], "X0"), y0 = integer(c[1], "Y0"), x1 = integer(c[2], "X1"),
                  y1 = integer(c[3], "Y1");
        pixels = line->algo == "bresenham" ? raster::bresenham_line_pixels(x0, y0, x1, y1, &trace)
                                           : raster::midpoint_line_pixels(x0, y0, x1, y1, &trace);
      } else {
        throw_invalid_argument("--algo", line->algo, "one of dda, bresenham, midpoint");
      }
      print_result(context, line->json, line->algo, trace, pixels);
    };
  });

  struct CircleOptions {
    std::string algo = "midpoint";
    int radius = 0;
    std::string center;
    bool json = false;
  };
  auto circle = std::make_shared<CircleOptions>();
  CLI::App* c = parent.add_subcommand(
      "circle", "Scan-convert a circle, showing the first octant's decisions");
  c->add_option("--algo", circle->algo, "midpoint (default) or bresenham");
  c->add_option("radius", circle->radius, "R, an integer")->required();
  c->add_option("--center", circle->center, "integer X,Y (default 0,0)");
  c->add_flag("--json", circle->json, "print JSON instead of text");
  c->callback([circle, &context] {
    context.action = [circle, &context] {
      raster::CircleAlgorithm algorithm;
      if (circle->algo == "midpoint")
        algorithm = raster::CircleAlgorithm::kMidpoint;
      else if (circle->algo == "bresenham")
        algorithm = raster::CircleAlgorithm::kBresenham;
      else
        throw_invalid_argument("--algo", circle->algo, "one of midpoint, bresenham");
      const glm::ivec2 centre = parse_center(circle->center);
      Trace trace;
      const auto pixels =
          raster::circle_pixels(algorithm, centre.x, centre.y, circle->radius, &trace);
      print_result(context, circle->json, circle->algo + " circle", trace, pixels);
    };
  });

  struct EllipseOptions {
    int rx = 0, ry = 0;
    std::string center;
    bool json = false;
  };
  auto ellipse = std::make_shared<EllipseOptions>();
  CLI::App* e =
      parent.add_subcommand("ellipse", "Scan-convert an ellipse, showing both regions' decisions");
  e->add_option("rx", ellipse->rx, "RX, an integer")->required();
  e->add_option("ry", ellipse->ry, "RY, an integer")->required();
  e->add_option("--center", ellipse->center, "integer X,Y (default 0,0)");
  e->add_flag("--json", ellipse->json, "print JSON instead of text");
  e->callback([ellipse, &context] {
    context.action = [ellipse, &context] {
      const glm::ivec2 centre = parse_center(ellipse->center);
      Trace trace;
      const auto pixels =
          raster::ellipse_pixels(centre.x, centre.y, ellipse->rx, ellipse->ry, &trace);
      print_result(context, ellipse->json, "midpoint ellipse", trace, pixels);
    };
  });

  struct FillOptions {
    std::string polygon, rule = "evenodd";
    int width = 0, height = 0;
    bool json = false;
  };
  auto fill = std::make_shared<FillOptions>();
  CLI::App* f = parent.add_subcommand(
      "fill", "Scan-line fill a polygon, showing the edge table, active edges and spans");
  f->add_option("--polygon", fill->polygon, "the polygon \"x,y x,y ...\"")->required();
  f->add_option("--rule", fill->rule, "evenodd (default) or nonzero");
  f->add_option("--canvas", fill->width,
                "side of the square canvas (default: the polygon's bounds)");
  f->add_flag("--json", fill->json, "print JSON instead of text");
  f->callback([fill, &context] {
    context.action = [fill, &context] {
      std::vector<glm::dvec2> poly;
      double right = 1, top = 1;
      for (const auto& v : parse_points(fill->polygon, 2, "--polygon")) {
        poly.push_back({v[0], v[1]});
        right = std::max(right, v[0]);
        top = std::max(top, v[1]);
      }
      raster::FillRule rule;
      if (fill->rule == "evenodd")
        rule = raster::FillRule::kEvenOdd;
      else if (fill->rule == "nonzero")
        rule = raster::FillRule::kNonZero;
      else
        throw_invalid_argument("--rule", fill->rule, "one of evenodd, nonzero");
      const int w =
          fill->width > 0 ? fill->width : static_cast<int>(std::min(4096.0, std::ceil(right) + 1));
      const int h =
          fill->width > 0 ? fill->width : static_cast<int>(std::min(4096.0, std::ceil(top) + 1));
      Trace trace;
      const auto spans = raster::polygon_spans(poly, rule, w, h, &trace);
      nlohmann::json js = nlohmann::json::array();
      for (const raster::Span& s : spans)
        js.push_back({{"y", s.y}, {"x_begin", s.x_begin}, {"x_end", s.x_end}});
      if (fill->json) {
        print_json(context.out,
                   {{"rule", fill->rule}, {"spans", js}, {"steps", steps_to_json(trace)}});
        return;
      }
      print_steps(context.out, trace, "  ");
      context.out << "spans (pixels x_begin .. x_end - 1):\n";
      for (const raster::Span& s : spans) {
        context.out << "  y = " << s.y << ": " << s.x_begin << " .. " << s.x_end - 1 << "\n";
      }
    };
  });

  struct InsideOptions {
    std::string polygon, point;
    bool json = false;
  };
  auto in = std::make_shared<InsideOptions>();
  CLI::App* t = parent.add_subcommand(
      "inside", "Test a point against a polygon by crossing count and by winding number");
  t->add_option("--polygon", in->polygon, "the polygon \"x,y x,y ...\"")->required();
  t->add_option("--point", in->point, "X,Y")->required();
  t->add_flag("--json", in->json, "print JSON instead of text");
  t->callback([in, &context] {
    context.action = [in, &context] {
      std::vector<glm::dvec2> poly;
      for (const auto& v : parse_points(in->polygon, 2, "--polygon")) poly.push_back({v[0], v[1]});
      if (poly.size() < 3)
        throw_invalid_argument("--polygon", in->polygon, "needs at least 3 vertices");
      const auto q = parse_points(in->point, 2, "--point");
      const glm::dvec2 p{q[0][0], q[0][1]};
      const int crossings = raster::crossing_count(poly, p);
      const int winding = raster::winding_number(poly, p);
      if (in->json) {
        print_json(context.out, {{"crossings", crossings},
                                 {"even_odd", crossings % 2 == 1},
                                 {"winding", winding},
                                 {"nonzero", winding != 0}});
        return;
      }
      context.out << "crossing count: a ray from the point towards +x crosses " << crossings
                  << " edges: " << (crossings % 2 ? "odd, inside" : "even, outside")
                  << " by the even-odd rule\n"
                  << "winding number: " << winding << ": " << (winding ? "inside" : "outside")
                  << " by the non-zero rule\n";
    };
  });
}

}  // namespace facet::cli
