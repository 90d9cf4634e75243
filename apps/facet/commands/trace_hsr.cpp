// `facet trace depth-sort | warnock | bsp SCENE`: the hidden-surface methods' decisions on a
// scene file's polygons (in window space, after lighting): depth sort's order with the test that
// cleared each pair, its moves and splits; Warnock's quadtree with each area's decision; a BSP
// tree and its back-to-front order for an eye.
#include <memory>
#include <string>

#include "commands/command.hpp"
#include "commands/matrix_text.hpp"
#include "commands/options.hpp"
#include "facet/core/error.hpp"
#include "facet/hsr/bsp_tree.hpp"
#include "facet/hsr/depth_sort.hpp"
#include "facet/hsr/warnock.hpp"
#include "facet/scene/hsr_scene.hpp"
#include "facet/scene/scene_file.hpp"

namespace facet::cli {
namespace {

struct SceneOptions {
  std::string scene, size;
  bool json = false;
};

void add_scene_options(CLI::App* cmd, SceneOptions& o) {
  cmd->add_option("scene", o.scene, "a scene file (.json)")->required();
  cmd->add_option("--size", o.size, "image size WIDTHxHEIGHT (overrides the scene's)");
  cmd->add_flag("--json", o.json, "print JSON instead of text");
}

hsr::PolygonSet load_polygons(const SceneOptions& o, hsr::HsrScene* scene_out = nullptr) {
  scene::SizeOverride size;
  if (!o.size.empty()) {
    const Size s = parse_size(o.size, "--size");
    size = {s.width, s.height};
  }
  const hsr::HsrScene h = scene::hsr_scene(scene::load_scene(o.scene, size));
  if (scene_out) *scene_out = h;
  return hsr::polygons_of(h);
}

nlohmann::json polygon_json(const hsr::ScreenPolygon& p) {
  nlohmann::json v = nlohmann::json::array();
  for (const glm::dvec3& q : p.vertices) v.push_back({clean(q.x), clean(q.y), clean(q.z)});
  return {{"source", p.source}, {"vertices", v}};
}

void add_depth_sort(CLI::App& trace, Context& context) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* cmd =
      trace.add_subcommand("depth-sort", "Depth sort's tests, moves and splits on a scene");
  add_scene_options(cmd, *o);
  cmd->footer("Example: facet trace depth-sort examples/scenes/cubes.json --size 320x240 --json");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      const hsr::PolygonSet set = load_polygons(*o);
      const hsr::DepthSortResult r = hsr::depth_sort(set.polygons, true);
      using Kind = hsr::DepthSortEvent::Kind;
      const auto kind_name = [](Kind k) {
        return k == Kind::kCleared ? "cleared"
               : k == Kind::kMoved ? "moved"
               : k == Kind::kSplit ? "split"
                                   : "painted";
      };
      if (o->json) {
        nlohmann::json polygons = nlohmann::json::array(), events = nlohmann::json::array();
        for (const hsr::ScreenPolygon& p : r.polygons) polygons.push_back(polygon_json(p));
        for (const hsr::DepthSortEvent& e : r.events) {
          nlohmann::json j = {{"event", kind_name(e.kind)}, {"p", e.p}};
          if (e.kind != Kind::kPainted) j["q"] = e.q;
          if (e.kind == Kind::kCleared) j["test"] = std::string(hsr::to_string(e.test));
          if (e.kind == Kind::kSplit) j["cut"] = e.split;
          events.push_back(j);
        }
        print_json(context.out, {{"polygons", polygons},
                                 {"order", r.order},
                                 {"events", events},
                                 {"splits", r.splits},
                                 {"moves", r.moves}});
        return;
      }
      std::ostream& out = context.out;
      out << "depth sort of " << set.polygons.size() << " polygons: " << r.order.size()
          << " painted, " << r.moves << " moves, " << r.splits << " splits\n";
      std::size_t by_test[7] = {};
      for (const hsr::DepthSortEvent& e : r.events)
        if (e.kind == Kind::kCleared) ++by_test[static_cast<int>(e.test)];
      for (int t = 0; t < 6; ++t)
        out << "  cleared by " << hsr::to_string(static_cast<hsr::DepthSortTest>(t)) << ": "
            << by_test[t] << "\n";
      int shown = 0;
      for (const hsr::DepthSortEvent& e : r.events) {
        if (e.kind == Kind::kCleared || e.kind == Kind::kPainted) continue;
        out << "  " << kind_name(e.kind) << ": P " << e.p << ", Q " << e.q;
        if (e.kind == Kind::kSplit) out << " (cut " << e.split << ")";
        out << "\n";
        if (++shown == 40) {
          out << "  …\n";
          break;
        }
      }
    };
  });
}

void add_warnock(CLI::App& trace, Context& context) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* cmd = trace.add_subcommand("warnock", "Warnock's subdivision of a scene's window");
  add_scene_options(cmd, *o);
  cmd->footer("Example: facet trace warnock examples/scenes/cubes.json --size 64x48 --json");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      hsr::HsrScene h;
      const hsr::PolygonSet set = load_polygons(*o, &h);
      const hsr::WarnockResult r = hsr::render_warnock(h, set, true);
      if (o->json) {
        nlohmann::json areas = nlohmann::json::array();
        for (const hsr::WarnockArea& a : r.areas) {
          nlohmann::json j = {{"area", {a.x0, a.y0, a.x1, a.y1}},
                              {"depth", a.depth},
                              {"decision", std::string(hsr::to_string(a.decision))}};
          if (a.polygon >= 0) j["polygon"] = a.polygon;
          areas.push_back(j);
        }
        print_json(context.out, {{"width", h.width},
                                 {"height", h.height},
                                 {"polygons", set.polygons.size()},
                                 {"areas", areas}});
        return;
      }
      std::size_t count[6] = {};
      int depth = 0;
      for (const hsr::WarnockArea& a : r.areas) {
        ++count[static_cast<int>(a.decision)];
        depth = std::max(depth, a.depth);
      }
      context.out << "warnock over " << h.width << "x" << h.height << " with "
                  << set.polygons.size() << " polygons: " << r.areas.size()
                  << " areas, quadtree depth " << depth << "\n";
      for (int d = 0; d < 6; ++d)
        context.out << "  " << hsr::to_string(static_cast<hsr::WarnockDecision>(d)) << ": "
                    << count[d] << "\n";
    };
  });
}

void add_bsp(CLI::App& trace, Context& context) {
  struct Options : SceneOptions {
    std::string eye, heuristic = "fewest-splits";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      trace.add_subcommand("bsp", "A BSP tree of a scene's polygons and its drawing order");
  add_scene_options(cmd, *o);
  cmd->add_option(
      "--eye", o->eye,
      "an eye point X,Y,Z in window coordinates (default: the viewer, at z = -infinity)");
  cmd->add_option("--heuristic", o->heuristic, "first, fewest-splits (default) or balanced");
  cmd->footer(
      "Example: facet trace bsp examples/scenes/cubes.json --size 320x240 --eye 160,120,-5 --json");
  cmd->callback([o, &context] {
    context.action = [o, &context] {
      hsr::BspHeuristic h = hsr::BspHeuristic::kFewestSplits;
      if (o->heuristic == "first")
        h = hsr::BspHeuristic::kFirst;
      else if (o->heuristic == "balanced")
        h = hsr::BspHeuristic::kBalanced;
      else if (o->heuristic != "fewest-splits")
        throw_invalid_argument("--heuristic", o->heuristic,
                               "must be first, fewest-splits or balanced");
      glm::dvec4 eye(0, 0, -1, 0);
      if (!o->eye.empty()) {
        const auto v = parse_points(o->eye, 3, "--eye");
        if (v.size() != 1) throw_invalid_argument("--eye", o->eye, "expected X,Y,Z");
        eye = {v[0][0], v[0][1], v[0][2], 1};
      }
      const hsr::PolygonSet set = load_polygons(*o);
      const hsr::BspTree tree(set.polygons, h);
      const std::vector<std::uint32_t> order = tree.back_to_front(eye);
      if (o->json) {
        nlohmann::json nodes = nlohmann::json::array(), pieces = nlohmann::json::array();
        for (const hsr::BspTree::Node& n : tree.nodes()) {
          nodes.push_back(
              {{"plane",
                {clean(n.normal.x), clean(n.normal.y), clean(n.normal.z), clean(n.offset)}},
               {"polygons", n.polygons},
               {"front", n.front},
               {"back", n.back}});
        }
        for (const hsr::ScreenPolygon& p : tree.pieces()) pieces.push_back(polygon_json(p));
        print_json(context.out, {{"nodes", nodes},
                                 {"pieces", pieces},
                                 {"splits", tree.splits()},
                                 {"depth", tree.depth()},
                                 {"eye", {clean(eye.x), clean(eye.y), clean(eye.z), clean(eye.w)}},
                                 {"order", order}});
        return;
      }
      context.out << "bsp tree of " << set.polygons.size() << " polygons (" << o->heuristic
                  << "): " << tree.nodes().size() << " nodes, depth " << tree.depth() << ", "
                  << tree.splits() << " splits, " << tree.pieces().size() << " pieces\n";
      context.out << "back to front:";
      for (std::size_t k = 0; k < order.size() && k < 60; ++k) context.out << " " << order[k];
      context.out << (order.size() > 60 ? " …\n" : "\n");
    };
  });
}

}  // namespace

void add_trace_hsr(CLI::App& trace, Context& context) {
  add_depth_sort(trace, context);
  add_warnock(trace, context);
  add_bsp(trace, context);
}

}  // namespace facet::cli
