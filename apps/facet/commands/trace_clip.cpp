// `facet trace clip-line` and `facet trace clip-polygon`: run a clipping algorithm and print
// its steps — outcodes and chops, the p/q table, entering and leaving parameters, the polygon
// after each clip edge, or the crossings and contours of Weiler–Atherton.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "facet/clip/cohen_sutherland.hpp"
#include "facet/clip/cyrus_beck.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/clip/midpoint_subdivision.hpp"
#include "facet/clip/nicholl_lee_nicholl.hpp"
#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/clip/weiler_atherton.hpp"
#include "facet/core/error.hpp"

namespace facet::cli {
namespace {

clip::ClipWindow parse_window(const std::string& text) {
  const auto v = parse_points(text, 4, "--window");
  if (v.size() != 1) throw_invalid_argument("--window", text, "expected XMIN,YMIN,XMAX,YMAX");
  return clip::ClipWindow::make(v[0][0], v[0][1], v[0][2], v[0][3]);
}

clip::Polygon parse_polygon(const std::string& text, const char* option) {
  clip::Polygon p;
  for (const auto& v : parse_points(text, 2, option)) p.push_back({v[0], v[1]});
  return p;
}

glm::dvec2 parse_point(const std::string& text, const char* what) {
  const auto v = parse_points(text, 2, what);
  if (v.size() != 1) throw_invalid_argument(what, text, "expected X,Y");
  return {v[0][0], v[0][1]};
}

nlohmann::json polygon_json(const clip::Polygon& p) {
  nlohmann::json j = nlohmann::json::array();
  for (glm::dvec2 v : p) j.push_back({clean(v.x), clean(v.y)});
  return j;
}

void add_clip_line(CLI::App& parent, Context& context) {
  struct Options {
    std::string algo, window, window_polygon, p0, p1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      parent.add_subcommand("clip-line", "Clip a segment, showing the algorithm's steps");
  cmd->add_option("--algo", o->algo, "cohen-sutherland, liang-barsky, cyrus-beck, nln or midpoint")
      ->required();
  cmd->add_option("--window", o->window, "XMIN,YMIN,XMAX,YMAX");
  cmd->add_option("--window-polygon", o->window_polygon,
                  "a convex clip polygon \"x,y x,y ...\" (cyrus-beck only)");
  cmd->add_option("p0", o->p0, "X1,Y1")->required();
  cmd->add_option("p1", o->p1, "X2,Y2")->required();
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer(
      "Example: facet trace clip-line --algo cohen-sutherland --window 0,0,10,10 -- -5,3 5,13");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const glm::dvec2 a = parse_point(o->p0, "P1"), b = parse_point(o->p1, "P2");
      if (o->window.empty() == o->window_polygon.empty()) {
        throw Error(ErrorKind::kInvalidArgument,
                    "give exactly one of --window and --window-polygon");
      }
      if (!o->window_polygon.empty() && o->algo != "cyrus-beck") {
        throw_invalid_argument("--window-polygon", o->window_polygon,
                               "only cyrus-beck clips against a polygon");
      }
      Trace trace;
      clip::ClippedSegment s;
      if (!o->window_polygon.empty()) {
        s = clip::cyrus_beck(
            a, b, clip::ConvexWindow(parse_polygon(o->window_polygon, "--window-polygon")), &trace);
      } else {
        const clip::ClipWindow w = parse_window(o->window);
        if (o->algo == "cohen-sutherland")
          s = clip::cohen_sutherland(a, b, w, &trace);
        else if (o->algo == "liang-barsky")
          s = clip::liang_barsky(a, b, w, &trace);
        else if (o->algo == "cyrus-beck")
          s = clip::cyrus_beck(a, b, w, &trace);
        else if (o->algo == "nln")
          s = clip::nicholl_lee_nicholl(a, b, w, &trace);
        else if (o->algo == "midpoint")
          s = clip::midpoint_subdivision(a, b, w, &trace);
        else {
          throw_invalid_argument(
              "--algo", o->algo,
              "one of cohen-sutherland, liang-barsky, cyrus-beck, nln, midpoint");
        }
      }
      if (o->json) {
        nlohmann::json segment = nullptr;
        if (s) segment = {{clean(s->p0.x), clean(s->p0.y)}, {clean(s->p1.x), clean(s->p1.y)}};
        print_json(
            context.out,
            {{"accepted", s.has_value()}, {"segment", segment}, {"steps", steps_to_json(trace)}});
        return;
      }
      print_steps(context.out, trace, "");
      if (s) {
        context.out << "visible: " << format_tuple({s->p0.x, s->p0.y}) << " - "
                    << format_tuple({s->p1.x, s->p1.y}) << "\n";
      } else {
        context.out << "rejected: no part of the segment is visible\n";
      }
    };
  });
}

void add_clip_polygon(CLI::App& parent, Context& context) {
  struct Options {
    std::string algo, polygon, window, clip_polygon;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      parent.add_subcommand("clip-polygon", "Clip a polygon, showing each stage of the algorithm");
  cmd->add_option("--algo", o->algo, "sutherland-hodgman or weiler-atherton")->required();
  cmd->add_option("--polygon", o->polygon, "the subject polygon \"x,y x,y ...\"")->required();
  cmd->add_option("--window", o->window, "a rectangular window XMIN,YMIN,XMAX,YMAX");
  cmd->add_option("--clip-polygon", o->clip_polygon,
                  "a clip polygon \"x,y ...\" (convex for sutherland-hodgman)");
  cmd->add_flag("--json", o->json, "print JSON instead of text");
  cmd->footer(
      "Example: facet trace clip-polygon --algo weiler-atherton --polygon \"0,0 9,0 9,9 6,9 6,3 "
      "3,3 3,9 0,9\" "
      "--window -1,5,10,8");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      if (o->window.empty() == o->clip_polygon.empty()) {
        throw Error(ErrorKind::kInvalidArgument, "give exactly one of --window and --clip-polygon");
      }
      const clip::Polygon subject = parse_polygon(o->polygon, "--polygon");
      clip::Polygon clipper;
      if (!o->window.empty()) {
        const clip::ClipWindow w = parse_window(o->window);
        clipper = {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
      } else {
        clipper = parse_polygon(o->clip_polygon, "--clip-polygon");
      }
      Trace trace;
      clip::Contours result;
      if (o->algo == "sutherland-hodgman") {
        clip::Polygon p = clip::sutherland_hodgman(subject, clip::ConvexWindow(clipper), &trace);
        if (!p.empty()) result.push_back(std::move(p));
      } else if (o->algo == "weiler-atherton") {
        result = clip::weiler_atherton({subject}, {clipper}, &trace);
      } else {
        throw_invalid_argument("--algo", o->algo, "one of sutherland-hodgman, weiler-atherton");
      }
      if (o->json) {
        nlohmann::json polygons = nlohmann::json::array();
        for (const clip::Polygon& p : result) polygons.push_back(polygon_json(p));
        print_json(context.out, {{"polygons", polygons}, {"steps", steps_to_json(trace)}});
        return;
      }
      print_steps(context.out, trace, "");
      context.out << result.size() << (result.size() == 1 ? " polygon" : " polygons") << ":\n";
      for (const clip::Polygon& p : result) {
        context.out << " ";
        for (glm::dvec2 v : p) context.out << " " << format_tuple({v.x, v.y});
        context.out << "\n";
      }
    };
  });
}

}  // namespace

void add_trace_clip(CLI::App& trace, Context& context) {
  add_clip_line(trace, context);
  add_clip_polygon(trace, context);
}

}  // namespace facet::cli
