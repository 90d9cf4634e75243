// The draw-language interpreter: one method per command, over a Canvas and a ClipRegion.
#include "draw/script.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "degrees.hpp"
#include "draw/clip_region.hpp"
#include "draw/script_reader.hpp"
#include "facet/clip/liang_barsky.hpp"
#include "facet/core/error.hpp"
#include "facet/core/palette.hpp"
#include "facet/geom/bezier.hpp"
#include "facet/geom/bspline.hpp"
#include "facet/geom/cubic_basis.hpp"
#include "facet/geom/interpolating_splines.hpp"
#include "facet/raster/arcs.hpp"
#include "facet/raster/bitmap_font.hpp"
#include "facet/raster/bresenham_line.hpp"
#include "facet/raster/canvas.hpp"
#include "facet/raster/dda_line.hpp"
#include "facet/raster/midpoint_line.hpp"
#include "facet/raster/outline_font.hpp"
#include "facet/raster/seed_fill.hpp"

namespace facet::draw {
namespace {

using cli::kDegree;
using raster::Canvas;
using raster::FillRule;
using raster::Path;

std::vector<glm::dvec2> points_of(const std::vector<double>& v) {
  std::vector<glm::dvec2> p;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.push_back({v[i], v[i + 1]});
  return p;
}

class Interpreter {
 public:
  void run(const std::string& command, Arguments& args);
  DrawResult finish(int commands);

 private:
  using Handler = void (Interpreter::*)(Arguments&);
  static const std::unordered_map<std::string, Handler>& handlers();

  Canvas& canvas(Arguments& args) {
    if (!canvas_) args.fail("comes before 'canvas W H': there is nothing to draw on yet");
    return *canvas_;
  }

  // Attributes.
  void canvas_command(Arguments& a);
  void background(Arguments& a);
  void color(Arguments& a);
  void palette(Arguments& a);
  void width(Arguments& a) { canvas(a).set_line_width(a.number("width")); }
  void cap(Arguments& a) {
    canvas(a).set_line_cap(
        static_cast<raster::LineCap>(a.choice("cap", {"butt", "round", "square"})));
  }
  void join(Arguments& a) {
    canvas(a).set_line_join(
        static_cast<raster::LineJoin>(a.choice("join", {"miter", "round", "bevel"})));
  }
  void miter_limit(Arguments& a) { canvas(a).set_miter_limit(a.number("miter limit")); }
  void dash(Arguments& a);
  void antialias(Arguments& a);
  void slope_compensation(Arguments& a) {
    canvas(a).set_slope_compensation(a.choice("slope-compensation", {"off", "on"}) == 1);
  }
  void pattern(Arguments& a);
  // Primitives.
  void line(Arguments& a);
  void polyline(Arguments& a);
  void polygon(Arguments& a);
  void rect(Arguments& a);
  void circle(Arguments& a);
  void ellipse(Arguments& a);
  void arc(Arguments& a);
  void sector(Arguments& a);
  void move(Arguments& a);
  void lineto(Arguments& a);
  void flood(Arguments& a);
  void boundary(Arguments& a);
  // Text.
  void font(Arguments& a);
  void text(Arguments& a);
  void text_height(Arguments& a) { style_.height = a.number("text height"); }
  void text_expansion(Arguments& a) { style_.expansion = a.number("text expansion"); }
  void text_spacing(Arguments& a) { style_.spacing = a.number("text spacing"); }
  void text_up(Arguments& a) {
    style_.up = {a.number("up x"), a.number("up y")};
    if (style_.up == glm::dvec2(0, 0)) a.fail("the up vector must not be zero");
  }
  void text_path(Arguments& a) {
    style_.path =
        static_cast<raster::TextPath>(a.choice("text path", {"right", "left", "up", "down"}));
  }
  void text_align(Arguments& a);
  // Curves.
  void curve_tolerance(Arguments& a) {
    tolerance_ = a.number("curve tolerance");
    if (!(tolerance_ >= 0.01 && tolerance_ <= 100)) a.fail("the tolerance must be in [0.01, 100]");
  }
  void control_polygon(Arguments& a);
  void bezier(Arguments& a);
  void hermite(Arguments& a);
  void catmull_rom(Arguments& a) { spline(a, geom::KochanekBartels{}); }
  void cardinal(Arguments& a);
  void kochanek_bartels(Arguments& a);
  void bspline(Arguments& a) { bspline_curve(a, false); }
  void nurbs(Arguments& a) { bspline_curve(a, true); }
  void spline(Arguments& a, const geom::KochanekBartels& k);
  void bspline_curve(Arguments& a, bool rational);
  // Clipping.
  void clip(Arguments& a);

  // A curve's polyline with the current stroke, over its control polygons and points when
  // control-polygon display is on.
  void draw_curve(const std::vector<glm::dvec3>& curve,
                  const std::vector<std::vector<glm::dvec2>>& controls);

  // Drawing through the clip region.
  void segment(glm::dvec2 p0, glm::dvec2 p1);
  void fill(const Path& path, FillRule rule);
  void stroke_or_clip(const std::vector<glm::dvec2>& points, bool closed);

  std::optional<ImageRgba8> image_;
  std::unique_ptr<Canvas> canvas_;
  Palette palette_ = Palette::color_cube(6, 6, 6);
  std::unique_ptr<raster::OutlineFont> outline_font_;
  const raster::Font* font_ = &raster::BitmapFont::builtin();
  raster::TextStyle style_;
  ClipRegion clip_;
  double tolerance_ = 0.2;
  std::optional<Rgba8> control_color_;
};

const std::unordered_map<std::string, Interpreter::Handler>& Interpreter::handlers() {
  static const std::unordered_map<std::string, Handler> table = {
      {"canvas", &Interpreter::canvas_command},
      {"background", &Interpreter::background},
      {"color", &Interpreter::color},
      {"colour", &Interpreter::color},
      {"palette", &Interpreter::palette},
      {"width", &Interpreter::width},
      {"cap", &Interpreter::cap},
      {"join", &Interpreter::join},
      {"miter-limit", &Interpreter::miter_limit},
      {"dash", &Interpreter::dash},
      {"antialias", &Interpreter::antialias},
      {"slope-compensation", &Interpreter::slope_compensation},
      {"pattern", &Interpreter::pattern},
      {"line", &Interpreter::line},
      {"polyline", &Interpreter::polyline},
      {"polygon", &Interpreter::polygon},
      {"rect", &Interpreter::rect},
      {"circle", &Interpreter::circle},
      {"ellipse", &Interpreter::ellipse},
      {"arc", &Interpreter::arc},
      {"sector", &Interpreter::sector},
      {"move", &Interpreter::move},
      {"lineto", &Interpreter::lineto},
      {"flood", &Interpreter::flood},
      {"boundary", &Interpreter::boundary},
      {"font", &Interpreter::font},
      {"text", &Interpreter::text},
      {"text-height", &Interpreter::text_height},
      {"text-expansion", &Interpreter::text_expansion},
      {"text-spacing", &Interpreter::text_spacing},
      {"text-up", &Interpreter::text_up},
      {"text-path", &Interpreter::text_path},
      {"text-align", &Interpreter::text_align},
      {"curve-tolerance", &Interpreter::curve_tolerance},
      {"control-polygon", &Interpreter::control_polygon},
      {"bezier", &Interpreter::bezier},
      {"hermite", &Interpreter::hermite},
      {"catmull-rom", &Interpreter::catmull_rom},
      {"cardinal", &Interpreter::cardinal},
      {"kochanek-bartels", &Interpreter::kochanek_bartels},
      {"bspline", &Interpreter::bspline},
      {"nurbs", &Interpreter::nurbs},
      {"clip", &Interpreter::clip},
  };
  return table;
}

void Interpreter::run(const std::string& command, Arguments& args) {
  const auto& table = handlers();
  const auto it = table.find(command);
  if (it == table.end()) args.fail("unknown command (see docs/draw-language.md)");
  (this->*(it->second))(args);
  args.finish();
}

DrawResult Interpreter::finish(int commands) {
  if (!image_) throw Error(ErrorKind::kInput, "the script has no 'canvas W H' command");
  return {std::move(*image_), commands};
}

void Interpreter::canvas_command(Arguments& a) {
  if (canvas_) a.fail("the canvas is already set");
  const int w = a.integer("width", 1, 32768), h = a.integer("height", 1, 32768);
  const Rgba8 background = a.empty() ? Rgba8{255, 255, 255, 255} : a.color("background");
  image_.emplace(w, h, background);
  canvas_ = std::make_unique<Canvas>(image_->view());
  canvas_->set_color({0, 0, 0, 255});
}

void Interpreter::background(Arguments& a) {
  canvas(a);
  facet::fill(image_->view(), a.color("background"));
}

void Interpreter::color(Arguments& a) {
  if (a.accept("index")) {
    canvas(a).set_color_index(palette_, a.integer("colour index", 0, palette_.size() - 1));
  } else {
    canvas(a).set_color(a.color("colour"));
  }
}

void Interpreter::palette(Arguments& a) {
  if (a.accept("cube")) {
    const int r = a.integer("red levels", 2, 16), g = a.integer("green levels", 2, 16),
              b = a.integer("blue levels", 2, 16);
    palette_ = Palette::color_cube(r, g, b);
  } else if (a.accept("grey") || a.accept("gray")) {
    palette_ = Palette::grayscale(a.integer("levels", 2, 65536));
  } else {
    a.fail("expects 'cube R G B' or 'grey N'");
  }
}

void Interpreter::dash(Arguments& a) {
  Canvas& c = canvas(a);
  if (a.accept("solid")) return c.set_line_pattern({});
  if (a.accept("dashed")) return c.set_line_pattern(raster::LinePattern::dashed());
  if (a.accept("dotted")) return c.set_line_pattern(raster::LinePattern::dotted());
  if (a.accept("dot-dashed")) return c.set_line_pattern(raster::LinePattern::dot_dashed());
  if (a.accept("mask")) return c.set_line_pattern(raster::LinePattern::mask(a.word("mask")));
  std::vector<int> lengths;
  for (double v : a.numbers("dash length", 2, 2)) {
    if (v != std::floor(v) || v < 1 || v > 4096) a.fail("dash lengths are whole pixels, 1 to 4096");
    lengths.push_back(static_cast<int>(v));
  }
  c.set_line_pattern(raster::LinePattern::dashes(lengths));
}

void Interpreter::antialias(Arguments& a) {
  Canvas& c = canvas(a);
  using Method = raster::Antialias::Method;
  const int mode = a.choice("antialias", {"off", "on", "area", "supersample"});
  if (mode < 3) return c.set_antialias(raster::Antialias{mode == 0 ? Method::kOff : Method::kArea});
  raster::Antialias aa{Method::kSupersample, a.integer("samples per side", 1, 16)};
  if (!a.empty()) {
    aa.filter = a.choice("filter", {"box", "weighted"}) == 0 ? raster::SampleFilter::kBox
                                                             : raster::SampleFilter::kWeighted;
  }
  c.set_antialias(aa);
}

void Interpreter::pattern(Arguments& a) {
  Canvas& c = canvas(a);
  if (a.accept("off")) return c.set_fill_pattern(std::nullopt);
  const bool mask = a.accept("mask");
  const std::string what = a.word(mask ? "mask rows" : "pattern name");
  const int size = mask ? 0 : a.integer("pattern size", 2, 256);
  const Rgba8 fg = a.color("foreground"), bg = a.color("background");
  const auto anchor = !a.empty() && a.choice("anchor", {"canvas", "shape"}) == 1
                          ? raster::PatternAnchor::kShape
                          : raster::PatternAnchor::kCanvas;
  c.set_fill_pattern(mask ? raster::FillPattern::from_mask(what, fg, bg, anchor)
                          : raster::FillPattern::named(what, size, fg, bg, anchor));
}

void Interpreter::segment(glm::dvec2 p0, glm::dvec2 p1) {
  if (clip_.active()) {
    const clip::ClippedSegment s = clip_.clip_line(p0, p1);
    if (s) canvas_->line(s->p0, s->p1);
    return;
  }
  canvas_->line(p0, p1);
}

void Interpreter::fill(const Path& path, FillRule rule) {
  canvas_->fill(clip_.active() ? clip_.clip_path(path) : path, rule);
}

// Thin lines go segment by segment through the line clipper; wide ones are stroked and the
// outline clipped as a filled shape.
void Interpreter::stroke_or_clip(const std::vector<glm::dvec2>& p, bool closed) {
  if (!clip_.active())
    return canvas_->polyline(p,
                             closed ? raster::LineMode::kLineLoop : raster::LineMode::kLineStrip);
  if (canvas_->stroke_style().width == 1) {
    for (std::size_t i = 0; i + 1 < p.size(); ++i) segment(p[i], p[i + 1]);
    if (closed && p.size() > 2) segment(p.back(), p.front());
    return;
  }
  fill(raster::stroke(p, closed, canvas_->stroke_style()), FillRule::kNonZero);
}

void Interpreter::line(Arguments& a) {
  Canvas& c = canvas(a);
  const auto algo = a.peek();
  if (algo == "dda" || algo == "bresenham" || algo == "midpoint" || algo == "wu") {
    a.word("algorithm");
  }
  glm::dvec2 p0{a.number("x0"), a.number("y0")};
  glm::dvec2 p1{a.number("x1"), a.number("y1")};
  if (!algo || (*algo != "dda" && *algo != "bresenham" && *algo != "midpoint" && *algo != "wu")) {
    return segment(p0, p1);
  }
  // A named algorithm plots its own pixels, one pixel wide. The segment is clipped to the clip
  // region, then to a box just outside the canvas, so far-away endpoints cost nothing.
  if (clip_.active()) {
    const clip::ClippedSegment s = clip_.clip_line(p0, p1);
    if (!s) return;
    p0 = s->p0;
    p1 = s->p1;
  }
  const ImageView<Rgba8> target = c.target();
  const auto box = clip::ClipWindow::make(-2, -2, target.width() + 2, target.height() + 2);
  const clip::ClippedSegment visible = clip::liang_barsky(p0, p1, box);
  if (!visible) return;
  p0 = visible->p0;
  p1 = visible->p1;
  const Rgba8 color = c.color();
  auto plot = [&](int x, int y) {
    if (target.contains(x, y)) target(x, y) = color;
  };
  if (*algo == "dda") {
    raster::dda_line(p0.x, p0.y, p1.x, p1.y, plot);
  } else if (*algo == "wu") {
    const raster::Antialias saved = c.antialias();
    const double width = c.stroke_style().width;
    c.set_antialias(true);
    c.set_line_width(1);
    c.line(p0, p1);
    c.set_antialias(saved);
    c.set_line_width(width);
  } else {
    const auto x0 = static_cast<int>(std::floor(p0.x)), y0 = static_cast<int>(std::floor(p0.y));
    const auto x1 = static_cast<int>(std::floor(p1.x)), y1 = static_cast<int>(std::floor(p1.y));
    if (*algo == "bresenham")
      raster::bresenham_line(x0, y0, x1, y1, plot);
    else
      raster::midpoint_line(x0, y0, x1, y1, plot);
  }
}

void Interpreter::polyline(Arguments& a) {
  canvas(a);
  const int mode = a.peek() == "lines" || a.peek() == "strip" || a.peek() == "loop"
                       ? a.choice("mode", {"lines", "strip", "loop"})
                       : 1;
  const std::vector<glm::dvec2> p = points_of(a.numbers("coordinate", 4, 2));
  if (mode == 0) {
    if (p.size() % 2 != 0) a.fail("'lines' takes an even number of points");
    for (std::size_t i = 0; i + 1 < p.size(); i += 2) {
      if (clip_.active() || canvas_->stroke_style().width == 1)
        segment(p[i], p[i + 1]);
      else
        canvas_->line(p[i], p[i + 1]);
    }
    return;
  }
  stroke_or_clip(p, mode == 2);
}

void Interpreter::polygon(Arguments& a) {
  canvas(a);
  const std::vector<glm::dvec2> p = points_of(a.numbers("coordinate", 6, 2));
  const FillRule rule = !a.empty() && a.choice("fill rule", {"evenodd", "nonzero"}) == 1
                            ? FillRule::kNonZero
                            : FillRule::kEvenOdd;
  fill(Path(p), rule);
}

void Interpreter::rect(Arguments& a) {
  canvas(a);
  const double x0 = a.number("x0"), y0 = a.number("y0"), x1 = a.number("x1"), y1 = a.number("y1");
  const glm::dvec2 corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  fill(Path(corners), FillRule::kNonZero);
}

void Interpreter::circle(Arguments& a) {
  Canvas& c = canvas(a);
  auto algorithm = raster::CircleAlgorithm::kMidpoint;
  if (a.accept("bresenham")) algorithm = raster::CircleAlgorithm::kBresenham;
  a.accept("midpoint");
  const int cx = a.integer("centre x", -(1 << 24), 1 << 24);
  const int cy = a.integer("centre y", -(1 << 24), 1 << 24);
  const int r = a.integer("radius", 0, 1 << 20);
  const bool filled = a.accept("fill");
  if (!clip_.active())
    return filled ? c.filled_circle({cx, cy}, r) : c.circle({cx, cy}, r, algorithm);
  // Clipped: the outline as its visible arcs, the disc as a clipped polygon.
  if (filled)
    return fill(Path(raster::parametric_arc({cx + 0.5, cy + 0.5}, r, 0, 2 * std::numbers::pi, 360)),
                FillRule::kNonZero);
  for (const clip::ArcInterval& arc : clip_.clip_ellipse({cx + 0.5, cy + 0.5}, r, r)) {
    stroke_or_clip(raster::parametric_arc({cx + 0.5, cy + 0.5}, r, arc.t0, arc.t1, 90), false);
  }
}

void Interpreter::ellipse(Arguments& a) {
  Canvas& c = canvas(a);
  const int cx = a.integer("centre x", -(1 << 24), 1 << 24);
  const int cy = a.integer("centre y", -(1 << 24), 1 << 24);
  const int rx = a.integer("x radius", 0, 1 << 20), ry = a.integer("y radius", 0, 1 << 20);
  const bool filled = a.accept("fill");
  if (!clip_.active())
    return filled ? c.filled_ellipse({cx, cy}, rx, ry) : c.ellipse({cx, cy}, rx, ry);
  if (rx == 0 || ry == 0) return;
  auto point = [&](double t) {
    return glm::dvec2(cx + 0.5 + rx * std::cos(t), cy + 0.5 + ry * std::sin(t));
  };
  auto outline = [&](double t0, double t1, int n) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i <= n; ++i) p.push_back(point(t0 + (t1 - t0) * i / n));
    return p;
  };
  if (filled) return fill(Path(outline(0, 2 * std::numbers::pi, 360)), FillRule::kNonZero);
  for (const clip::ArcInterval& arc : clip_.clip_ellipse({cx + 0.5, cy + 0.5}, rx, ry)) {
    stroke_or_clip(outline(arc.t0, arc.t1, 90), false);
  }
}

void Interpreter::arc(Arguments& a) {
  canvas(a);
  const bool dda = a.accept("dda");
  a.accept("parametric");
  const glm::dvec2 centre{a.number("centre x"), a.number("centre y")};
  const double r = a.number("radius");
  const double a0 = a.number("start angle") * kDegree, a1 = a.number("end angle") * kDegree;
  if (dda) {
    const Rgba8 color = canvas_->color();
    const ImageView<Rgba8> target = canvas_->target();
    if (r > 1e5) a.fail("the DDA arc's radius must be at most 100000");
    for (glm::ivec2 p : raster::dda_arc_pixels(centre, r, a0, a1)) {
      if (target.contains(p.x, p.y)) target(p.x, p.y) = color;
    }
    return;
  }
  const int n = a.empty() ? 30 : a.integer("segments", 1, 100000);
  stroke_or_clip(raster::parametric_arc(centre, r, a0, a1, n), false);
}

void Interpreter::sector(Arguments& a) {
  canvas(a);
  const glm::dvec2 centre{a.number("centre x"), a.number("centre y")};
  const double r = a.number("radius");
  const double a0 = a.number("start angle") * kDegree, a1 = a.number("end angle") * kDegree;
  const int n = a.empty() ? 30 : a.integer("segments", 1, 100000);
  fill(Path(raster::sector_polygon(centre, r, a0, a1, n)), FillRule::kNonZero);
}

void Interpreter::move(Arguments& a) {
  canvas(a).move_to({a.number("x"), a.number("y")});
}

void Interpreter::lineto(Arguments& a) {
  Canvas& c = canvas(a);
  const glm::dvec2 p{a.number("x"), a.number("y")};
  if (clip_.active()) {
    segment(c.position(), p);
    c.move_to(p);
  } else {
    c.line_to(p);
  }
}

void Interpreter::flood(Arguments& a) {
  Canvas& c = canvas(a);
  const int x = a.integer("seed x", -(1 << 30), 1 << 30),
            y = a.integer("seed y", -(1 << 30), 1 << 30);
  const auto connectivity = a.empty() || a.choice("connectivity", {"4", "8"}) == 0
                                ? raster::Connectivity::kFour
                                : raster::Connectivity::kEight;
  raster::flood_fill(c.target(), x, y, c.color(), connectivity);
}

void Interpreter::boundary(Arguments& a) {
  Canvas& c = canvas(a);
  const int x = a.integer("seed x", -(1 << 30), 1 << 30),
            y = a.integer("seed y", -(1 << 30), 1 << 30);
  const auto connectivity = a.choice("connectivity", {"4", "8"}) == 0
                                ? raster::Connectivity::kFour
                                : raster::Connectivity::kEight;
  const Rgba8 edge = a.color("boundary colour");
  raster::boundary_fill(c.target(), x, y, c.color(), edge, connectivity);
}

void Interpreter::font(Arguments& a) {
  if (a.accept("builtin")) {
    font_ = &raster::BitmapFont::builtin();
    return;
  }
  std::string path = a.string("font file");
  if (path == "default") {
    path = raster::default_font_path();
    if (path.empty())
      a.fail("no default outline font: install fonts-dejavu-core or set FACET_FONT");
  }
  outline_font_ = raster::OutlineFont::load(path);
  font_ = outline_font_.get();
}

void Interpreter::text(Arguments& a) {
  canvas(a);
  const glm::dvec2 origin{a.number("x"), a.number("y")};
  const std::string s = a.string("text");
  if (!clip_.active() || clip_.text_clip == TextClip::kPixel) {
    return fill(raster::layout_text(*font_, s, origin, style_), FillRule::kNonZero);
  }
  const std::vector<Path> characters = raster::layout_text_characters(*font_, s, origin, style_);
  bool all_inside = true;
  for (const Path& p : characters) all_inside = all_inside && clip_.contains(p.bounds());
  for (const Path& p : characters) {
    const bool show =
        clip_.text_clip == TextClip::kString ? all_inside : clip_.contains(p.bounds());
    if (show) canvas_->fill(p, FillRule::kNonZero);
  }
}

void Interpreter::text_align(Arguments& a) {
  static constexpr raster::HorizontalAlign kH[] = {
      raster::HorizontalAlign::kNormal, raster::HorizontalAlign::kLeft,
      raster::HorizontalAlign::kCentre, raster::HorizontalAlign::kCentre,
      raster::HorizontalAlign::kRight};
  static constexpr raster::VerticalAlign kV[] = {
      raster::VerticalAlign::kNormal, raster::VerticalAlign::kTop,  raster::VerticalAlign::kCap,
      raster::VerticalAlign::kHalf,   raster::VerticalAlign::kBase, raster::VerticalAlign::kBottom};
  style_.horizontal =
      kH[a.choice("horizontal alignment", {"normal", "left", "centre", "center", "right"})];
  if (!a.empty()) {
    style_.vertical =
        kV[a.choice("vertical alignment", {"normal", "top", "cap", "half", "base", "bottom"})];
  }
}

void Interpreter::control_polygon(Arguments& a) {
  canvas(a);
  if (a.accept("off")) {
    control_color_.reset();
  } else {
    control_color_ = a.empty() ? Rgba8{128, 128, 128, 255} : a.color("control-polygon colour");
  }
}

void Interpreter::draw_curve(const std::vector<glm::dvec3>& curve,
                             const std::vector<std::vector<glm::dvec2>>& controls) {
  if (control_color_) {
    // Thin, solid, in the control colour, on a canvas of its own so the stroke state stays.
    Canvas marks(canvas_->target());
    marks.set_color(*control_color_);
    for (const std::vector<glm::dvec2>& polygon : controls) {
      for (std::size_t i = 0; i + 1 < polygon.size(); ++i) {
        const clip::ClippedSegment s = clip_.active()
                                           ? clip_.clip_line(polygon[i], polygon[i + 1])
                                           : clip::ClippedSegment{{polygon[i], polygon[i + 1]}};
        if (s) marks.line(s->p0, s->p1);
      }
      for (const glm::dvec2& p : polygon) {
        const glm::dvec2 box[4] = {p + glm::dvec2(-2, -2), p + glm::dvec2(2, -2),
                                   p + glm::dvec2(2, 2), p + glm::dvec2(-2, 2)};
        if (!clip_.active() || clip_.contains(raster::Path(box).bounds()))
          marks.fill(raster::Path(box), FillRule::kNonZero);
      }
    }
  }
  std::vector<glm::dvec2> line;
  for (const glm::dvec3& p : curve) line.emplace_back(p.x, p.y);
  stroke_or_clip(line, false);
}

namespace {

std::vector<glm::dvec3> points3_of(const std::vector<double>& v) {
  std::vector<glm::dvec3> p;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.push_back({v[i], v[i + 1], 0});
  return p;
}

std::vector<glm::dvec2> points2_of(std::span<const glm::dvec3> p) {
  std::vector<glm::dvec2> q;
  for (const glm::dvec3& x : p) q.emplace_back(x.x, x.y);
  return q;
}

// Bezier segments joined into one polyline.
std::vector<glm::dvec3> flatten_segments(std::span<const std::array<glm::dvec3, 4>> segments,
                                         double tolerance) {
  std::vector<glm::dvec3> out;
  for (const std::array<glm::dvec3, 4>& segment : segments) {
    const std::vector<glm::dvec3> part = geom::flatten_bezier(segment, tolerance);
    out.insert(out.end(), part.begin() + (out.empty() ? 0 : 1), part.end());
  }
  return out;
}

}  // namespace

void Interpreter::bezier(Arguments& a) {
  canvas(a);
  const std::vector<glm::dvec3> p = points3_of(a.numbers("coordinate", 4, 2));
  if (p.size() > 64) a.fail("takes at most 64 control points");
  draw_curve(geom::flatten_bezier(p, tolerance_), {points2_of(p)});
}

void Interpreter::hermite(Arguments& a) {
  canvas(a);
  const std::vector<double> v = a.numbers("point and tangent", 8, 4);
  std::vector<std::array<glm::dvec3, 4>> segments;
  std::vector<std::vector<glm::dvec2>> handles;
  for (std::size_t i = 0; i < v.size(); i += 4) {
    const glm::dvec2 p{v[i], v[i + 1]}, t{v[i + 2], v[i + 3]};
    handles.push_back({p, p + t / 3.0});
    if (i + 4 >= v.size()) break;
    const std::array<glm::dvec3, 4> q = {glm::dvec3(p, 0), glm::dvec3(v[i + 4], v[i + 5], 0),
                                         glm::dvec3(t, 0), glm::dvec3(v[i + 6], v[i + 7], 0)};
    segments.push_back(geom::to_bezier(geom::CubicBasis::kHermite, q));
  }
  draw_curve(flatten_segments(segments, tolerance_), handles);
}

void Interpreter::cardinal(Arguments& a) {
  const double tension = a.number("tension");
  if (tension < -1 || tension > 1) a.fail("the tension must be in [-1, 1]");
  spline(a, geom::KochanekBartels{tension, 0, 0});
}

void Interpreter::kochanek_bartels(Arguments& a) {
  geom::KochanekBartels k;
  k.tension = a.number("tension");
  k.continuity = a.number("continuity");
  k.bias = a.number("bias");
  for (double x : {k.tension, k.continuity, k.bias}) {
    if (x < -1 || x > 1) a.fail("tension, continuity and bias must be in [-1, 1]");
  }
  spline(a, k);
}

void Interpreter::spline(Arguments& a, const geom::KochanekBartels& k) {
  canvas(a);
  const std::vector<glm::dvec3> p = points3_of(a.numbers("coordinate", 4, 2));
  draw_curve(flatten_segments(geom::kochanek_bartels(p, k), tolerance_), {points2_of(p)});
}

void Interpreter::bspline_curve(Arguments& a, bool rational) {
  canvas(a);
  geom::BSpline c;
  c.degree = a.accept("degree") ? a.integer("degree", 1, 16) : 3;
  const int knots = a.peek() == "uniform" || a.peek() == "clamped" || a.peek() == "knots"
                        ? a.choice("knots", {"uniform", "clamped", "knots"})
                        : 1;
  if (knots == 2) {
    c.knots = a.number_list("knot vector");
  }
  const std::vector<double> v =
      a.numbers(rational ? "x, y and weight" : "coordinate", rational ? 6 : 4, rational ? 3 : 2);
  const std::size_t stride = rational ? 3 : 2;
  for (std::size_t i = 0; i < v.size(); i += stride) {
    c.points.push_back({v[i], v[i + 1], 0});
    if (rational) c.weights.push_back(v[i + 2]);
  }
  if (c.points.size() > 4096) a.fail("takes at most 4096 control points");
  const int n = static_cast<int>(c.points.size());
  if (n <= c.degree)
    a.fail(str_cat("degree ", c.degree, " needs at least ", c.degree + 1, " points"));
  if (knots == 0) c.knots = geom::uniform_knots(n, c.degree);
  if (knots == 1) c.knots = geom::clamped_knots(n, c.degree);
  try {
    draw_curve(geom::flatten_bspline(c, tolerance_), {points2_of(c.points)});
  } catch (const Error& e) {
    a.fail(e.what());
  }
}

void Interpreter::clip(Arguments& a) {
  canvas(a);
  const int what =
      a.choice("clip setting", {"window", "polygon", "off", "lines", "polygons", "text"});
  switch (what) {
    case 0: {
      const double x0 = a.number("xmin"), y0 = a.number("ymin"), x1 = a.number("xmax"),
                   y1 = a.number("ymax");
      clip_.set_window(clip::ClipWindow::make(x0, y0, x1, y1));
      return;
    }
    case 1:
      clip_.set_polygon(points_of(a.numbers("coordinate", 6, 2)));
      return;
    case 2:
      clip_.clear();
      return;
    case 3:
      clip_.line_clipper = static_cast<LineClipper>(a.choice(
          "line clipper", {"cohen-sutherland", "liang-barsky", "cyrus-beck", "nln", "midpoint"}));
      return;
    case 4:
      clip_.polygon_clipper = static_cast<PolygonClipper>(
          a.choice("polygon clipper", {"sutherland-hodgman", "weiler-atherton"}));
      return;
    default:
      clip_.text_clip =
          static_cast<TextClip>(a.choice("text clipping", {"string", "char", "pixel"}));
      return;
  }
}

}  // namespace

DrawResult run_script(std::string_view source, const std::string& name) {
  Interpreter interpreter;
  int line_number = 0, commands = 0;
  std::size_t start = 0;
  while (start <= source.size()) {
    const std::size_t end = std::min(source.find('\n', start), source.size());
    const std::string_view line = source.substr(start, end - start);
    start = end + 1;
    ++line_number;
    try {
      std::vector<Word> words = split_words(line);
      if (words.empty()) continue;
      if (words[0].quoted) throw Error(ErrorKind::kInput, "a line must start with a command");
      const std::string command = words[0].text;
      Arguments args(command, std::move(words), 1);
      interpreter.run(command, args);
      ++commands;
    } catch (const Error& e) {
      throw Error(ErrorKind::kInput, str_cat(name, ":", line_number, ": ", e.what()));
    }
    if (end == source.size()) break;
  }
  try {
    return interpreter.finish(commands);
  } catch (const Error& e) {
    throw Error(ErrorKind::kInput, str_cat(name, ": ", e.what()));
  }
}

}  // namespace facet::draw
