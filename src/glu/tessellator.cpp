// GLU's polygon tessellator (GLU 1.3 §5): gluNewTess, the polygon and contour calls, the
// callbacks (with and without polygon data), the winding rule, boundary-only output, the
// normal, and the old gluBeginPolygon interface.
//
// The vertices are projected onto a plane (perpendicular to the normal's longest axis, as
// the SGI implementation projects them, so that the same contours are inside), and the plane's
// polygon is tessellated by Facet's geom (polygon_tessellation.hpp): the combine callback makes
// the vertices where edges cross, from the weights geom gives. A single convex contour is drawn
// as a fan of its own vertices, as the SGI implementation draws it; everything else as
// triangles, with edge flags when the program asks for them, or as the boundary's loops.
#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/polygon_tessellation.hpp"

namespace {

// The SGI implementation draws contours of up to 100 vertices without building its mesh when
// they are convex.
constexpr std::size_t kMaxFanVertices = 100;

}  // namespace

class GLUtesselator {
 public:
  enum class TessState { kDormant, kInPolygon, kInContour };
  struct TessVertex {
    glm::dvec3 coords;
    void* data;
  };

  void callback(GLenum which, _GLUfuncptr f);
  void property(GLenum which, GLdouble value);
  void get_property(GLenum which, GLdouble* value);
  void normal(glm::dvec3 n) { normal_ = n; }

  void begin_polygon(void* data);
  void begin_contour();
  void vertex(const GLdouble* location, void* data);
  void end_contour();
  void end_polygon();
  void make_dormant() { require(TessState::kDormant); }

 private:
  void error(GLenum e) {
    if (error_data_ != nullptr)
      error_data_(e, polygon_data_);
    else if (error_ != nullptr)
      error_(e);
  }
  void call_begin(GLenum mode) {
    if (begin_data_ != nullptr)
      begin_data_(mode, polygon_data_);
    else if (begin_ != nullptr)
      begin_(mode);
  }
  void call_vertex(void* data) {
    if (vertex_data_ != nullptr)
      vertex_data_(data, polygon_data_);
    else if (vertex_ != nullptr)
      vertex_(data);
  }
  void call_end() {
    if (end_data_ != nullptr)
      end_data_(polygon_data_);
    else if (end_ != nullptr)
      end_();
  }
  void call_edge_flag(GLboolean flag) {
    if (edge_flag_data_ != nullptr)
      edge_flag_data_(flag, polygon_data_);
    else if (edge_flag_ != nullptr)
      edge_flag_(flag);
  }
  bool wants_edge_flags() const { return edge_flag_data_ != nullptr || edge_flag_ != nullptr; }
  // Whether the combine callback gave a vertex's data.
  bool call_combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) {
    if (combine_data_ != nullptr)
      combine_data_(coords, data, weights, out, polygon_data_);
    else if (combine_ != nullptr)
      combine_(coords, data, weights, out);
    return *out != nullptr;
  }

  // Moves to `state` through the calls a program left out, reporting each as GLU does.
  void require(TessState state);
  bool draw_as_fan();
  void tessellate();

  TessState state_ = TessState::kDormant;
  GLenum winding_rule_ = GLU_TESS_WINDING_ODD;
  bool boundary_only_ = false;
  double tolerance_ = 0;
  glm::dvec3 normal_{0};
  void* polygon_data_ = nullptr;
  std::vector<TessVertex> vertices_;
  std::vector<int> contour_sizes_;

  void(GLAPIENTRYP begin_)(GLenum) = nullptr;
  void(GLAPIENTRYP begin_data_)(GLenum, void*) = nullptr;
  void(GLAPIENTRYP edge_flag_)(GLboolean) = nullptr;
  void(GLAPIENTRYP edge_flag_data_)(GLboolean, void*) = nullptr;
  void(GLAPIENTRYP vertex_)(void*) = nullptr;
  void(GLAPIENTRYP vertex_data_)(void*, void*) = nullptr;
  void(GLAPIENTRYP end_)() = nullptr;
  void(GLAPIENTRYP end_data_)(void*) = nullptr;
  void(GLAPIENTRYP combine_)(GLdouble[3], void* [4], GLfloat[4], void**) = nullptr;
  void(GLAPIENTRYP combine_data_)(GLdouble[3], void* [4], GLfloat[4], void**, void*) = nullptr;
  void(GLAPIENTRYP error_)(GLenum) = nullptr;
  void(GLAPIENTRYP error_data_)(GLenum, void*) = nullptr;
};

void GLUtesselator::callback(GLenum which, _GLUfuncptr f) {
  // Each slot holds the program's function as the type GLU documents for it.
  const auto set = [f](auto& slot) {
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(f);
  };
  switch (which) {
    case GLU_TESS_BEGIN:
      return set(begin_);
    case GLU_TESS_BEGIN_DATA:
      return set(begin_data_);
    case GLU_TESS_EDGE_FLAG:
      return set(edge_flag_);
    case GLU_TESS_EDGE_FLAG_DATA:
      return set(edge_flag_data_);
    case GLU_TESS_VERTEX:
      return set(vertex_);
    case GLU_TESS_VERTEX_DATA:
      return set(vertex_data_);
    case GLU_TESS_END:
      return set(end_);
    case GLU_TESS_END_DATA:
      return set(end_data_);
    case GLU_TESS_COMBINE:
      return set(combine_);
    case GLU_TESS_COMBINE_DATA:
      return set(combine_data_);
    case GLU_TESS_ERROR:
      return set(error_);
    case GLU_TESS_ERROR_DATA:
      return set(error_data_);
    default:
      error(GLU_INVALID_ENUM);
  }
}

void GLUtesselator::property(GLenum which, GLdouble value) {
  switch (which) {
    case GLU_TESS_TOLERANCE:
      if (value >= 0 && value <= 1) tolerance_ = value;  // else ignored, as the SGI code does
      return;
    case GLU_TESS_WINDING_RULE: {
      const auto rule = static_cast<GLenum>(value);
      if (static_cast<GLdouble>(rule) != value || rule < GLU_TESS_WINDING_ODD ||
          rule > GLU_TESS_WINDING_ABS_GEQ_TWO)
        return error(GLU_INVALID_VALUE);
      winding_rule_ = rule;
      return;
    }
    case GLU_TESS_BOUNDARY_ONLY:
      boundary_only_ = value != 0;
      return;
    default:
      error(GLU_INVALID_ENUM);
  }
}

void GLUtesselator::get_property(GLenum which, GLdouble* value) {
  switch (which) {
    case GLU_TESS_TOLERANCE:
      *value = tolerance_;
      return;
    case GLU_TESS_WINDING_RULE:
      *value = winding_rule_;
      return;
    case GLU_TESS_BOUNDARY_ONLY:
      *value = boundary_only_ ? 1 : 0;
      return;
    default:
      *value = 0;
      error(GLU_INVALID_ENUM);
  }
}

void GLUtesselator::require(TessState state) {
  while (state_ < state) {
    if (state_ == TessState::kDormant) {
      error(GLU_TESS_MISSING_BEGIN_POLYGON);
      begin_polygon(nullptr);
    } else {
      error(GLU_TESS_MISSING_BEGIN_CONTOUR);
      begin_contour();
    }
  }
  while (state_ > state) {
    if (state_ == TessState::kInContour) {
      error(GLU_TESS_MISSING_END_CONTOUR);
      end_contour();
    } else {
      error(GLU_TESS_MISSING_END_POLYGON);  // and the polygon is dropped
      vertices_.clear();
      contour_sizes_.clear();
      state_ = TessState::kDormant;
    }
  }
}

void GLUtesselator::begin_polygon(void* data) {
  require(TessState::kDormant);
  state_ = TessState::kInPolygon;
  polygon_data_ = data;
  vertices_.clear();
  contour_sizes_.clear();
}

void GLUtesselator::begin_contour() {
  require(TessState::kInPolygon);
  state_ = TessState::kInContour;
  contour_sizes_.push_back(0);
}

void GLUtesselator::vertex(const GLdouble* location, void* data) {
  require(TessState::kInContour);
  glm::dvec3 p(location[0], location[1], location[2]);
  bool too_large = false;
  for (int i = 0; i < 3; ++i) {
    if (p[i] < -GLU_TESS_MAX_COORD || p[i] > GLU_TESS_MAX_COORD) too_large = true;
    p[i] = std::clamp(p[i], -GLU_TESS_MAX_COORD, GLU_TESS_MAX_COORD);
  }
  if (too_large) error(GLU_TESS_COORD_TOO_LARGE);
  vertices_.push_back({p, data});
  ++contour_sizes_.back();
}

void GLUtesselator::end_contour() {
  require(TessState::kInContour);
  state_ = TessState::kInPolygon;
}

void GLUtesselator::end_polygon() {
  require(TessState::kInPolygon);
  state_ = TessState::kDormant;
  const bool one_contour =
      std::count_if(contour_sizes_.begin(), contour_sizes_.end(), [](int n) { return n > 0; }) <= 1;
  if (!(one_contour && vertices_.size() <= kMaxFanVertices && !wants_edge_flags() && draw_as_fan()))
    tessellate();
  vertices_.clear();
  contour_sizes_.clear();
  polygon_data_ = nullptr;
}

// A single contour whose fan from its first vertex turns one way throughout is drawn as that
// fan (or as its loop, boundary only), reversed if it turns against the normal. Returns false
// when the contour is not such a fan.
bool GLUtesselator::draw_as_fan() {
  const std::size_t n = vertices_.size();
  if (n < 3) return true;  // nothing to draw
  const glm::dvec3 v0 = vertices_[0].coords;
  glm::dvec3 norm = normal_;
  if (norm == glm::dvec3(0)) {
    // The fan's triangles' normals, those facing away from the sum so far reversed (so that a
    // self-crossing contour still gets a sensible normal).
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const glm::dvec3 t = glm::cross(vertices_[i].coords - v0, vertices_[i + 1].coords - v0);
      norm += glm::dot(t, norm) >= 0 ? t : -t;
    }
  }
  int sign = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d =
        glm::dot(glm::cross(vertices_[i].coords - v0, vertices_[i + 1].coords - v0), norm);
    if (d == 0) continue;
    const int s = d > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  if (sign == 0) return true;  // every triangle degenerate
  switch (winding_rule_) {
    case GLU_TESS_WINDING_POSITIVE:
      if (sign < 0) return true;
      break;
    case GLU_TESS_WINDING_NEGATIVE:
      if (sign > 0) return true;
      break;
    case GLU_TESS_WINDING_ABS_GEQ_TWO:
      return true;
    default:
      break;
  }
  call_begin(boundary_only_ ? GL_LINE_LOOP : n > 3 ? GL_TRIANGLE_FAN : GL_TRIANGLES);
  call_vertex(vertices_[0].data);
  if (sign > 0)
    for (std::size_t i = 1; i < n; ++i) call_vertex(vertices_[i].data);
  else
    for (std::size_t i = n - 1; i > 0; --i) call_vertex(vertices_[i].data);
  call_end();
  return true;
}

namespace {

// The polygon's normal when the program gives none: across the vertices furthest apart along
// the axis they spread most on, and the vertex furthest from the line through them.
glm::dvec3 computed_normal(const std::vector<GLUtesselator::TessVertex>& vertices) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  std::array<std::size_t, 3> lo_vertex{}, hi_vertex{};
  for (std::size_t k = 0; k < vertices.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      const double c = vertices[k].coords[i];
      if (c < lo[i]) lo[i] = c, lo_vertex[static_cast<std::size_t>(i)] = k;
      if (c > hi[i]) hi[i] = c, hi_vertex[static_cast<std::size_t>(i)] = k;
    }
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  if (!(lo[axis] < hi[axis])) return {0, 0, 1};  // all one point
  const glm::dvec3 v1 = vertices[lo_vertex[static_cast<std::size_t>(axis)]].coords;
  const glm::dvec3 v2 = vertices[hi_vertex[static_cast<std::size_t>(axis)]].coords;
  const glm::dvec3 d1 = v1 - v2;
  glm::dvec3 norm(0);
  double longest = 0;
  for (const GLUtesselator::TessVertex& v : vertices) {
    const glm::dvec3 n = glm::cross(d1, v.coords - v2);
    if (const double len2 = glm::dot(n, n); len2 > longest) longest = len2, norm = n;
  }
  if (longest <= 0) {
    // All on one line: any normal across it.
    norm = glm::dvec3(0);
    int shortest = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(d1[i]) < std::abs(d1[shortest])) shortest = i;
    norm[shortest] = 1;
  }
  return norm;
}

facet::geom::WindingRule winding_rule(GLenum rule) {
  switch (rule) {
    case GLU_TESS_WINDING_NONZERO:
      return facet::geom::WindingRule::kNonZero;
    case GLU_TESS_WINDING_POSITIVE:
      return facet::geom::WindingRule::kPositive;
    case GLU_TESS_WINDING_NEGATIVE:
      return facet::geom::WindingRule::kNegative;
    case GLU_TESS_WINDING_ABS_GEQ_TWO:
      return facet::geom::WindingRule::kAbsGeqTwo;
    default:
      return facet::geom::WindingRule::kOdd;
  }
}

}  // namespace

void GLUtesselator::tessellate() {
  if (vertices_.empty()) return;
  const bool given = normal_ != glm::dvec3(0);
  const glm::dvec3 norm = given ? normal_ : computed_normal(vertices_);
  // The plane of the two other axes, turned so that a contour counter-clockwise about the
  // normal is counter-clockwise in it.
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(norm[i]) > std::abs(norm[axis])) axis = i;
  const int s_axis = (axis + 1) % 3, t_axis = (axis + 2) % 3;
  const double t_sign = norm[axis] > 0 ? 1 : -1;
  std::vector<glm::dvec2> plane;
  plane.reserve(vertices_.size());
  for (const TessVertex& v : vertices_)
    plane.emplace_back(v.coords[s_axis], t_sign * v.coords[t_axis]);
  if (!given) {
    // With a normal of its own choosing, the tessellator faces it so that the contours' area
    // is positive.
    double area = 0;
    std::size_t first = 0;
    for (const int size : contour_sizes_) {
      for (int k = 0; k < size; ++k) {
        const glm::dvec2 a = plane[first + static_cast<std::size_t>(k)];
        const glm::dvec2 b = plane[first + static_cast<std::size_t>((k + 1) % size)];
        area += (a.x - b.x) * (a.y + b.y);
      }
      first += static_cast<std::size_t>(size);
    }
    if (area < 0)
      for (glm::dvec2& p : plane) p.y = -p.y;
  }
  facet::geom::PolygonTessellation t;
  try {
    t = facet::geom::tessellate_polygon(plane, contour_sizes_, winding_rule(winding_rule_));
  } catch (const std::bad_alloc&) {
    return error(GLU_OUT_OF_MEMORY);
  } catch (const facet::Error&) {
    return;  // a coordinate that is not a number: no polygon
  }

  // The crossings' vertices, from the program's combine callback.
  std::vector<void*> data;
  data.reserve(vertices_.size() + t.crossings.size());
  std::vector<glm::dvec3> coords;
  for (const TessVertex& v : vertices_) {
    data.push_back(v.data);
    coords.push_back(v.coords);
  }
  for (const facet::geom::CrossingVertex& c : t.crossings) {
    GLdouble location[3] = {0, 0, 0};
    void* sources[4];
    GLfloat weights[4];
    glm::dvec3 p(0);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto s = static_cast<std::size_t>(c.sources[k]);
      sources[k] = data[s];
      weights[k] = static_cast<GLfloat>(c.weights[k]);
      p += c.weights[k] * coords[s];
    }
    location[0] = p.x, location[1] = p.y, location[2] = p.z;
    void* out = nullptr;
    if (!call_combine(location, sources, weights, &out)) {
      error(GLU_TESS_NEED_COMBINE_CALLBACK);
      return;
    }
    data.push_back(out);
    coords.push_back(p);
  }
  const auto vertex = [&](int v) { call_vertex(data[static_cast<std::size_t>(v)]); };

  if (boundary_only_) {
    for (const std::vector<int>& loop : t.contours) {
      call_begin(GL_LINE_LOOP);
      for (const int v : loop) vertex(v);
      call_end();
    }
    return;
  }
  if (t.triangles.empty()) return;
  call_begin(GL_TRIANGLES);
  const bool flags = wants_edge_flags();
  int edge_state = -1;
  for (std::size_t i = 0; i < t.triangles.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      if (flags && static_cast<int>(t.boundary_edges[i][k]) != edge_state) {
        edge_state = t.boundary_edges[i][k];
        call_edge_flag(static_cast<GLboolean>(edge_state));
      }
      vertex(t.triangles[i][k]);
    }
  call_end();
}

extern "C" {

GLUtesselator* GLAPIENTRY gluNewTess() {
  return new (std::nothrow) GLUtesselator();
}

void GLAPIENTRY gluDeleteTess(GLUtesselator* tess) {
  if (tess == nullptr) return;
  tess->make_dormant();
  delete tess;
}

void GLAPIENTRY gluTessCallback(GLUtesselator* tess, GLenum which, _GLUfuncptr f) {
  if (tess != nullptr) tess->callback(which, f);
}

void GLAPIENTRY gluTessProperty(GLUtesselator* tess, GLenum which, GLdouble value) {
  if (tess != nullptr) tess->property(which, value);
}

void GLAPIENTRY gluGetTessProperty(GLUtesselator* tess, GLenum which, GLdouble* value) {
  if (tess != nullptr && value != nullptr) tess->get_property(which, value);
}

void GLAPIENTRY gluTessNormal(GLUtesselator* tess, GLdouble x, GLdouble y, GLdouble z) {
  if (tess != nullptr) tess->normal({x, y, z});
}

void GLAPIENTRY gluTessBeginPolygon(GLUtesselator* tess, GLvoid* data) {
  if (tess != nullptr) tess->begin_polygon(data);
}

void GLAPIENTRY gluTessBeginContour(GLUtesselator* tess) {
  if (tess != nullptr) tess->begin_contour();
}

void GLAPIENTRY gluTessVertex(GLUtesselator* tess, GLdouble* location, GLvoid* data) {
  if (tess != nullptr && location != nullptr) tess->vertex(location, data);
}

void GLAPIENTRY gluTessEndContour(GLUtesselator* tess) {
  if (tess != nullptr) tess->end_contour();
}

void GLAPIENTRY gluTessEndPolygon(GLUtesselator* tess) {
  if (tess != nullptr) tess->end_polygon();
}

// GLU 1.1's interface: one polygon of contours separated by gluNextContour (whose type GLU
// ignores).
void GLAPIENTRY gluBeginPolygon(GLUtesselator* tess) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
}

void GLAPIENTRY gluNextContour(GLUtesselator* tess, GLenum) {
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
}

void GLAPIENTRY gluEndPolygon(GLUtesselator* tess) {
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}

}  // extern "C"
