// GLU's quadrics (GLU 1.3 §6): gluSphere, gluCylinder, gluDisk and gluPartialDisk in every draw
// style (fill, line, silhouette, point), with smooth, flat or no normals, outside or inside
// orientation, and texture coordinates. The surfaces' vertices are Facet's quadric meshes
// (geom/quadric_meshes.hpp, laid out as GLU lays them out); they are handed to GL as the SGI
// implementation hands them — a quad strip per stack or loop, fans at a sphere's poles and a
// disk's centre, line strips along the grid — so that a program's pictures are the ones it
// gets on Mesa: the same triangles, the same provoking vertices, the same lines.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "facet/core/error.hpp"
#include "facet/geom/quadric_meshes.hpp"

struct GLUquadric {
  GLenum normals = GLU_SMOOTH;
  bool texture = false;
  GLenum orientation = GLU_OUTSIDE;
  GLenum draw_style = GLU_FILL;
  void(GLAPIENTRYP error)(GLenum) = nullptr;
};

namespace {

constexpr double kPi = std::numbers::pi;
// GLU's sample implementation caps slices and stacks below its caches' size (240).
constexpr int kMaxSlices = 239;

void report(GLUquadric* q, GLenum error) {
  if (q != nullptr && q->error != nullptr) q->error(error);
}

// The grid of a quadric mesh: vertex (i, j) for slice i ∈ [0, slices] and stack or loop
// j ∈ [0, rows], each with its position, texture coordinates and outward normal.
class Grid {
 public:
  Grid(facet::geom::Mesh mesh, int slices) : mesh_(std::move(mesh)), columns_(slices + 1) {}

  std::size_t at(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(i);
  }
  void vertex(const GLUquadric& q, int i, int j) const {
    const std::size_t k = at(i, j);
    if (q.texture) glTexCoord2f(mesh_.texcoords[k].x, mesh_.texcoords[k].y);
    const glm::vec3& p = mesh_.positions[k];
    glVertex3f(p.x, p.y, p.z);
  }
  const glm::vec3& normal(int i, int j) const { return mesh_.normals[at(i, j)]; }

 private:
  facet::geom::Mesh mesh_;
  int columns_;
};

float sign(const GLUquadric& q) {
  return q.orientation == GLU_INSIDE ? -1.0f : 1.0f;
}

void normal(const GLUquadric& q, glm::vec3 n) {
  if (q.normals != GLU_NONE) glNormal3f(n.x, n.y, n.z);
}

// A sphere's normal at slice angle θ = 2π·a/slices and stack angle φ = π·b/stacks (a and b may
// be half-way between grid lines: the faces' normals of GLU_FLAT).
glm::vec3 sphere_normal(const GLUquadric& q, double a, int slices, double b, int stacks) {
  const double theta = 2 * kPi * a / slices, phi = kPi * b / stacks;
  return sign(q) * glm::vec3(static_cast<float>(std::sin(theta) * std::sin(phi)),
                             static_cast<float>(std::cos(theta) * std::sin(phi)),
                             static_cast<float>(std::cos(phi)));
}

void draw_sphere(GLUquadric* q, double radius, int slices, int stacks) {
  const Grid g(facet::geom::quadric_sphere(radius, slices, stacks), slices);
  const bool flat = q->normals == GLU_FLAT;
  const auto smooth = [&](int i, int j) { return sign(*q) * g.normal(i, j); };
  const bool outside = q->orientation != GLU_INSIDE;
  switch (q->draw_style) {
    case GLU_FILL: {
      int first = 0, last = stacks;
      // Without texture coordinates the poles are fans (their texture coordinates would
      // differ per triangle).
      if (!q->texture) {
        first = 1;
        last = stacks - 1;
        for (const int pole : {0, stacks}) {
          const int ring = pole == 0 ? 1 : stacks - 1;
          if (q->normals == GLU_SMOOTH) normal(*q, smooth(0, pole));
          glBegin(GL_TRIANGLE_FAN);
          g.vertex(*q, 0, pole);
          // Round the top clockwise seen from outside (i downwards), the bottom the other way.
          const bool down = (pole == 0) == outside;
          for (int k = 0; k <= slices; ++k) {
            const int i = down ? slices - k : k;
            if (q->normals == GLU_SMOOTH) normal(*q, smooth(i, ring));
            if (flat && !(down && i == slices))
              normal(*q, sphere_normal(*q, down ? i + 0.5 : i - 0.5, slices,
                                       pole == 0 ? 0.5 : stacks - 0.5, stacks));
            g.vertex(*q, i, ring);
          }
          glEnd();
        }
      }
      for (int j = first; j < last; ++j) {
        // Each pair: the lower vertex (j + 1) then the upper (j) outside; inside the reverse.
        const int a = outside ? j + 1 : j, b = outside ? j : j + 1;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (q->normals == GLU_SMOOTH) normal(*q, smooth(i, a));
          g.vertex(*q, i, a);
          if (q->normals == GLU_SMOOTH) normal(*q, smooth(i, b));
          if (flat) normal(*q, sphere_normal(*q, i - 0.5, slices, j + 0.5, stacks));
          g.vertex(*q, i, b);
        }
        glEnd();
      }
      return;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i < slices; ++i) {
          if (q->normals != GLU_NONE) normal(*q, smooth(i, j));
          g.vertex(*q, i, j);
        }
      glEnd();
      return;
    default:  // GLU_LINE and GLU_SILHOUETTE alike: the stacks' rings and the slices' meridians
      for (int j = 1; j < stacks; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          normal(*q, flat ? sphere_normal(*q, i - 0.5, slices, j, stacks) : smooth(i, j));
          g.vertex(*q, i, j);
        }
        glEnd();
      }
      for (int i = 0; i < slices; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          normal(*q, flat ? sphere_normal(*q, i, slices, j - 0.5, stacks) : smooth(i, j));
          g.vertex(*q, i, j);
        }
        glEnd();
      }
      return;
  }
}

void draw_cylinder(GLUquadric* q, double base, double top, double height, int slices, int stacks) {
  const Grid g(facet::geom::quadric_cylinder(base, top, height, slices, stacks), slices);
  const double delta = base - top, length = std::hypot(delta, height);
  // The side's normal at slice angle 2π·a/slices, z = Δr/L; inside turns only its x and y
  // round (as GLU's sample implementation does).
  const auto side = [&](double a, float z) {
    const double theta = 2 * kPi * a / slices;
    const double xy = sign(*q) * height / length;
    return glm::vec3(static_cast<float>(xy * std::sin(theta)),
                     static_cast<float>(xy * std::cos(theta)), z);
  };
  const auto z_normal = static_cast<float>(delta / length);
  const bool flat = q->normals == GLU_FLAT;
  const auto column = [&](int i) { return flat ? side(i - 0.5, z_normal) : side(i, z_normal); };
  const bool outside = q->orientation != GLU_INSIDE;
  const auto ring = [&](int j) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      normal(*q, column(i));
      g.vertex(*q, i, j);
    }
    glEnd();
  };
  switch (q->draw_style) {
    case GLU_FILL:
      for (int j = 0; j < stacks; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          normal(*q, column(i));
          g.vertex(*q, i, outside ? j : j + 1);
          g.vertex(*q, i, outside ? j + 1 : j);
        }
        glEnd();
      }
      return;
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        normal(*q, side(i, z_normal));
        for (int j = 0; j <= stacks; ++j) g.vertex(*q, i, j);
      }
      glEnd();
      return;
    case GLU_LINE:
      for (int j = 1; j < stacks; ++j) ring(j);
      [[fallthrough]];
    default:  // GLU_SILHOUETTE: the two end rings and the slices' lines
      ring(0);
      ring(stacks);
      for (int i = 0; i < slices; ++i) {
        normal(*q, side(i, 0));
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) g.vertex(*q, i, j);
        glEnd();
      }
      return;
  }
}

void draw_partial_disk(GLUquadric* q, double inner, double outer, int slices, int loops,
                       double start, double sweep) {
  if (sweep < -360 || sweep > 360) sweep = 360;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const Grid g(facet::geom::quadric_partial_disk(inner, outer, slices, loops, start, sweep),
               slices);
  const bool whole = sweep == 360;
  // Whole disks repeat their first slice as the last; partial ones have one slice line more.
  const int slice_lines = whole ? slices : slices + 1;
  normal(*q, {0, 0, sign(*q)});
  const bool outside = q->orientation != GLU_INSIDE;
  const auto ring = [&](int j) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) g.vertex(*q, i, j);
    glEnd();
  };
  const auto radial = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) g.vertex(*q, i, j);
    glEnd();
  };
  switch (q->draw_style) {
    case GLU_FILL: {
      int strips = loops;
      if (inner == 0) {
        // The centre is a fan to the innermost ring.
        strips = loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        if (q->texture) glTexCoord2f(0.5f, 0.5f);
        glVertex3f(0, 0, 0);
        for (int k = 0; k <= slices; ++k) {
          const int i = outside ? slices - k : k;
          g.vertex(*q, i, loops - 1);
        }
        glEnd();
      }
      for (int j = 0; j < strips; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          g.vertex(*q, i, outside ? j : j + 1);
          g.vertex(*q, i, outside ? j + 1 : j);
        }
        glEnd();
      }
      return;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slice_lines; ++i)
        for (int j = 0; j <= loops; ++j) g.vertex(*q, i, j);
      glEnd();
      return;
    case GLU_LINE:
      if (inner == outer) return ring(0);
      for (int j = 0; j <= loops; ++j) ring(j);
      for (int i = 0; i < slice_lines; ++i) radial(i);
      return;
    default:  // GLU_SILHOUETTE: the boundary
      if (!whole) {
        radial(0);
        radial(slices);
      }
      ring(0);
      if (inner != outer) ring(loops);
      return;
  }
}

// Runs a draw, reporting GLU_INVALID_VALUE for what the meshes refuse.
template <typename Draw>
void checked(GLUquadric* q, Draw&& draw) {
  if (q == nullptr) return;
  try {
    draw();
  } catch (const facet::Error&) {
    report(q, GLU_INVALID_VALUE);
  }
}

}  // namespace

extern "C" {

GLUquadric* gluNewQuadric(void) {
  return new (std::nothrow) GLUquadric;
}

void gluDeleteQuadric(GLUquadric* q) {
  delete q;
}

void gluQuadricCallback(GLUquadric* q, GLenum which, _GLUfuncptr fn) {
  if (q == nullptr) return;
  if (which != GLU_ERROR) return report(q, GLU_INVALID_ENUM);
  q->error = reinterpret_cast<void(GLAPIENTRYP)(GLenum)>(fn);
}

void gluQuadricNormals(GLUquadric* q, GLenum normals) {
  if (q == nullptr) return;
  if (normals != GLU_SMOOTH && normals != GLU_FLAT && normals != GLU_NONE)
    return report(q, GLU_INVALID_ENUM);
  q->normals = normals;
}

void gluQuadricTexture(GLUquadric* q, GLboolean texture) {
  if (q != nullptr) q->texture = texture != GL_FALSE;
}

void gluQuadricOrientation(GLUquadric* q, GLenum orientation) {
  if (q == nullptr) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return report(q, GLU_INVALID_ENUM);
  q->orientation = orientation;
}

void gluQuadricDrawStyle(GLUquadric* q, GLenum style) {
  if (q == nullptr) return;
  if (style != GLU_POINT && style != GLU_LINE && style != GLU_FILL && style != GLU_SILHOUETTE)
    return report(q, GLU_INVALID_ENUM);
  q->draw_style = style;
}

void gluSphere(GLUquadric* q, GLdouble radius, GLint slices, GLint stacks) {
  checked(q, [&] {
    draw_sphere(q, radius, std::min(slices, kMaxSlices), std::min(stacks, kMaxSlices));
  });
}

void gluCylinder(GLUquadric* q, GLdouble base, GLdouble top, GLdouble height, GLint slices,
                 GLint stacks) {
  checked(q, [&] { draw_cylinder(q, base, top, height, std::min(slices, kMaxSlices), stacks); });
}

void gluDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  checked(q,
          [&] { draw_partial_disk(q, inner, outer, std::min(slices, kMaxSlices), loops, 0, 360); });
}

void gluPartialDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops,
                    GLdouble start, GLdouble sweep) {
  checked(q, [&] {
    draw_partial_disk(q, inner, outer, std::min(slices, kMaxSlices), loops, start, sweep);
  });
}

}  // extern "C"
