// Where a draw's vertices come from, as the vertex shaders take them (fixed_function.cpp): an
// array of FixedVertex (display lists' array draws), glBegin/glEnd's compact arrays
// (ImmediateVertices), or the client's vertex arrays read in place, element by element as the
// shaders ask for it — each enabled array's components converted from its type (normalized
// integers by GL 1.5 table 2.9), the other attributes the current values. Reading in place spares a
// draw from arrays the copy of every element into a FixedVertex of some 140 bytes before shading
// (100,000 triangles: 40 MB written and read back each frame).
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/gl/fixed_vertex.hpp"
#include "facet/gl/immediate_vertices.hpp"
#include "facet/gl/vertex_arrays.hpp"

namespace facet::gl {

// Component k of an element's bytes as float, normalized integers by table 2.9.
float array_component(const unsigned char* p, GLenum type, int k, bool normalize) noexcept;

// Whether elements [first, first + count) of every enabled array lie inside the buffer object
// it reads from (arrays in client memory are the client's to size).
bool arrays_hold(const ClientArrays& arrays, std::size_t first, std::size_t count) noexcept;
// Whether the instanced generic arrays (a divisor d) that are enabled and in buffers hold the
// elements `instances` instances read: ⌈instances / d⌉.
bool instanced_arrays_hold(const ClientArrays& arrays, std::size_t instances) noexcept;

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
  // An immediate-mode primitive's vertices, with `current` for the attributes that do not vary.
  // The arrays must stay unchanged while the source is read.
  VertexSource(const ImmediateVertices& vertices, const FixedVertex& current) noexcept;

  std::size_t size() const noexcept { return count_; }
  // The array element vertex 0 is (its gl_VertexID less the index): `first` of the arrays' form.
  std::size_t first() const noexcept { return first_; }
  // Whether each vertex has a position of its own (glVertex's, or the vertex array's): what
  // generic attribute 0, which aliases it, reads without an array of its own.
  bool has_positions() const noexcept { return vertices_ != nullptr || position_.data != nullptr; }

  // Vertex i (the instance is unused: GL 1.5 has no instanced arrays). (Built member by
  // member, each attribute a vector put together in registers: a copy of the current vertex
  // overwritten in place was a call to memcpy and a stalled reload of every attribute written
  // a component at a time.)
  FixedVertex operator()(std::size_t i, int = 0) const noexcept {
    FixedVertex v;
    if (vertices_ != nullptr) {
      // (Member by member, so that a shader's unused members are not copied at all.)
      const FixedVertex& s = vertices_[i];
      v.position = s.position;
      v.color = s.color;
      v.secondary_color = s.secondary_color;
      v.normal = s.normal;
      v.fog_coord = s.fog_coord;
      v.tex_coords = s.tex_coords;
      v.edge_flag = s.edge_flag;
      v.material = s.material;
      return v;
    }
    v.position =
        position_.data != nullptr ? read(position_, i, false, {0, 0, 0, 1}) : current_.position;
    v.color = color_.data != nullptr ? read(color_, i, true, {0, 0, 0, 1}) : current_.color;
    v.secondary_color = secondary_color_.data != nullptr
                            ? read(secondary_color_, i, true, {0, 0, 0, 1})
                            : current_.secondary_color;
    v.normal =
        normal_.data != nullptr ? glm::vec3(read(normal_, i, true, {0, 0, 1, 0})) : current_.normal;
    v.fog_coord = fog_coord_.data != nullptr ? read(fog_coord_, i, false, {0, 0, 0, 1}).x
                                             : current_.fog_coord;
    v.tex_coords = current_.tex_coords;
    for (int u = 0; u < tex_units_; ++u) {
      const Array& t = tex_coords_[static_cast<std::size_t>(u)];
      if (t.data != nullptr)
        v.tex_coords[static_cast<std::size_t>(u)] = read(t, i, false, {0, 0, 0, 1});
    }
    v.edge_flag = edge_flag_.data != nullptr ? *element(edge_flag_, i) != 0 : current_.edge_flag;
    v.material = materials_ != nullptr ? materials_[i] : current_.material;
    return v;
  }

  // Generic attribute `location` of vertex i (a GLSL program's, glVertexAttribPointer's) as
  // four 32-bit words: floats, or integers from an integer array (glVertexAttribIPointer), the
  // missing components (0, 0, 1); false where its array is disabled. An instanced array
  // (divisor d) gives element instance / d instead.
  bool generic(std::size_t i, int instance, int location, std::uint32_t* out) const noexcept;
  // Whether generic attribute `location` has an array.
  bool has_generic(int location) const noexcept {
    return generic_[static_cast<std::size_t>(location)].array.data != nullptr;
  }
  // The same for vertices i + l, l in [0, count): component k of vertex i + l, for k below
  // `components`, at out[k · row + l]. (A float array's components copied in one loop, the
  // common case of a shader's attributes.)
  bool generic(std::size_t i, int count, int instance, int location, int components,
               std::uint32_t* out, std::size_t row) const noexcept;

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
  // An immediate-mode attribute's values of `size` floats each (none where it does not vary).
  template <typename T>
  static Array floats_of(const std::vector<T>& values, int size) noexcept {
    if (values.empty()) return {};
    return {reinterpret_cast<const unsigned char*>(values.data()), sizeof(T), GL_FLOAT, size};
  }

  static const unsigned char* element(const Array& a, std::size_t i) noexcept {
    return a.data + i * a.stride;
  }
  // The array's components of vertex i, the missing ones from `fill`: floats and normalized
  // unsigned bytes (the common colours) inline, other types through array_component.
  static glm::vec4 read(const Array& a, std::size_t i, bool normalize, glm::vec4 fill) noexcept {
    const unsigned char* p = element(a, i);
    if (a.type == GL_FLOAT) {
      const auto f = [p](int k) {
        float x;
        std::memcpy(&x, p + 4 * k, 4);
        return x;
      };
      switch (a.size) {
        case 1:
          return {f(0), fill.y, fill.z, fill.w};
        case 2:
          return {f(0), f(1), fill.z, fill.w};
        case 3:
          return {f(0), f(1), f(2), fill.w};
        default:
          return {f(0), f(1), f(2), f(3)};
      }
    }
    if (a.type == GL_UNSIGNED_BYTE && normalize) {
      const auto f = [p](int k) { return static_cast<float>(p[k]) / 255.0f; };
      if (a.size == 3) return {f(0), f(1), f(2), fill.w};
      if (a.size == 4) return {f(0), f(1), f(2), f(3)};
    }
    for (int k = 0; k < a.size; ++k) fill[k] = array_component(p, a.type, k, normalize);
    return fill;
  }

  const FixedVertex* vertices_ = nullptr;  // set: the vertices themselves
  std::size_t count_ = 0;
  std::size_t first_ = 0;
  FixedVertex current_;
  Array position_, color_, normal_, secondary_color_, fog_coord_, edge_flag_;
  const std::uint16_t* materials_ = nullptr;  // each vertex's material, where they differ
  std::array<Array, kMaxTextureUnits> tex_coords_{};
  int tex_units_ = 0;  // the units up to the last with an enabled array
  struct GenericArray {
    Array array;  // from element 0 (not `first`): instanced arrays ignore it
    std::size_t first = 0;
    bool normalized = false, integer = false;
    GLuint divisor = 0;
  };
  std::array<GenericArray, kMaxVertexAttribs> generic_{};
};

}  // namespace facet::gl
