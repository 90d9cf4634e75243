// GLUT's geometry entry points — glutSolidSphere … glutWireTeapot — drawing the shapes of
// shapes.hpp with the GL calls freeglut 3 makes: for a fixed-function context the vertex and
// normal arrays (and the solid teapot's texture coordinates) enabled and pointed at, each draw
// of the shape made with glDrawArrays or glDrawElements, and the arrays disabled again (a
// program's own array state is not kept, as in freeglut); where the program has named the
// generic attributes the shapes feed (glutSetVertexAttribCoord3, glutSetVertexAttribNormal,
// glutSetVertexAttribTexCoord2), GL 2.0's way, each array in a buffer object of its own. With the
// current window's GLUT_GEOMETRY_VISUALIZE_NORMALS option set, a solid also shows its normals: a
// line from each vertex a quarter of the normal long, in the current colour's complement.
//
// Two things freeglut keeps between calls are kept here too, since they show: the teapot's
// normals are the ones computed for the first size drawn (solid and wire each), and a sponge
// of more levels than memory allows is its fatal error.
#include <GL/freeglut.h>
#include <GL/glext.h>

#include <optional>

#include "entry.hpp"
#include "facet/glut/shapes.hpp"

namespace glut = facet::glut;

namespace {

// A buffer object of `data` bound to generic attribute `attribute` (none where it is −1 or
// there is no data): the buffer's name, or 0.
GLuint attribute_buffer(GLint attribute, const std::vector<float>& data, GLint components) {
  if (attribute < 0 || data.empty()) return 0;
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(static_cast<GLuint>(attribute));
  glVertexAttribPointer(static_cast<GLuint>(attribute), components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return buffer;
}

void draw_normals(const glut::Shape& s) {
  std::vector<float> lines;
  lines.reserve(s.vertices.size() * 2);
  for (std::size_t i = 0; i < s.vertices.size(); i += 3) {
    for (std::size_t k = 0; k < 3; ++k) lines.push_back(s.vertices[i + k]);
    for (std::size_t k = 0; k < 3; ++k) lines.push_back(s.vertices[i + k] + s.normals[i + k] / 4.f);
  }
  GLfloat color[4];
  glGetFloatv(GL_CURRENT_COLOR, color);
  glColor4f(1 - color[0], 1 - color[1], 1 - color[2], color[3]);
  const glut::Window* w = glut::runtime().current();
  if (w != nullptr && w->vertex_attribute >= 0) {
    // (GL 2.0's way, as the shape was drawn.)
    GLuint buffer = attribute_buffer(w->vertex_attribute, lines, 3);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 3));
    glDisableVertexAttribArray(static_cast<GLuint>(w->vertex_attribute));
    glDeleteBuffers(1, &buffer);
  } else {
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, lines.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 3));
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glColor4f(color[0], color[1], color[2], color[3]);
}

// GL 2.0's draw, as freeglut's fghDrawGeometry*20: the shape's arrays in buffer objects given
// to the window's attributes, its indices in an element array buffer, all unbound (the element
// array binding left 0, as freeglut leaves it) and deleted after.
void draw_generic(const glut::Shape& s, const glut::Window& w) {
  const GLuint buffers[3] = {attribute_buffer(w.vertex_attribute, s.vertices, 3),
                             attribute_buffer(w.normal_attribute, s.normals, 3),
                             attribute_buffer(w.texcoord_attribute, s.texcoords, 2)};
  const GLint attributes[3] = {w.vertex_attribute, w.normal_attribute, w.texcoord_attribute};
  for (const glut::ShapeDraw& d : s.draws) {
    GLuint elements = 0;
    if (!d.indices.empty()) {
      glGenBuffers(1, &elements);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(d.indices.size() * sizeof(GLushort)), d.indices.data(),
                   GL_STATIC_DRAW);
    }
    for (int k = 0; k < d.parts; ++k) {
      if (d.indices.empty()) {
        glDrawArrays(d.mode, k * d.per_part, d.per_part);
      } else {
        const std::size_t offset = static_cast<std::size_t>(k) * d.per_part * sizeof(GLushort);
        glDrawElements(d.mode, d.per_part, GL_UNSIGNED_SHORT, reinterpret_cast<void*>(offset));
      }
    }
    if (elements != 0) {
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
      glDeleteBuffers(1, &elements);
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (buffers[k] == 0) continue;
    glDisableVertexAttribArray(static_cast<GLuint>(attributes[k]));
    glDeleteBuffers(1, &buffers[k]);
  }
}

void draw(const glut::Shape& s, glut::Style style) {
  if (s.empty()) return;
  const glut::Window* w = glut::runtime().current();
  if (w != nullptr && (w->vertex_attribute >= 0 || w->normal_attribute >= 0)) {
    draw_generic(s, *w);
    if (style == glut::Style::kSolid && w->visualize_normals) draw_normals(s);
    return;
  }
  const bool textured = !s.texcoords.empty();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s.vertices.data());
  glNormalPointer(GL_FLOAT, 0, s.normals.data());
  if (textured) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, s.texcoords.data());
  }
  for (const glut::ShapeDraw& d : s.draws) {
    for (int k = 0; k < d.parts; ++k) {
      if (d.indices.empty()) {
        glDrawArrays(d.mode, k * d.per_part, d.per_part);
      } else {
        glDrawElements(d.mode, d.per_part, GL_UNSIGNED_SHORT,
                       d.indices.data() + static_cast<std::size_t>(k) * d.per_part);
      }
    }
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  if (textured) glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  if (style == glut::Style::kSolid && w != nullptr && w->visualize_normals) draw_normals(s);
}

void draw_teapot(const char* function, double size, glut::Style style) {
  glut::entry::initialized(function);
  static std::optional<std::vector<float>> first_normals[2];
  glut::Shape s = glut::teapot(static_cast<GLfloat>(size), style);
  std::optional<std::vector<float>>& normals = first_normals[style == glut::Style::kWire];
  if (normals) {
    s.normals = *normals;
  } else {
    normals = s.normals;
  }
  draw(s, style);
}

// freeglut makes 4^levels tetrahedra; past ten levels (12 million vertices) Facet says what
// freeglut says when it cannot have the memory.
constexpr int kMaxSpongeLevels = 10;

void draw_sponge(const char* function, int levels, const double offset[3], double scale,
                 glut::Style style) {
  glut::entry::initialized(function);
  if (levels > kMaxSpongeLevels) glut::fatal("Failed to allocate memory in fghSierpinskiSponge");
  draw(glut::sierpinski_sponge(levels, {offset[0], offset[1], offset[2]},
                               static_cast<GLfloat>(scale), style),
       style);
}

void draw_polyhedron(const char* function, glut::Polyhedron which, glut::Style style) {
  glut::entry::initialized(function);
  draw(glut::polyhedron(which, style), style);
}

constexpr glut::Style kSolid = glut::Style::kSolid;
constexpr glut::Style kWire = glut::Style::kWire;

}  // namespace

extern "C" {

void glutSolidSphere(double radius, GLint slices, GLint stacks) {
  glut::entry::initialized("glutSolidSphere");
  draw(glut::sphere(static_cast<GLfloat>(radius), slices, stacks, kSolid), kSolid);
}
void glutWireSphere(double radius, GLint slices, GLint stacks) {
  glut::entry::initialized("glutWireSphere");
  draw(glut::sphere(static_cast<GLfloat>(radius), slices, stacks, kWire), kWire);
}

void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  glut::entry::initialized("glutSolidCone");
  draw(glut::cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks, kSolid),
       kSolid);
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  glut::entry::initialized("glutWireCone");
  draw(glut::cone(static_cast<GLfloat>(base), static_cast<GLfloat>(height), slices, stacks, kWire),
       kWire);
}

void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) {
  glut::entry::initialized("glutSolidCylinder");
  draw(glut::cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks,
                      kSolid),
       kSolid);
}
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) {
  glut::entry::initialized("glutWireCylinder");
  draw(glut::cylinder(static_cast<GLfloat>(radius), static_cast<GLfloat>(height), slices, stacks,
                      kWire),
       kWire);
}

void glutSolidTorus(double inner_radius, double outer_radius, GLint sides, GLint rings) {
  glut::entry::initialized("glutSolidTorus");
  draw(glut::torus(static_cast<GLfloat>(inner_radius), static_cast<GLfloat>(outer_radius), sides,
                   rings, kSolid),
       kSolid);
}
void glutWireTorus(double inner_radius, double outer_radius, GLint sides, GLint rings) {
  glut::entry::initialized("glutWireTorus");
  draw(glut::torus(static_cast<GLfloat>(inner_radius), static_cast<GLfloat>(outer_radius), sides,
                   rings, kWire),
       kWire);
}

void glutSolidCube(double size) {
  glut::entry::initialized("glutSolidCube");
  draw(glut::cube(static_cast<GLfloat>(size), kSolid), kSolid);
}
void glutWireCube(double size) {
  glut::entry::initialized("glutWireCube");
  draw(glut::cube(static_cast<GLfloat>(size), kWire), kWire);
}

void glutSolidTetrahedron() {
  draw_polyhedron("glutSolidTetrahedron", glut::Polyhedron::kTetrahedron, kSolid);
}
void glutWireTetrahedron() {
  draw_polyhedron("glutWireTetrahedron", glut::Polyhedron::kTetrahedron, kWire);
}
void glutSolidOctahedron() {
  draw_polyhedron("glutSolidOctahedron", glut::Polyhedron::kOctahedron, kSolid);
}
void glutWireOctahedron() {
  draw_polyhedron("glutWireOctahedron", glut::Polyhedron::kOctahedron, kWire);
}
void glutSolidIcosahedron() {
  draw_polyhedron("glutSolidIcosahedron", glut::Polyhedron::kIcosahedron, kSolid);
}
void glutWireIcosahedron() {
  draw_polyhedron("glutWireIcosahedron", glut::Polyhedron::kIcosahedron, kWire);
}
void glutSolidDodecahedron() {
  draw_polyhedron("glutSolidDodecahedron", glut::Polyhedron::kDodecahedron, kSolid);
}
void glutWireDodecahedron() {
  draw_polyhedron("glutWireDodecahedron", glut::Polyhedron::kDodecahedron, kWire);
}
void glutSolidRhombicDodecahedron() {
  draw_polyhedron("glutSolidRhombicDodecahedron", glut::Polyhedron::kRhombicDodecahedron, kSolid);
}
void glutWireRhombicDodecahedron() {
  draw_polyhedron("glutWireRhombicDodecahedron", glut::Polyhedron::kRhombicDodecahedron, kWire);
}

void glutSolidSierpinskiSponge(int levels, double offset[3], double scale) {
  draw_sponge("glutSolidSierpinskiSponge", levels, offset, scale, kSolid);
}
void glutWireSierpinskiSponge(int levels, double offset[3], double scale) {
  draw_sponge("glutWireSierpinskiSponge", levels, offset, scale, kWire);
}

void glutSolidTeapot(double size) {
  draw_teapot("glutSolidTeapot", size, kSolid);
}
void glutWireTeapot(double size) {
  draw_teapot("glutWireTeapot", size, kWire);
}

}  // extern "C"
