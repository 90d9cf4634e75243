// GLU's NURBS (GLU 1.3 §7): curves and surfaces of any order with their attribute maps
// (normals, colours, texture coordinates), trimming by piecewise linear and NURBS curves, the
// sampling methods and tolerances, the display modes, culling, the sampling matrices, the
// tessellator mode's callbacks, and the error callback.
//
// Each map is a B-spline in homogeneous coordinates, evaluated with geom's basis functions
// (bspline.hpp); rational maps divide by w. A curve is drawn as a line strip, a surface over a
// grid of its parameters: each knot span cut into as many steps as the sampling method asks
// (path length: the control polygon's length on the screen over the tolerance in pixels), the
// grid's cells drawn as quad strips. Trimming keeps the parameters to the left of the trim
// loops (winding number above zero): cells the loops cross are clipped to the loops
// (Sutherland–Hodgman, clip/sutherland_hodgman.hpp) and cut into triangles by geom's polygon
// tessellation, the surface evaluated at their corners.
#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <optional>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "facet/clip/sutherland_hodgman.hpp"
#include "facet/core/error.hpp"
#include "facet/geom/bspline.hpp"
#include "facet/geom/bspline_surface.hpp"
#include "facet/geom/polygon_tessellation.hpp"

// (Named, not anonymous: GLUnurbs, outside it, holds its types.)
namespace facet::glu {

constexpr int kMaxOrder = 24;       // the sample implementation's MAXORDER
constexpr int kMaxSpanSteps = 128;  // steps per knot span and direction
constexpr int kMaxGrid = 1024;      // grid lines per direction

// One direction of a map: order, knots, and the domain they give.
struct Knots {
  int order = 0;
  std::vector<double> values;
  int count() const { return static_cast<int>(values.size()) - order; }  // control points
  int degree() const { return order - 1; }
  double start() const { return values[static_cast<std::size_t>(order - 1)]; }
  double end() const { return values[static_cast<std::size_t>(count())]; }
  // The basis functions at u (clamped to the domain) and the first of the points they weigh.
  int basis(double u, std::vector<double>& n, std::vector<double>* dn = nullptr) const {
    u = std::clamp(u, start(), end());
    const int span = facet::geom::find_span(values, degree(), count(), u);
    n = facet::geom::basis_functions(values, degree(), span, u);
    if (dn != nullptr) *dn = facet::geom::basis_derivatives(values, degree(), span, u);
    return span - degree();
  }
  // The distinct knots of the domain, in order.
  std::vector<double> breaks() const {
    std::vector<double> b;
    for (int i = order - 1; i <= count(); ++i) {
      const double k = values[static_cast<std::size_t>(i)];
      if (b.empty() || k > b.back()) b.push_back(k);
    }
    return b;
  }
};

// The GLU error for bad knots or order (0 when they are good).
GLenum knot_error(const Knots& k) {
  if (k.order < 2 || k.order > kMaxOrder) return GLU_NURBS_ERROR1;
  if (static_cast<int>(k.values.size()) < 2 * k.order) return GLU_NURBS_ERROR2;
  int multiplicity = 1;
  for (std::size_t i = 1; i < k.values.size(); ++i) {
    if (!(k.values[i] >= k.values[i - 1])) return GLU_NURBS_ERROR4;
    multiplicity = k.values[i] == k.values[i - 1] ? multiplicity + 1 : 1;
    if (multiplicity > k.order) return GLU_NURBS_ERROR5;
  }
  if (!(k.start() < k.end())) return GLU_NURBS_ERROR3;
  return 0;
}

// A map's components, the last of them w when it is rational.
struct MapKind {
  int components;
  bool rational;
};

std::optional<MapKind> curve_kind(GLenum type) {
  switch (type) {
    case GL_MAP1_VERTEX_3:
    case GL_MAP1_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3:
      return MapKind{3, false};
    case GL_MAP1_VERTEX_4:
      return MapKind{4, true};
    case GL_MAP1_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4:
      return MapKind{4, false};
    case GL_MAP1_INDEX:
    case GL_MAP1_TEXTURE_COORD_1:
      return MapKind{1, false};
    case GL_MAP1_TEXTURE_COORD_2:
    case GLU_MAP1_TRIM_2:
      return MapKind{2, false};
    case GLU_MAP1_TRIM_3:
      return MapKind{3, true};
    default:
      return std::nullopt;
  }
}

std::optional<MapKind> surface_kind(GLenum type) {
  switch (type) {
    case GL_MAP2_VERTEX_3:
    case GL_MAP2_NORMAL:
    case GL_MAP2_TEXTURE_COORD_3:
      return MapKind{3, false};
    case GL_MAP2_VERTEX_4:
      return MapKind{4, true};
    case GL_MAP2_COLOR_4:
    case GL_MAP2_TEXTURE_COORD_4:
      return MapKind{4, false};
    case GL_MAP2_INDEX:
    case GL_MAP2_TEXTURE_COORD_1:
      return MapKind{1, false};
    case GL_MAP2_TEXTURE_COORD_2:
      return MapKind{2, false};
    default:
      return std::nullopt;
  }
}

using Value = std::array<double, 4>;

// A curve map: points i·components.
struct CurveMap {
  GLenum type = 0;
  MapKind kind{};
  Knots u;
  std::vector<double> points;

  Value at(double t) const {
    std::vector<double> n;
    const int first = u.basis(t, n);
    Value v{};
    for (std::size_t k = 0; k < n.size(); ++k)
      for (int c = 0; c < kind.components; ++c)
        v[static_cast<std::size_t>(c)] +=
            n[k] * points[(static_cast<std::size_t>(first) + k) *
                              static_cast<std::size_t>(kind.components) +
                          static_cast<std::size_t>(c)];
    return v;
  }
  // Control point i as a homogeneous point (x, y, z, w).
  glm::dvec4 homogeneous(int i) const {
    return to_homogeneous(&points[static_cast<std::size_t>(i * kind.components)], kind);
  }
  static glm::dvec4 to_homogeneous(const double* p, MapKind kind) {
    glm::dvec4 h(0, 0, 0, 1);
    const int spatial = kind.rational ? kind.components - 1 : kind.components;
    for (int c = 0; c < spatial && c < 3; ++c) h[c] = p[c];
    if (kind.rational) h.w = p[kind.components - 1];
    return h;
  }
};

// A surface map: point (i, j) at (i·count_v + j)·components, i along u (GLU's s), j along v (t).
struct SurfaceMap {
  GLenum type = 0;
  MapKind kind{};
  Knots u, v;
  std::vector<double> points;

  const double* point(int i, int j) const {
    return &points[(static_cast<std::size_t>(i) * static_cast<std::size_t>(v.count()) +
                    static_cast<std::size_t>(j)) *
                   static_cast<std::size_t>(kind.components)];
  }
  glm::dvec4 homogeneous(int i, int j) const { return CurveMap::to_homogeneous(point(i, j), kind); }
  // The value and, when asked, its partial derivatives (of the raw components).
  Value at(double s, double t, Value* ds = nullptr, Value* dt = nullptr) const {
    std::vector<double> nu, nv, dnu, dnv;
    const bool d = ds != nullptr;
    const int fu = u.basis(s, nu, d ? &dnu : nullptr);
    const int fv = v.basis(t, nv, d ? &dnv : nullptr);
    Value value{};
    if (d) *ds = *dt = Value{};
    for (std::size_t a = 0; a < nu.size(); ++a)
      for (std::size_t b = 0; b < nv.size(); ++b) {
        const double* p = point(fu + static_cast<int>(a), fv + static_cast<int>(b));
        for (std::size_t c = 0; c < static_cast<std::size_t>(kind.components); ++c) {
          value[c] += nu[a] * nv[b] * p[c];
          if (d) {
            (*ds)[c] += dnu[a] * nv[b] * p[c];
            (*dt)[c] += nu[a] * dnv[b] * p[c];
          }
        }
      }
    return value;
  }
};

// Copies `count` points of `components` floats `stride` floats apart.
std::vector<double> gather(const GLfloat* data, int count, int stride, int components) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count * components));
  for (int i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c) out.push_back(data[i * stride + c]);
  return out;
}

using Loop = std::vector<glm::dvec2>;

// A loop's signed area: positive counter-clockwise.
double loop_area(const Loop& l) {
  return facet::clip::signed_area(l) / 2;
}

}  // namespace facet::glu

using namespace facet::glu;

class GLUnurbs {
 public:
  void property(GLenum which, GLfloat value);
  void get_property(GLenum which, GLfloat* value) const;
  void callback(GLenum which, _GLUfuncptr f);
  void set_callback_data(void* data) { user_data_ = data; }
  void load_sampling_matrices(const GLfloat model[16], const GLfloat projection[16],
                              const GLint viewport[4]);

  void begin_curve();
  void curve(GLint knot_count, const GLfloat* knots, GLint stride, const GLfloat* control,
             GLint order, GLenum type);
  void end_curve();
  void begin_surface();
  void surface(GLint s_count, const GLfloat* s_knots, GLint t_count, const GLfloat* t_knots,
               GLint s_stride, GLint t_stride, const GLfloat* control, GLint s_order, GLint t_order,
               GLenum type);
  void end_surface();
  void begin_trim();
  void pwl_curve(GLint count, const GLfloat* data, GLint stride, GLenum type);
  void end_trim();

 private:
  enum class State { kIdle, kCurve, kSurface, kTrim };

  void error(GLenum e) {
    if (error_ != nullptr) error_(e);
  }
  bool tessellator() const { return mode_ == GLU_NURBS_TESSELLATOR; }

  // --- output: GL calls, or the tessellator mode's callbacks ---
  struct Attributes {
    glm::dvec4 vertex{0, 0, 0, 1};
    std::optional<glm::dvec3> normal;
    std::optional<Value> color;
    std::optional<Value> texcoord;
    int texcoord_size = 0;
  };
  void out_begin(GLenum mode);
  void out_vertex(const Attributes& a);
  void out_end();

  // --- sampling ---
  glm::dvec3 window(const glm::dvec4& h) const;
  int span_steps(const std::vector<glm::dvec4>& polygon, int degree, double width,
                 double u_step) const;
  std::vector<double> grid(const Knots& k, const std::vector<int>& steps) const;
  void auto_load();

  // --- surfaces ---
  const SurfaceMap* surface_map(bool (*wanted)(GLenum)) const;
  Attributes evaluate(const SurfaceMap& vertex, double s, double t) const;
  std::vector<Loop> trim_loops(double cell) const;
  void draw_surface(const SurfaceMap& vertex);

  State state_ = State::kIdle;
  // Properties (GLU's defaults).
  GLfloat sampling_tolerance_ = 50, parametric_tolerance_ = 0.5f, u_step_ = 100, v_step_ = 100;
  GLenum sampling_method_ = GLU_PATH_LENGTH, display_mode_ = GLU_FILL, mode_ = GLU_NURBS_RENDERER;
  bool culling_ = false, auto_load_ = true;
  glm::dmat4 sampling_{1};    // object to clip coordinates
  bool auto_normal_ = false;  // whether surfaces' normals come from their derivatives
  std::array<double, 4> viewport_{0, 0, 1, 1};

  std::vector<CurveMap> curves_;
  std::vector<SurfaceMap> surfaces_;
  // Trim loops of the surface being defined: each a list of pieces (polylines, or NURBS
  // curves sampled when the surface is drawn).
  struct TrimPiece {
    Loop points;
    std::optional<CurveMap> curve;
  };
  std::vector<std::vector<TrimPiece>> trims_;

  void* user_data_ = nullptr;
  void(GLAPIENTRYP error_)(GLenum) = nullptr;
  void(GLAPIENTRYP begin_)(GLenum) = nullptr;
  void(GLAPIENTRYP begin_data_)(GLenum, void*) = nullptr;
  void(GLAPIENTRYP vertex_)(GLfloat*) = nullptr;
  void(GLAPIENTRYP vertex_data_)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRYP normal_)(GLfloat*) = nullptr;
  void(GLAPIENTRYP normal_data_)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRYP color_)(GLfloat*) = nullptr;
  void(GLAPIENTRYP color_data_)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRYP texcoord_)(GLfloat*) = nullptr;
  void(GLAPIENTRYP texcoord_data_)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRYP end_)() = nullptr;
  void(GLAPIENTRYP end_data_)(void*) = nullptr;
};

// ---- properties and callbacks ---------------------------------------------------------------

void GLUnurbs::property(GLenum which, GLfloat value) {
  switch (which) {
    case GLU_SAMPLING_TOLERANCE:
      sampling_tolerance_ = value;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      parametric_tolerance_ = value;
      return;
    case GLU_U_STEP:
      u_step_ = value;
      return;
    case GLU_V_STEP:
      v_step_ = value;
      return;
    case GLU_SAMPLING_METHOD: {
      const auto m = static_cast<GLenum>(value);
      if (m != GLU_PATH_LENGTH && m != GLU_PARAMETRIC_ERROR && m != GLU_DOMAIN_DISTANCE &&
          m != GLU_OBJECT_PATH_LENGTH && m != GLU_OBJECT_PARAMETRIC_ERROR)
        return error(GLU_INVALID_VALUE);
      sampling_method_ = m;
      return;
    }
    case GLU_DISPLAY_MODE: {
      const auto m = static_cast<GLenum>(value);
      if (m != GLU_FILL && m != GLU_OUTLINE_POLYGON && m != GLU_OUTLINE_PATCH)
        return error(GLU_INVALID_VALUE);
      display_mode_ = m;
      return;
    }
    case GLU_CULLING:
      culling_ = value != 0;
      return;
    case GLU_AUTO_LOAD_MATRIX:
      auto_load_ = value != 0;
      return;
    case GLU_NURBS_MODE: {
      const auto m = static_cast<GLenum>(value);
      if (m != GLU_NURBS_RENDERER && m != GLU_NURBS_TESSELLATOR) return error(GLU_INVALID_VALUE);
      mode_ = m;
      return;
    }
    default:
      error(GLU_INVALID_ENUM);
  }
}

void GLUnurbs::get_property(GLenum which, GLfloat* value) const {
  switch (which) {
    case GLU_SAMPLING_TOLERANCE:
      *value = sampling_tolerance_;
      return;
    case GLU_PARAMETRIC_TOLERANCE:
      *value = parametric_tolerance_;
      return;
    case GLU_U_STEP:
      *value = u_step_;
      return;
    case GLU_V_STEP:
      *value = v_step_;
      return;
    case GLU_SAMPLING_METHOD:
      *value = static_cast<GLfloat>(sampling_method_);
      return;
    case GLU_DISPLAY_MODE:
      *value = static_cast<GLfloat>(display_mode_);
      return;
    case GLU_CULLING:
      *value = culling_ ? 1 : 0;
      return;
    case GLU_AUTO_LOAD_MATRIX:
      *value = auto_load_ ? 1 : 0;
      return;
    case GLU_NURBS_MODE:
      *value = static_cast<GLfloat>(mode_);
      return;
    default:
      // (The value is left as it was, as the sample implementation leaves it.)
      const_cast<GLUnurbs*>(this)->error(GLU_INVALID_ENUM);
  }
}

void GLUnurbs::callback(GLenum which, _GLUfuncptr f) {
  const auto set = [f](auto& slot) {
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(f);
  };
  switch (which) {
    case GLU_NURBS_ERROR:
      return set(error_);
    case GLU_NURBS_BEGIN:
      return set(begin_);
    case GLU_NURBS_BEGIN_DATA:
      return set(begin_data_);
    case GLU_NURBS_VERTEX:
      return set(vertex_);
    case GLU_NURBS_VERTEX_DATA:
      return set(vertex_data_);
    case GLU_NURBS_NORMAL:
      return set(normal_);
    case GLU_NURBS_NORMAL_DATA:
      return set(normal_data_);
    case GLU_NURBS_COLOR:
      return set(color_);
    case GLU_NURBS_COLOR_DATA:
      return set(color_data_);
    case GLU_NURBS_TEXTURE_COORD:
      return set(texcoord_);
    case GLU_NURBS_TEXTURE_COORD_DATA:
      return set(texcoord_data_);
    case GLU_NURBS_END:
      return set(end_);
    case GLU_NURBS_END_DATA:
      return set(end_data_);
    default:
      error(GLU_INVALID_ENUM);
  }
}

void GLUnurbs::load_sampling_matrices(const GLfloat model[16], const GLfloat projection[16],
                                      const GLint viewport[4]) {
  glm::dmat4 m, p;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      m[c][r] = model[c * 4 + r];
      p[c][r] = projection[c * 4 + r];
    }
  sampling_ = p * m;
  for (int i = 0; i < 4; ++i) viewport_[static_cast<std::size_t>(i)] = viewport[i];
}

void GLUnurbs::auto_load() {
  if (!auto_load_) return;
  GLfloat m[16], p[16];
  GLint v[4];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glGetFloatv(GL_PROJECTION_MATRIX, p);
  glGetIntegerv(GL_VIEWPORT, v);
  load_sampling_matrices(m, p, v);
}

// ---- output ---------------------------------------------------------------------------------

void GLUnurbs::out_begin(GLenum mode) {
  if (!tessellator()) return glBegin(mode);
  if (begin_data_ != nullptr)
    begin_data_(mode, user_data_);
  else if (begin_ != nullptr)
    begin_(mode);
}

void GLUnurbs::out_vertex(const Attributes& a) {
  if (!tessellator()) {
    if (a.normal) glNormal3d(a.normal->x, a.normal->y, a.normal->z);
    if (a.color) glColor4d((*a.color)[0], (*a.color)[1], (*a.color)[2], (*a.color)[3]);
    if (a.texcoord) {
      const Value& t = *a.texcoord;
      switch (a.texcoord_size) {
        case 1:
          glTexCoord1d(t[0]);
          break;
        case 2:
          glTexCoord2d(t[0], t[1]);
          break;
        case 3:
          glTexCoord3d(t[0], t[1], t[2]);
          break;
        default:
          glTexCoord4d(t[0], t[1], t[2], t[3]);
      }
    }
    glVertex4d(a.vertex.x, a.vertex.y, a.vertex.z, a.vertex.w);
    return;
  }
  // The tessellator's callbacks take floats, the vertex in affine coordinates.
  const auto call = [this](auto plain, auto data, const double* values, int n) {
    GLfloat f[4] = {0, 0, 0, 1};
    for (int i = 0; i < n; ++i) f[i] = static_cast<GLfloat>(values[i]);
    if (data != nullptr)
      data(f, user_data_);
    else if (plain != nullptr)
      plain(f);
  };
  if (a.normal) {
    const double n[3] = {a.normal->x, a.normal->y, a.normal->z};
    call(normal_, normal_data_, n, 3);
  }
  if (a.color) call(color_, color_data_, a.color->data(), 4);
  if (a.texcoord) call(texcoord_, texcoord_data_, a.texcoord->data(), a.texcoord_size);
  const double w = a.vertex.w != 0 ? a.vertex.w : 1;
  const double v[3] = {a.vertex.x / w, a.vertex.y / w, a.vertex.z / w};
  call(vertex_, vertex_data_, v, 3);
}

void GLUnurbs::out_end() {
  if (!tessellator()) return glEnd();
  if (end_data_ != nullptr)
    end_data_(user_data_);
  else if (end_ != nullptr)
    end_();
}

// ---- sampling -------------------------------------------------------------------------------

glm::dvec3 GLUnurbs::window(const glm::dvec4& h) const {
  const glm::dvec4 c = sampling_ * h;
  const double w = std::abs(c.w) > 1e-12 ? c.w : 1e-12;
  return {viewport_[0] + (c.x / w + 1) * viewport_[2] / 2,
          viewport_[1] + (c.y / w + 1) * viewport_[3] / 2, 0};
}

// How many steps a knot span of `width` needs for its control polygon (homogeneous points).
int GLUnurbs::span_steps(const std::vector<glm::dvec4>& polygon, int degree, double width,
                         double u_step) const {
  int steps = 1;
  if (sampling_method_ == GLU_DOMAIN_DISTANCE) {
    steps = static_cast<int>(std::ceil(u_step * width));
  } else {
    const bool object = sampling_method_ == GLU_OBJECT_PATH_LENGTH ||
                        sampling_method_ == GLU_OBJECT_PARAMETRIC_ERROR;
    std::vector<glm::dvec3> p;
    for (const glm::dvec4& h : polygon)
      p.push_back(object ? glm::dvec3(h) / (h.w != 0 ? h.w : 1.0) : window(h));
    if (sampling_method_ == GLU_PATH_LENGTH || sampling_method_ == GLU_OBJECT_PATH_LENGTH) {
      double length = 0;
      for (std::size_t k = 1; k < p.size(); ++k) length += glm::length(p[k] - p[k - 1]);
      const double tolerance = std::max<double>(sampling_tolerance_, 1e-3);
      steps = static_cast<int>(std::ceil(length / tolerance));
    } else {
      // A chord of a degree-p polynomial over a fraction h of the span departs from it by at
      // most p(p − 1)/8 · h² · max|Δ²P|.
      double second = 0;
      for (std::size_t k = 2; k < p.size(); ++k)
        second = std::max(second, glm::length(p[k] - 2.0 * p[k - 1] + p[k - 2]));
      const double tolerance = std::max<double>(parametric_tolerance_, 1e-3);
      const double bound = degree * (degree - 1) / 8.0 * second;
      steps = bound > 0 ? static_cast<int>(std::ceil(std::sqrt(bound / tolerance))) : 1;
    }
  }
  return std::clamp(steps, 1, kMaxSpanSteps);
}

// The parameters of a direction's grid: each span between distinct knots cut in steps[k].
std::vector<double> GLUnurbs::grid(const Knots& k, const std::vector<int>& steps) const {
  const std::vector<double> b = k.breaks();
  std::vector<double> g{b.front()};
  for (std::size_t i = 0; i + 1 < b.size(); ++i)
    for (int s = 1; s <= steps[i]; ++s)
      g.push_back(s == steps[i] ? b[i + 1] : b[i] + (b[i + 1] - b[i]) * s / steps[i]);
  return g;
}

// ---- curves ---------------------------------------------------------------------------------

void GLUnurbs::begin_curve() {
  if (state_ != State::kIdle) return;
  state_ = State::kCurve;
  curves_.clear();
}

void GLUnurbs::curve(GLint knot_count, const GLfloat* knots, GLint stride, const GLfloat* control,
                     GLint order, GLenum type) {
  const std::optional<MapKind> kind = curve_kind(type);
  const bool trim = type == GLU_MAP1_TRIM_2 || type == GLU_MAP1_TRIM_3;
  if (!kind) return error(GLU_NURBS_ERROR35);
  if (knots == nullptr || control == nullptr) return error(GLU_NURBS_ERROR36);
  if (knot_count < 0) return error(GLU_NURBS_ERROR33);
  if (stride < 0) return error(GLU_NURBS_ERROR34);
  CurveMap c;
  c.type = type;
  c.kind = *kind;
  c.u.order = order;
  c.u.values.assign(knots, knots + knot_count);
  if (const GLenum e = knot_error(c.u); e != 0) return error(e);
  c.points = gather(control, c.u.count(), stride, kind->components);
  if (state_ == State::kTrim) {
    if (!trim) return error(GLU_NURBS_ERROR14);
    trims_.back().push_back({{}, std::move(c)});
    return;
  }
  if (trim || state_ != State::kCurve) return error(GLU_NURBS_ERROR22);
  curves_.push_back(std::move(c));
}

void GLUnurbs::end_curve() {
  if (state_ != State::kCurve) return error(GLU_NURBS_ERROR7);
  state_ = State::kIdle;
  const auto vertex = std::find_if(curves_.begin(), curves_.end(), [](const CurveMap& c) {
    return c.type == GL_MAP1_VERTEX_3 || c.type == GL_MAP1_VERTEX_4;
  });
  if (vertex == curves_.end()) {
    curves_.clear();
    return error(GLU_NURBS_ERROR9);
  }
  auto_load();
  // The steps of each span from the vertex curve's control points there.
  const Knots& k = vertex->u;
  const std::vector<double> breaks = k.breaks();
  std::vector<int> steps;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double mid = (breaks[i] + breaks[i + 1]) / 2;
    std::vector<double> n;
    const int first = k.basis(mid, n);
    std::vector<glm::dvec4> polygon;
    for (int j = 0; j < k.order; ++j) polygon.push_back(vertex->homogeneous(first + j));
    steps.push_back(span_steps(polygon, k.degree(), breaks[i + 1] - breaks[i], u_step_));
  }
  if (culling_) {
    bool all_out = true;
    for (int i = 0; i < k.count() && all_out; ++i) {
      const glm::dvec4 c = sampling_ * vertex->homogeneous(i);
      all_out =
          !(c.x >= -c.w && c.x <= c.w && c.y >= -c.w && c.y <= c.w && c.z >= -c.w && c.z <= c.w);
    }
    if (all_out) {
      curves_.clear();
      return;
    }
  }
  out_begin(GL_LINE_STRIP);
  for (const double u : grid(k, steps)) {
    Attributes a;
    const Value p = vertex->at(u);
    a.vertex = CurveMap::to_homogeneous(p.data(), vertex->kind);
    for (const CurveMap& c : curves_) {
      const double t =
          c.u.start() + (u - k.start()) / (k.end() - k.start()) * (c.u.end() - c.u.start());
      switch (c.type) {
        case GL_MAP1_NORMAL: {
          const Value n = c.at(t);
          a.normal = glm::dvec3(n[0], n[1], n[2]);
          break;
        }
        case GL_MAP1_COLOR_4:
          a.color = c.at(t);
          break;
        case GL_MAP1_TEXTURE_COORD_1:
        case GL_MAP1_TEXTURE_COORD_2:
        case GL_MAP1_TEXTURE_COORD_3:
        case GL_MAP1_TEXTURE_COORD_4:
          a.texcoord = c.at(t);
          a.texcoord_size = c.kind.components;
          break;
        default:
          break;
      }
    }
    out_vertex(a);
  }
  out_end();
  curves_.clear();
}

// ---- surfaces -------------------------------------------------------------------------------

void GLUnurbs::begin_surface() {
  if (state_ != State::kIdle) return;
  state_ = State::kSurface;
  surfaces_.clear();
  trims_.clear();
}

void GLUnurbs::surface(GLint s_count, const GLfloat* s_knots, GLint t_count, const GLfloat* t_knots,
                       GLint s_stride, GLint t_stride, const GLfloat* control, GLint s_order,
                       GLint t_order, GLenum type) {
  const std::optional<MapKind> kind = surface_kind(type);
  // (A type that is no surface's is reported as the sample implementation reports it.)
  if (state_ != State::kSurface || !kind) return error(GLU_NURBS_ERROR27);
  if (s_knots == nullptr || t_knots == nullptr || control == nullptr)
    return error(GLU_NURBS_ERROR36);
  if (s_count < 0 || t_count < 0) return error(GLU_NURBS_ERROR33);
  if (s_stride < 0 || t_stride < 0) return error(GLU_NURBS_ERROR34);
  SurfaceMap m;
  m.type = type;
  m.kind = *kind;
  m.u.order = s_order;
  m.u.values.assign(s_knots, s_knots + s_count);
  m.v.order = t_order;
  m.v.values.assign(t_knots, t_knots + t_count);
  if (const GLenum e = knot_error(m.u); e != 0) return error(e);
  if (const GLenum e = knot_error(m.v); e != 0) return error(e);
  for (int i = 0; i < m.u.count(); ++i)
    for (int j = 0; j < m.v.count(); ++j)
      for (int c = 0; c < kind->components; ++c)
        m.points.push_back(control[i * s_stride + j * t_stride + c]);
  surfaces_.push_back(std::move(m));
}

void GLUnurbs::begin_trim() {
  if (state_ != State::kSurface) return error(GLU_NURBS_ERROR15);
  state_ = State::kTrim;
  trims_.emplace_back();
}

void GLUnurbs::pwl_curve(GLint count, const GLfloat* data, GLint stride, GLenum type) {
  if (state_ != State::kTrim) return error(GLU_NURBS_ERROR19);
  if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) return error(GLU_NURBS_ERROR14);
  if (data == nullptr) return error(GLU_NURBS_ERROR36);
  if (count < 0) return error(GLU_NURBS_ERROR33);
  if (stride < 0) return error(GLU_NURBS_ERROR34);
  Loop points;
  for (int i = 0; i < count; ++i) {
    const GLfloat* p = data + i * stride;
    const double w = type == GLU_MAP1_TRIM_3 && p[2] != 0 ? p[2] : 1.0;
    points.emplace_back(p[0] / w, p[1] / w);
  }
  trims_.back().push_back({std::move(points), std::nullopt});
}

void GLUnurbs::end_trim() {
  if (state_ != State::kTrim) return error(GLU_NURBS_ERROR18);
  state_ = State::kSurface;
  if (trims_.back().empty()) error(GLU_NURBS_ERROR18);
}

const SurfaceMap* GLUnurbs::surface_map(bool (*wanted)(GLenum)) const {
  for (const SurfaceMap& m : surfaces_)
    if (wanted(m.type)) return &m;
  return nullptr;
}

// The surface's vertex at (s, t) with its attributes: a normal from the normal map, or from
// the derivatives where GL_AUTO_NORMAL is on (in the tessellator mode, where a normal callback
// is).
GLUnurbs::Attributes GLUnurbs::evaluate(const SurfaceMap& vertex, double s, double t) const {
  Attributes a;
  const bool want_normal = auto_normal_;
  Value ds{}, dt{};
  const Value p = vertex.at(s, t, want_normal ? &ds : nullptr, want_normal ? &dt : nullptr);
  a.vertex = CurveMap::to_homogeneous(p.data(), vertex.kind);
  // Each attribute map at the same point of its own domain.
  const auto local = [&](const SurfaceMap& m) {
    const auto map = [](const Knots& from, const Knots& to, double x) {
      return to.start() +
             (x - from.start()) / (from.end() - from.start()) * (to.end() - to.start());
    };
    return glm::dvec2(map(vertex.u, m.u, s), map(vertex.v, m.v, t));
  };
  bool normal_map = false;
  for (const SurfaceMap& m : surfaces_) {
    const glm::dvec2 st = local(m);
    switch (m.type) {
      case GL_MAP2_NORMAL: {
        const Value n = m.at(st.x, st.y);
        a.normal = glm::dvec3(n[0], n[1], n[2]);
        normal_map = true;
        break;
      }
      case GL_MAP2_COLOR_4:
        a.color = m.at(st.x, st.y);
        break;
      case GL_MAP2_TEXTURE_COORD_1:
      case GL_MAP2_TEXTURE_COORD_2:
      case GL_MAP2_TEXTURE_COORD_3:
      case GL_MAP2_TEXTURE_COORD_4:
        a.texcoord = m.at(st.x, st.y);
        a.texcoord_size = m.kind.components;
        break;
      default:
        break;
    }
  }
  if (want_normal && !normal_map) {
    // S = A / W: S_s = (A_s − W_s·S) / W, and the same in t.
    const double w = vertex.kind.rational ? p[3] : 1.0;
    const double ws = vertex.kind.rational ? ds[3] : 0.0, wt = vertex.kind.rational ? dt[3] : 0.0;
    const glm::dvec3 point = glm::dvec3(p[0], p[1], p[2]) / w;
    const glm::dvec3 su = (glm::dvec3(ds[0], ds[1], ds[2]) - ws * point) / w;
    const glm::dvec3 sv = (glm::dvec3(dt[0], dt[1], dt[2]) - wt * point) / w;
    const glm::dvec3 n = glm::cross(su, sv);
    const double len = glm::length(n);
    if (len > 0) a.normal = n / len;
  }
  return a;
}

// The trim loops as polylines in the parameters, NURBS pieces sampled finer than `cell`; with
// the domain's boundary added counter-clockwise where the outermost loop runs clockwise (the
// region left of every loop is kept).
std::vector<Loop> GLUnurbs::trim_loops(double cell) const {
  std::vector<Loop> loops;
  for (const std::vector<TrimPiece>& pieces : trims_) {
    Loop loop;
    for (const TrimPiece& piece : pieces) {
      Loop points = piece.points;
      if (piece.curve) {
        const CurveMap& c = *piece.curve;
        const std::vector<double> b = c.u.breaks();
        for (std::size_t i = 0; i + 1 < b.size(); ++i) {
          std::vector<double> n;
          const int first = c.u.basis((b[i] + b[i + 1]) / 2, n);
          double length = 0;
          for (int j = 1; j < c.u.order; ++j) {
            const glm::dvec4 p = c.homogeneous(first + j - 1), q = c.homogeneous(first + j);
            length += glm::length(glm::dvec2(q) / q.w - glm::dvec2(p) / p.w);
          }
          const int steps =
              std::clamp(static_cast<int>(std::ceil(4 * length / cell)), 4, kMaxSpanSteps);
          for (int s = i == 0 ? 0 : 1; s <= steps; ++s) {
            const Value v = c.at(b[i] + (b[i + 1] - b[i]) * s / steps);
            const double w = c.kind.rational && v[2] != 0 ? v[2] : 1.0;
            points.emplace_back(v[0] / w, v[1] / w);
          }
        }
      }
      for (const glm::dvec2& p : points)
        if (loop.empty() || p != loop.back()) loop.push_back(p);
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

void GLUnurbs::draw_surface(const SurfaceMap& vertex) {
  const Knots &ku = vertex.u, &kv = vertex.v;
  const std::vector<double> bu = ku.breaks(), bv = kv.breaks();
  // Steps per span in each direction: the most any patch along it needs, from its rows (or
  // columns) of control points; by a tolerance, twice what a curve there would take — the rate
  // at which the sample implementation samples a surface's interior (its boundary strips at
  // half of it).
  const int rate = sampling_method_ == GLU_DOMAIN_DISTANCE ? 1 : 2;
  std::vector<int> steps_u(bu.size() - 1, 1), steps_v(bv.size() - 1, 1);
  bool visible = !culling_;
  for (std::size_t a = 0; a + 1 < bu.size(); ++a)
    for (std::size_t b = 0; b + 1 < bv.size(); ++b) {
      std::vector<double> n;
      const int fu = ku.basis((bu[a] + bu[a + 1]) / 2, n);
      const int fv = kv.basis((bv[b] + bv[b + 1]) / 2, n);
      for (int j = 0; j < kv.order; ++j) {
        std::vector<glm::dvec4> row;
        for (int i = 0; i < ku.order; ++i) row.push_back(vertex.homogeneous(fu + i, fv + j));
        steps_u[a] =
            std::max(steps_u[a], rate * span_steps(row, ku.degree(), bu[a + 1] - bu[a], u_step_));
      }
      for (int i = 0; i < ku.order; ++i) {
        std::vector<glm::dvec4> column;
        for (int j = 0; j < kv.order; ++j) column.push_back(vertex.homogeneous(fu + i, fv + j));
        steps_v[b] = std::max(steps_v[b],
                              rate * span_steps(column, kv.degree(), bv[b + 1] - bv[b], v_step_));
      }
      if (!visible)
        for (int i = 0; i < ku.order && !visible; ++i)
          for (int j = 0; j < kv.order && !visible; ++j) {
            const glm::dvec4 c = sampling_ * vertex.homogeneous(fu + i, fv + j);
            visible = c.x >= -c.w && c.x <= c.w && c.y >= -c.w && c.y <= c.w;
          }
    }
  if (!visible) return;
  // Keep the grid within bounds.
  const auto cap = [](std::vector<int>& steps) {
    int total = 0;
    for (const int s : steps) total += s;
    if (total <= kMaxGrid) return;
    for (int& s : steps) s = std::max(1, s * kMaxGrid / total);
  };
  cap(steps_u);
  cap(steps_v);
  const std::vector<double> us = grid(ku, steps_u), vs = grid(kv, steps_v);
  const std::size_t nu = us.size(), nv = vs.size();

  // The grid's vertices, evaluated once.
  std::vector<Attributes> at(nu * nv);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) at[i * nv + j] = evaluate(vertex, us[i], vs[j]);
  const auto corner = [&](std::size_t i, std::size_t j) -> const Attributes& {
    return at[i * nv + j];
  };

  if (display_mode_ == GLU_OUTLINE_PATCH) {
    // The patches' edges (at the distinct knots) and the trim loops, on the surface.
    for (const double k : bu) {
      const std::size_t i =
          static_cast<std::size_t>(std::find(us.begin(), us.end(), k) - us.begin());
      out_begin(GL_LINE_STRIP);
      for (std::size_t j = 0; j < nv; ++j) out_vertex(corner(i, j));
      out_end();
    }
    for (const double k : bv) {
      const std::size_t j =
          static_cast<std::size_t>(std::find(vs.begin(), vs.end(), k) - vs.begin());
      out_begin(GL_LINE_STRIP);
      for (std::size_t i = 0; i < nu; ++i) out_vertex(corner(i, j));
      out_end();
    }
    for (const Loop& loop : trim_loops(std::min(us[1] - us[0], vs[1] - vs[0]))) {
      out_begin(GL_LINE_LOOP);
      for (const glm::dvec2& p : loop) out_vertex(evaluate(vertex, p.x, p.y));
      out_end();
    }
    return;
  }

  // Which cells the trim loops keep: all, none, or (where a loop crosses the cell) a part.
  double cell = INFINITY;
  for (std::size_t i = 0; i + 1 < nu; ++i) cell = std::min(cell, us[i + 1] - us[i]);
  for (std::size_t j = 0; j + 1 < nv; ++j) cell = std::min(cell, vs[j + 1] - vs[j]);
  std::vector<Loop> loops = trim_loops(cell);
  if (!loops.empty()) {
    const auto outermost =
        std::max_element(loops.begin(), loops.end(), [](const Loop& a, const Loop& b) {
          return std::abs(loop_area(a)) < std::abs(loop_area(b));
        });
    if (loop_area(*outermost) < 0)
      loops.push_back({{ku.start(), kv.start()},
                       {ku.end(), kv.start()},
                       {ku.end(), kv.end()},
                       {ku.start(), kv.end()}});
  }
  enum class Cell : unsigned char { kOut, kIn, kCrossed };
  std::vector<Cell> cells((nu - 1) * (nv - 1), loops.empty() ? Cell::kIn : Cell::kOut);
  if (!loops.empty()) {
    std::vector<char> crossed(cells.size(), 0);
    const auto index_of = [](const std::vector<double>& g, double x) {
      const auto it = std::upper_bound(g.begin(), g.end(), x);
      return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
          it - g.begin() - 1, 0, static_cast<std::ptrdiff_t>(g.size()) - 2));
    };
    for (const Loop& loop : loops)
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const glm::dvec2 p = loop[k], q = loop[(k + 1) % loop.size()];
        const std::size_t i0 = index_of(us, std::min(p.x, q.x)),
                          i1 = index_of(us, std::max(p.x, q.x));
        const std::size_t j0 = index_of(vs, std::min(p.y, q.y)),
                          j1 = index_of(vs, std::max(p.y, q.y));
        for (std::size_t i = i0; i <= i1; ++i)
          for (std::size_t j = j0; j <= j1; ++j) crossed[i * (nv - 1) + j] = 1;
      }
    for (std::size_t i = 0; i + 1 < nu; ++i)
      for (std::size_t j = 0; j + 1 < nv; ++j) {
        const std::size_t c = i * (nv - 1) + j;
        if (crossed[c]) {
          cells[c] = Cell::kCrossed;
          continue;
        }
        const glm::dvec2 centre((us[i] + us[i + 1]) / 2, (vs[j] + vs[j + 1]) / 2);
        int winding = 0;
        for (const Loop& loop : loops)
          for (std::size_t k = 0; k < loop.size(); ++k) {
            const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
            const double side = (b.x - a.x) * (centre.y - a.y) - (b.y - a.y) * (centre.x - a.x);
            if (a.y <= centre.y && centre.y < b.y && side > 0) ++winding;
            if (b.y <= centre.y && centre.y < a.y && side < 0) --winding;
          }
        cells[c] = winding > 0 ? Cell::kIn : Cell::kOut;
      }
  }

  const bool outline = display_mode_ == GLU_OUTLINE_POLYGON;
  // Whole cells: a quad strip along each row of cells (a loop around each, outlined).
  for (std::size_t j = 0; j + 1 < nv; ++j) {
    std::size_t i = 0;
    while (i + 1 < nu) {
      if (cells[i * (nv - 1) + j] != Cell::kIn) {
        ++i;
        continue;
      }
      if (outline) {
        out_begin(GL_LINE_LOOP);
        out_vertex(corner(i, j));
        out_vertex(corner(i + 1, j));
        out_vertex(corner(i + 1, j + 1));
        out_vertex(corner(i, j + 1));
        out_end();
        ++i;
        continue;
      }
      out_begin(GL_QUAD_STRIP);
      out_vertex(corner(i, j + 1));
      out_vertex(corner(i, j));
      for (; i + 1 < nu && cells[i * (nv - 1) + j] == Cell::kIn; ++i) {
        out_vertex(corner(i + 1, j + 1));
        out_vertex(corner(i + 1, j));
      }
      out_end();
    }
  }
  // Crossed cells: the loops clipped to the cell, tessellated.
  for (std::size_t i = 0; i + 1 < nu; ++i)
    for (std::size_t j = 0; j + 1 < nv; ++j) {
      if (cells[i * (nv - 1) + j] != Cell::kCrossed) continue;
      const facet::clip::ClipWindow window{us[i], vs[j], us[i + 1], vs[j + 1]};
      std::vector<glm::dvec2> points;
      std::vector<int> sizes;
      for (const Loop& loop : loops) {
        const facet::clip::Polygon part = facet::clip::sutherland_hodgman(loop, window);
        if (part.size() < 3) continue;
        points.insert(points.end(), part.begin(), part.end());
        sizes.push_back(static_cast<int>(part.size()));
      }
      if (sizes.empty()) continue;
      const facet::geom::PolygonTessellation t =
          facet::geom::tessellate_polygon(points, sizes, facet::geom::WindingRule::kPositive);
      const auto position = [&](int v) {
        const auto k = static_cast<std::size_t>(v);
        return k < points.size() ? points[k] : t.crossings[k - points.size()].position;
      };
      if (t.triangles.empty()) continue;
      // (Slivers of no area, where the clipped loops meet a cell's side at points a rounding
      // apart, are left out.)
      const double least = 1e-9 * (us[i + 1] - us[i]) * (vs[j + 1] - vs[j]);
      const auto area = [&](const std::array<int, 3>& tri) {
        const glm::dvec2 a = position(tri[0]), b = position(tri[1]), c = position(tri[2]);
        return ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
      };
      if (!outline) out_begin(GL_TRIANGLES);
      for (const auto& tri : t.triangles) {
        if (area(tri) <= least) continue;
        if (outline) out_begin(GL_LINE_LOOP);
        for (const int v : tri) {
          const glm::dvec2 p = position(v);
          out_vertex(evaluate(vertex, p.x, p.y));
        }
        if (outline) out_end();
      }
      if (!outline) out_end();
    }
}

void GLUnurbs::end_surface() {
  if (state_ == State::kTrim) {
    error(GLU_NURBS_ERROR12);
    state_ = State::kSurface;
  }
  if (state_ != State::kSurface) return error(GLU_NURBS_ERROR13);
  state_ = State::kIdle;
  const SurfaceMap* vertex =
      surface_map([](GLenum type) { return type == GL_MAP2_VERTEX_3 || type == GL_MAP2_VERTEX_4; });
  if (vertex != nullptr) {
    auto_load();
    // (Asked here, outside any glBegin.)
    auto_normal_ = tessellator() ? (normal_ != nullptr || normal_data_ != nullptr)
                                 : glIsEnabled(GL_AUTO_NORMAL) == GL_TRUE;
    try {
      draw_surface(*vertex);
    } catch (const facet::Error&) {
      error(GLU_NURBS_ERROR28);  // trim loops the tessellation refuses
    }
  }
  surfaces_.clear();
  trims_.clear();
}

extern "C" {

GLUnurbs* GLAPIENTRY gluNewNurbsRenderer() {
  return new (std::nothrow) GLUnurbs();
}

void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs* nurb) {
  delete nurb;
}

void GLAPIENTRY gluNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat value) {
  if (nurb != nullptr) nurb->property(property, value);
}

void GLAPIENTRY gluGetNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat* data) {
  if (nurb != nullptr && data != nullptr) nurb->get_property(property, data);
}

void GLAPIENTRY gluNurbsCallback(GLUnurbs* nurb, GLenum which, _GLUfuncptr f) {
  if (nurb != nullptr) nurb->callback(which, f);
}

void GLAPIENTRY gluNurbsCallbackData(GLUnurbs* nurb, GLvoid* data) {
  if (nurb != nullptr) nurb->set_callback_data(data);
}

void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs* nurb, GLvoid* data) {
  gluNurbsCallbackData(nurb, data);
}

void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs* nurb, const GLfloat* model,
                                        const GLfloat* perspective, const GLint* view) {
  if (nurb != nullptr && model != nullptr && perspective != nullptr && view != nullptr)
    nurb->load_sampling_matrices(model, perspective, view);
}

void GLAPIENTRY gluBeginCurve(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->begin_curve();
}

void GLAPIENTRY gluNurbsCurve(GLUnurbs* nurb, GLint knot_count, GLfloat* knots, GLint stride,
                              GLfloat* control, GLint order, GLenum type) {
  if (nurb != nullptr) nurb->curve(knot_count, knots, stride, control, order, type);
}

void GLAPIENTRY gluEndCurve(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->end_curve();
}

void GLAPIENTRY gluBeginSurface(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->begin_surface();
}

void GLAPIENTRY gluNurbsSurface(GLUnurbs* nurb, GLint s_count, GLfloat* s_knots, GLint t_count,
                                GLfloat* t_knots, GLint s_stride, GLint t_stride, GLfloat* control,
                                GLint s_order, GLint t_order, GLenum type) {
  if (nurb != nullptr)
    nurb->surface(s_count, s_knots, t_count, t_knots, s_stride, t_stride, control, s_order, t_order,
                  type);
}

void GLAPIENTRY gluEndSurface(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->end_surface();
}

void GLAPIENTRY gluBeginTrim(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->begin_trim();
}

void GLAPIENTRY gluPwlCurve(GLUnurbs* nurb, GLint count, GLfloat* data, GLint stride, GLenum type) {
  if (nurb != nullptr) nurb->pwl_curve(count, data, stride, type);
}

void GLAPIENTRY gluEndTrim(GLUnurbs* nurb) {
  if (nurb != nullptr) nurb->end_trim();
}

}  // extern "C"
