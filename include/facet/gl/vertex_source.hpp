// Where a draw's vertices come from, as the vertex shaders take them (fixed_function.cpp): an
// array of FixedVertex (immediate mode, display lists, evaluators), or the client's vertex arrays
// read in place, element by element as the shaders ask for it — each enabled array's components
// converted from its type (normalized integers by GL 1.5 table 2.9), the other attributes the
// current values. Reading in place spares a draw from arrays the copy of every element into a
// FixedVertex of some 140 bytes before shading (100,000 triangles: 40 MB written and read back
// each frame).
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include <GL/gl.h>

#include "facet/gl/fixed_vertex.hpp"
#include "facet/gl/vertex_arrays.hpp"

namespace facet::gl {

// Component k of an element's bytes as float, normalized integers by table 2.9.
float array_component(const unsigned char* p, GLenum type, int k, bool normalize) noexcept;

// Whether elements [first, first + count) of every enabled array lie inside the buffer object
// it reads from (arrays in client memory are the client's to size).
bool arrays_hold(const ClientArrays& arrays, std::size_t first, std::size_t count) noexcept;

class VertexSource {
 public:
  using Value = FixedVertex;

  explicit VertexSource(std::span<const FixedVertex> vertices) noexcept
      : vertices_(vertices.data()), count_(vertices.size()) {}
  // Elements [first, first + count) of the enabled arrays, vertex i being element first + i,
  // with `current` for the attributes whose arrays are disabled. The arrays must hold the
  // elements (arrays_hold) and stay unchanged while the source is read.
  VertexSource(const ClientArrays& arrays, std::size_t first, std::size_t count,
               const FixedVertex& current) noexcept;

  std::size_t size() const noexcept { return count_; }

  // Vertex i (the instance is unused: GL 1.5 has no instanced arrays).
  FixedVertex operator()(std::size_t i, int = 0) const noexcept {
    if (vertices_ != nullptr) return vertices_[i];
    FixedVertex v = current_;
    if (position_.data != nullptr) {
      float p[4] = {0, 0, 0, 1};
      read(position_, i, false, p);
      v.position = {p[0], p[1], p[2], p[3]};
    }
    if (color_.data != nullptr) {
      float c[4] = {0, 0, 0, 1};
      read(color_, i, true, c);
      v.color = {c[0], c[1], c[2], c[3]};
    }
    if (normal_.data != nullptr) read(normal_, i, true, &v.normal[0]);
    if (secondary_color_.data != nullptr) {
      read(secondary_color_, i, true, &v.secondary_color[0]);
      v.secondary_color.a = 1;
    }
    if (fog_coord_.data != nullptr) read(fog_coord_, i, false, &v.fog_coord);
    if (edge_flag_.data != nullptr) v.edge_flag = *element(edge_flag_, i) != 0;
    for (int u = 0; u < tex_units_; ++u) {
      const Array& t = tex_coords_[static_cast<std::size_t>(u)];
      if (t.data == nullptr) continue;
      float st[4] = {0, 0, 0, 1};
      read(t, i, false, st);
      v.tex_coords[static_cast<std::size_t>(u)] = {st[0], st[1], st[2], st[3]};
    }
    return v;
  }

  // The vertices' edge flags as bytes into `out` (resized to size()), where some flag is off;
  // false (and `out` untouched) where every one is set.
  bool edge_flags(std::vector<std::uint8_t>& out) const;

 private:
  // One enabled array: element `first`'s address, the bytes between elements, the type and
  // how many components (data null: disabled).
  struct Array {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    GLenum type = GL_FLOAT;
    int size = 0;
  };
  static Array array_of(const ArrayPointer& a, std::size_t first) noexcept;

  static const unsigned char* element(const Array& a, std::size_t i) noexcept {
    return a.data + i * a.stride;
  }
  // The array's components of vertex i into out[0, size): floats and normalized unsigned bytes
  // (the common colours) inline, other types through array_component.
  static void read(const Array& a, std::size_t i, bool normalize, float* out) noexcept {
    const unsigned char* p = element(a, i);
    if (a.type == GL_FLOAT) {
      for (int k = 0; k < a.size; ++k) std::memcpy(out + k, p + 4 * k, 4);
    } else if (a.type == GL_UNSIGNED_BYTE && normalize) {
      for (int k = 0; k < a.size; ++k) out[k] = p[k] / 255.0f;
    } else {
      for (int k = 0; k < a.size; ++k) out[k] = array_component(p, a.type, k, normalize);
    }
  }

  const FixedVertex* vertices_ = nullptr;  // set: the vertices themselves
  std::size_t count_ = 0;
  FixedVertex current_;
  Array position_, color_, normal_, secondary_color_, fog_coord_, edge_flag_;
  std::array<Array, kMaxTextureUnits> tex_coords_{};
  int tex_units_ = 0;  // the units up to the last with an enabled array
};

}  // namespace facet::gl
