// GLUT's round shapes (shapes.hpp): sphere, cone, cylinder and torus, built as freeglut 3 builds
// them. Their circles are tables of sin and cos: n + 1 samples of the angle 2π/n (π/n for a
// sphere's stacks) in float, each sine and cosine taken in double of the float angle and
// rounded to float; a negative n runs the circle the other way (the slices are laid out
// clockwise seen from +z, so that the strips wind counter-clockwise from outside). Solids are
// triangle strips, one a stack (or a side of the torus); wire shapes are line loops round
// every stack and lines or strips along every slice.
#include <GL/gl.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "facet/glut/runtime.hpp"
#include "facet/glut/shapes.hpp"

namespace facet::glut {
namespace {

struct CircleTable {
  std::vector<float> sin, cos;  // n + 1 entries, the last the first again (or cos π, sin π)
};

CircleTable circle_table(int n, bool half_circle) {
  const int size = std::abs(n);
  const float angle = static_cast<float>(half_circle ? 1 : 2) *
                      static_cast<float>(std::numbers::pi) / static_cast<float>(n == 0 ? 1 : n);
  CircleTable t;
  t.sin.resize(static_cast<std::size_t>(size) + 1);
  t.cos.resize(static_cast<std::size_t>(size) + 1);
  t.sin[0] = 0.0f;
  t.cos[0] = 1.0f;
  for (int i = 1; i < size; ++i) {
    const double a = static_cast<double>(angle * static_cast<float>(i));
    t.sin[static_cast<std::size_t>(i)] = static_cast<float>(std::sin(a));
    t.cos[static_cast<std::size_t>(i)] = static_cast<float>(std::cos(a));
  }
  t.sin[static_cast<std::size_t>(size)] = half_circle ? 0.0f : t.sin[0];
  t.cos[static_cast<std::size_t>(size)] = half_circle ? -1.0f : t.cos[0];
  return t;
}

void add(std::vector<float>& v, float x, float y, float z) {
  v.insert(v.end(), {x, y, z});
}

void add_vertex(Shape& s, float x, float y, float z, float nx, float ny, float nz) {
  add(s.vertices, x, y, z);
  add(s.normals, nx, ny, nz);
}

// freeglut's indices are 16-bit, and it warns where a shape has more vertices than they reach.
void warn_if_wrapping(const Shape& s, const char* generator) {
  if (s.vertex_count() > 65535)
    warning(std::string(generator) + ": too many slices or stacks requested, indices will wrap");
}

std::uint16_t index(int i) {
  return static_cast<std::uint16_t>(i);
}

// The k-th part of `parts` strips of `per_part` indices.
ShapeDraw strips(int parts, int per_part) {
  ShapeDraw d{GL_TRIANGLE_STRIP, parts, per_part, {}};
  d.indices.reserve(static_cast<std::size_t>(parts) * static_cast<std::size_t>(per_part));
  return d;
}

// The cone's and the cylinder's wire frame: a line along each slice from the first side ring
// to the last, then a loop round each of `loops` side rings.
void add_side_wire(Shape& s, int slices, int stacks, int loops) {
  ShapeDraw lines{GL_LINES, 1, slices * 2, {}};
  for (int i = 0; i < slices; ++i) {
    lines.indices.push_back(index(1 + i + slices));
    lines.indices.push_back(index(1 + i + (stacks + 1) * slices));
  }
  ShapeDraw rings{GL_LINE_LOOP, loops, slices, {}};
  for (int i = 0; i < loops; ++i) {
    for (int j = 0; j < slices; ++j) rings.indices.push_back(index(1 + (i + 1) * slices + j));
  }
  s.draws.push_back(std::move(lines));
  s.draws.push_back(std::move(rings));
}

// A cap's strip: the centre `centre` against the ring from `first`, closed; the centre first
// (`centre_first`) or second in each pair.
void add_cap_strip(ShapeDraw& d, int centre, int first, int slices, bool centre_first) {
  for (int j = 0; j <= slices; ++j) {
    const int ring = first + (j == slices ? 0 : j);
    d.indices.push_back(index(centre_first ? centre : ring));
    d.indices.push_back(index(centre_first ? ring : centre));
  }
}

// The side strips between consecutive rings of `slices` vertices from `first`: ring i's vertex
// then ring i + 1's, closed.
void add_side_strips(ShapeDraw& d, int first, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    const int offset = first + i * slices;
    for (int j = 0; j <= slices; ++j) {
      const int k = j == slices ? 0 : j;
      d.indices.push_back(index(offset + k));
      d.indices.push_back(index(offset + k + slices));
    }
  }
}

}  // namespace

Shape sphere(float radius, int slices, int stacks, Style style) {
  Shape s;
  if (slices < 1 || stacks < 2) return s;
  const CircleTable around = circle_table(-slices, false);
  const CircleTable down = circle_table(stacks, true);
  // The top, then each stack's ring from the top down, then the bottom.
  add_vertex(s, 0.0f, 0.0f, radius, 0.0f, 0.0f, 1.0f);
  for (int i = 1; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      const float x = around.cos[uj] * down.sin[ui];
      const float y = around.sin[uj] * down.sin[ui];
      const float z = down.cos[ui];
      add_vertex(s, x * radius, y * radius, z * radius, x, y, z);
    }
  }
  add_vertex(s, 0.0f, 0.0f, -radius, 0.0f, 0.0f, -1.0f);
  warn_if_wrapping(s, "fghGenerateSphere");
  const int bottom = s.vertex_count() - 1;

  if (style == Style::kWire) {
    // A strip down each slice from the top to the bottom, then a loop round each stack.
    ShapeDraw meridians{GL_LINE_STRIP, slices, stacks + 1, {}};
    for (int i = 0; i < slices; ++i) {
      meridians.indices.push_back(0);
      for (int j = 0; j < stacks - 1; ++j) meridians.indices.push_back(index(1 + i + j * slices));
      meridians.indices.push_back(index(bottom));
    }
    ShapeDraw parallels{GL_LINE_LOOP, stacks - 1, slices, {}};
    for (int i = 0; i < stacks - 1; ++i) {
      for (int j = 0; j < slices; ++j) parallels.indices.push_back(index(1 + i * slices + j));
    }
    s.draws.push_back(std::move(meridians));
    s.draws.push_back(std::move(parallels));
    return s;
  }
  // One strip a stack: the top's ring against the top, each ring below against the one above,
  // the bottom against the last ring.
  ShapeDraw d = strips(stacks, (slices + 1) * 2);
  add_cap_strip(d, 0, 1, slices, false);
  for (int i = 0; i < stacks - 2; ++i) {
    const int offset = 1 + i * slices;
    for (int j = 0; j <= slices; ++j) {
      const int k = j == slices ? 0 : j;
      d.indices.push_back(index(offset + k + slices));
      d.indices.push_back(index(offset + k));
    }
  }
  add_cap_strip(d, bottom, 1 + (stacks - 2) * slices, slices, true);
  s.draws.push_back(std::move(d));
  return s;
}

Shape cone(float base, float height, int slices, int stacks, Style style) {
  Shape s;
  if (slices < 1 || stacks < 1) return s;
  const CircleTable around = circle_table(-slices, false);
  const float z_step = height / static_cast<float>(stacks);
  const float r_step = base / static_cast<float>(stacks);
  // The side's normals: (cos θ · h/L, sin θ · h/L, r/L), L the slant length.
  const double slant = std::sqrt(static_cast<double>(height * height + base * base));
  const auto cos_n = static_cast<float>(height / slant);
  const auto sin_n = static_cast<float>(base / slant);
  // The base's centre and ring (facing −z), then stacks + 1 side rings up to the apex.
  float z = 0.0f, r = base;
  add_vertex(s, 0.0f, 0.0f, z, 0.0f, 0.0f, -1.0f);
  for (int j = 0; j < slices; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    add_vertex(s, around.cos[uj] * r, around.sin[uj] * r, z, 0.0f, 0.0f, -1.0f);
  }
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      add_vertex(s, around.cos[uj] * r, around.sin[uj] * r, z, around.cos[uj] * cos_n,
                 around.sin[uj] * cos_n, sin_n);
    }
    z += z_step;
    r -= r_step;
  }
  warn_if_wrapping(s, "fghGenerateCone");

  if (style == Style::kWire) {
    add_side_wire(s, slices, stacks, stacks);
    return s;
  }
  ShapeDraw d = strips(stacks + 1, (slices + 1) * 2);
  add_cap_strip(d, 0, 1, slices, true);
  add_side_strips(d, 1 + slices, slices, stacks);
  s.draws.push_back(std::move(d));
  return s;
}

Shape cylinder(float radius, float height, int slices, int stacks, Style style) {
  Shape s;
  if (slices < 1 || stacks < 1) return s;
  const CircleTable around = circle_table(-slices, false);
  const float z_step = height / static_cast<float>(stacks);
  // The base's centre and ring (facing −z), stacks + 1 side rings, the top's ring and centre
  // (facing +z). The top ring's z is the last side ring's, stepped past and back.
  float z = 0.0f;
  add_vertex(s, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f);
  for (int j = 0; j < slices; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    add_vertex(s, around.cos[uj] * radius, around.sin[uj] * radius, z, 0.0f, 0.0f, -1.0f);
  }
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      add_vertex(s, around.cos[uj] * radius, around.sin[uj] * radius, z, around.cos[uj],
                 around.sin[uj], 0.0f);
    }
    z += z_step;
  }
  z -= z_step;
  for (int j = 0; j < slices; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    add_vertex(s, around.cos[uj] * radius, around.sin[uj] * radius, z, 0.0f, 0.0f, 1.0f);
  }
  add_vertex(s, 0.0f, 0.0f, height, 0.0f, 0.0f, 1.0f);
  warn_if_wrapping(s, "fghGenerateCylinder");

  if (style == Style::kWire) {
    add_side_wire(s, slices, stacks, stacks + 1);
    return s;
  }
  ShapeDraw d = strips(stacks + 2, (slices + 1) * 2);
  add_cap_strip(d, 0, 1, slices, true);
  add_side_strips(d, 1 + slices, slices, stacks);
  add_cap_strip(d, s.vertex_count() - 1, 1 + (stacks + 2) * slices, slices, false);
  s.draws.push_back(std::move(d));
  return s;
}

Shape torus(float inner_radius, float outer_radius, int sides, int rings, Style style) {
  Shape s;
  if (sides < 2 || rings < 2) return s;
  const CircleTable ring = circle_table(rings, false);   // ψ, round the z axis
  const CircleTable side = circle_table(-sides, false);  // φ, round the tube
  // Ring j's sides in order: vertex j·sides + i.
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      const auto uj = static_cast<std::size_t>(j), ui = static_cast<std::size_t>(i);
      const float reach = outer_radius + side.cos[ui] * inner_radius;
      add_vertex(s, ring.cos[uj] * reach, ring.sin[uj] * reach, side.sin[ui] * inner_radius,
                 ring.cos[uj] * side.cos[ui], ring.sin[uj] * side.cos[ui], side.sin[ui]);
    }
  }
  warn_if_wrapping(s, "fghGenerateTorus");

  if (style == Style::kWire) {
    ShapeDraw round_rings{GL_LINE_LOOP, rings, sides, {}};
    for (int j = 0; j < rings; ++j) {
      for (int i = 0; i < sides; ++i) round_rings.indices.push_back(index(j * sides + i));
    }
    ShapeDraw along_sides{GL_LINE_LOOP, sides, rings, {}};
    for (int i = 0; i < sides; ++i) {
      for (int j = 0; j < rings; ++j) along_sides.indices.push_back(index(j * sides + i));
    }
    s.draws.push_back(std::move(round_rings));
    s.draws.push_back(std::move(along_sides));
    return s;
  }
  // One strip a side, round every ring and back to the first: side i against side i + 1 (the
  // last side against the first).
  ShapeDraw d = strips(sides, (rings + 1) * 2);
  for (int i = 0; i < sides; ++i) {
    const int next = i == sides - 1 ? -i : 1;
    for (int j = 0; j <= rings; ++j) {
      const int offset = (j == rings ? 0 : j) * sides + i;
      d.indices.push_back(index(offset));
      d.indices.push_back(index(offset + next));
    }
  }
  s.draws.push_back(std::move(d));
  return s;
}

}  // namespace facet::glut
