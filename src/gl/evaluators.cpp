// Evaluators (GL 1.5 §5.1): glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh and
// glGetMap on the context's geom::Evaluators. An evaluated vertex takes the current attributes,
// with those an enabled map gives (and auto-normal's normal) in their place — the current
// values themselves unchanged — and goes where glVertex's would; glEvalMesh issues the
// primitives the spec's loops issue.
#include <vector>

#include <GL/gl.h>

#include "entry.hpp"
#include "enums.hpp"
#include "facet/geom/evaluators.hpp"

namespace facet::gl {

namespace {

using geom::MapTarget;

// The map target a GL enum names, for 1D (GL_MAP1_*) or 2D (GL_MAP2_*) maps.
std::optional<MapTarget> map_target(GLenum target, bool two_d) {
  const auto t = map_target_enum(target);
  if (!t || t->two_d != two_d) return std::nullopt;
  return t->target;
}

// The vertex an evaluation makes, through glVertex's path (inside glBegin/glEnd).
void issue(Context& c, const geom::EvalVertex& e) {
  if (!e.position || !c.inside_begin_end()) return;
  FixedVertex v = c.current_vertex();
  if (e.color) v.color = glm::vec4(*e.color);
  if (e.normal) v.normal = glm::vec3(*e.normal);
  if (e.texcoord) v.tex_coords[0] = glm::vec4(*e.texcoord);
  c.vertex_with(v, glm::vec4(*e.position));
}

GLenum begin_mode(geom::EvalPrimitive p) {
  switch (p) {
    case geom::EvalPrimitive::kPoints:
      return GL_POINTS;
    case geom::EvalPrimitive::kLineStrip:
      return GL_LINE_STRIP;
    case geom::EvalPrimitive::kQuadStrip:
      break;
  }
  return GL_QUAD_STRIP;
}

void eval_mesh(Context& c, const std::vector<geom::EvalBatch>& batches) {
  for (const geom::EvalBatch& b : batches) {
    c.begin(begin_mode(b.primitive));
    for (const geom::EvalVertex& v : b.vertices) issue(c, v);
    c.end();
  }
}

std::optional<geom::EvalMeshMode> mesh_mode(GLenum mode, bool two_d) {
  if (mode == GL_POINT) return geom::EvalMeshMode::kPoint;
  if (mode == GL_LINE) return geom::EvalMeshMode::kLine;
  if (mode == GL_FILL && two_d) return geom::EvalMeshMode::kFill;
  return std::nullopt;
}

// glGetMap's values for `query`, or empty after the error.
std::vector<double> get_map(Context& c, GLenum target, GLenum query) {
  const bool two_d = target >= GL_MAP2_COLOR_4;
  const auto t = map_target(target, two_d);
  if (!t) return c.invalid_enum("target", target), std::vector<double>{};
  if (two_d) {
    const auto& m = c.evaluators.map2_of(*t);
    switch (query) {
      case GL_COEFF:
        return m ? m->points : std::vector<double>{};
      case GL_ORDER:
        return m ? std::vector<double>{static_cast<double>(m->uorder),
                                       static_cast<double>(m->vorder)}
                 : std::vector<double>{1, 1};
      case GL_DOMAIN:
        return m ? std::vector<double>{m->u1, m->u2, m->v1, m->v2}
                 : std::vector<double>{0, 1, 0, 1};
      default:
        return c.invalid_enum("query", query), std::vector<double>{};
    }
  }
  const auto& m = c.evaluators.map1_of(*t);
  switch (query) {
    case GL_COEFF:
      return m ? m->points : std::vector<double>{};
    case GL_ORDER:
      return {m ? static_cast<double>(m->order) : 1.0};
    case GL_DOMAIN:
      return m ? std::vector<double>{m->u1, m->u2} : std::vector<double>{0, 1};
    default:
      return c.invalid_enum("query", query), std::vector<double>{};
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;
namespace geom = facet::geom;

namespace {

// The control points copied now (a display list keeps them): `count` values from `stride`-
// spaced groups of the target's dimension.
template <typename T>
std::vector<double> control_points(GLenum target, bool two_d, GLint ustride, GLint uorder,
                                   GLint vstride, GLint vorder, const T* points) {
  const auto t = gl::map_target(target, two_d);
  if (!t || points == nullptr || uorder < 1 || vorder < 1 || ustride < 1 || vstride < 1 ||
      uorder > geom::kMaxEvalOrder || vorder > geom::kMaxEvalOrder)
    return {};
  const int dim = geom::map_dimension(*t);
  const long long last = static_cast<long long>(uorder - 1) * ustride +
                         static_cast<long long>(vorder - 1) * vstride + dim;
  return std::vector<double>(points, points + last);
}

template <typename T>
void map1(const char* name, GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  const std::vector<double> data = control_points(target, false, stride, order, 1, 1, points);
  entry::command(name, [=](Context& c) {
    const auto t = gl::map_target(target, false);
    if (!t) return c.invalid_enum("target", target);
    c.evaluators.map1(*t, geom::Map1::make(*t, u1, u2, stride, order, data));
  });
}

template <typename T>
void map2(const char* name, GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2,
          GLint vstride, GLint vorder, const T* points) {
  const std::vector<double> data =
      control_points(target, true, ustride, uorder, vstride, vorder, points);
  entry::command(name, [=](Context& c) {
    const auto t = gl::map_target(target, true);
    if (!t) return c.invalid_enum("target", target);
    c.evaluators.map2(*t,
                      geom::Map2::make(*t, u1, u2, ustride, uorder, v1, v2, vstride, vorder, data));
  });
}

void coord1(const char* name, double u) {
  entry::command(
      name, [=](Context& c) { gl::issue(c, c.evaluators.eval_coord1(u)); }, entry::kInside);
}
void coord2(const char* name, double u, double v) {
  entry::command(
      name, [=](Context& c) { gl::issue(c, c.evaluators.eval_coord2(u, v)); }, entry::kInside);
}

template <typename T>
void get(const char* name, GLenum target, GLenum query, T* out) {
  entry::immediate(name, [=](Context& c) {
    const std::vector<double> v = gl::get_map(c, target, query);
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<T>(v[i]);
  });
}

}  // namespace

extern "C" {

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
             const GLfloat* points) {
  map1("glMap1f", target, u1, u2, stride, order, points);
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
             const GLdouble* points) {
  map1("glMap1d", target, u1, u2, stride, order, points);
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
             GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  map2("glMap2f", target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
             GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  map2("glMap2d", target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void glMapGrid1f(GLint n, GLfloat u1, GLfloat u2) {
  entry::command("glMapGrid1f", [=](Context& c) { c.evaluators.map_grid1(n, u1, u2); });
}
void glMapGrid1d(GLint n, GLdouble u1, GLdouble u2) {
  entry::command("glMapGrid1d", [=](Context& c) { c.evaluators.map_grid1(n, u1, u2); });
}
void glMapGrid2f(GLint nu, GLfloat u1, GLfloat u2, GLint nv, GLfloat v1, GLfloat v2) {
  entry::command("glMapGrid2f",
                 [=](Context& c) { c.evaluators.map_grid2(nu, u1, u2, nv, v1, v2); });
}
void glMapGrid2d(GLint nu, GLdouble u1, GLdouble u2, GLint nv, GLdouble v1, GLdouble v2) {
  entry::command("glMapGrid2d",
                 [=](Context& c) { c.evaluators.map_grid2(nu, u1, u2, nv, v1, v2); });
}

void glEvalCoord1f(GLfloat u) {
  coord1("glEvalCoord1f", u);
}
void glEvalCoord1d(GLdouble u) {
  coord1("glEvalCoord1d", u);
}
void glEvalCoord1fv(const GLfloat* u) {
  coord1("glEvalCoord1fv", u[0]);
}
void glEvalCoord1dv(const GLdouble* u) {
  coord1("glEvalCoord1dv", u[0]);
}
void glEvalCoord2f(GLfloat u, GLfloat v) {
  coord2("glEvalCoord2f", u, v);
}
void glEvalCoord2d(GLdouble u, GLdouble v) {
  coord2("glEvalCoord2d", u, v);
}
void glEvalCoord2fv(const GLfloat* u) {
  coord2("glEvalCoord2fv", u[0], u[1]);
}
void glEvalCoord2dv(const GLdouble* u) {
  coord2("glEvalCoord2dv", u[0], u[1]);
}

void glEvalPoint1(GLint i) {
  entry::command(
      "glEvalPoint1", [=](Context& c) { gl::issue(c, c.evaluators.eval_point1(i)); },
      entry::kInside);
}
void glEvalPoint2(GLint i, GLint j) {
  entry::command(
      "glEvalPoint2", [=](Context& c) { gl::issue(c, c.evaluators.eval_point2(i, j)); },
      entry::kInside);
}

void glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  entry::command("glEvalMesh1", [=](Context& c) {
    const auto m = gl::mesh_mode(mode, false);
    if (!m) return c.invalid_enum("mode", mode);
    gl::eval_mesh(c, c.evaluators.eval_mesh1(*m, i1, i2));
  });
}
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  entry::command("glEvalMesh2", [=](Context& c) {
    const auto m = gl::mesh_mode(mode, true);
    if (!m) return c.invalid_enum("mode", mode);
    gl::eval_mesh(c, c.evaluators.eval_mesh2(*m, i1, i2, j1, j2));
  });
}

void glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  get("glGetMapfv", target, query, v);
}
void glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  get("glGetMapdv", target, query, v);
}
void glGetMapiv(GLenum target, GLenum query, GLint* v) {
  get("glGetMapiv", target, query, v);
}

}  // extern "C"
