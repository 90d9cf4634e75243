// Vertex sources (vertex_source.hpp): the client arrays read in place, the bounds they are read
// within, and the conversion of their components.
#include "facet/gl/vertex_source.hpp"

#include <algorithm>
#include <cstdint>

namespace facet::gl {

float array_component(const unsigned char* p, GLenum type, int k, bool normalize) noexcept {
  auto get = [&](auto v) {
    std::memcpy(&v, p + k * static_cast<int>(sizeof v), sizeof v);
    return v;
  };
  switch (type) {
    case GL_BYTE: {
      const auto v = get(GLbyte{});
      return normalize ? (2.0f * v + 1.0f) / 255.0f : v;
    }
    case GL_UNSIGNED_BYTE: {
      const auto v = get(GLubyte{});
      return normalize ? v / 255.0f : v;
    }
    case GL_SHORT: {
      const auto v = get(GLshort{});
      return normalize ? (2.0f * v + 1.0f) / 65535.0f : v;
    }
    case GL_UNSIGNED_SHORT: {
      const auto v = get(GLushort{});
      return normalize ? v / 65535.0f : v;
    }
    case GL_INT: {
      const auto v = get(GLint{});
      return normalize ? static_cast<float>((2.0 * v + 1.0) / 4294967295.0) : static_cast<float>(v);
    }
    case GL_UNSIGNED_INT: {
      const auto v = get(GLuint{});
      return normalize ? static_cast<float>(v / 4294967295.0) : static_cast<float>(v);
    }
    case GL_DOUBLE:
      return static_cast<float>(get(GLdouble{}));
    default:
      return get(GLfloat{});
  }
}

namespace {

// The arrays a draw reads, enabled or not.
template <typename F>
void for_each_array(const ClientArrays& arrays, F&& f) {
  for (const ArrayPointer* a : {&arrays.vertex, &arrays.normal, &arrays.color,
                                &arrays.secondary_color, &arrays.fog_coord, &arrays.edge_flag})
    f(*a);
  for (const ArrayPointer& t : arrays.tex_coords) f(t);
}

}  // namespace

bool arrays_hold(const ClientArrays& arrays, std::size_t first, std::size_t count) noexcept {
  if (count == 0) return true;
  bool inside = true;
  for_each_array(arrays, [&](const ArrayPointer& a) {
    if (!a.enabled || a.buffer == nullptr) return;
    // The last element's bytes, from the pointer's offset into the buffer (the product stays
    // below 2⁶⁴: at most 2³² elements of a stride below 2³¹).
    const std::size_t size = a.buffer->data.size();
    const auto start = reinterpret_cast<std::uintptr_t>(a.pointer);
    const std::size_t offset = (first + count - 1) * a.step();
    const std::size_t bytes =
        static_cast<std::size_t>(a.size) * static_cast<std::size_t>(type_bytes(a.type));
    if (start > size || offset > size - start || bytes > size - start - offset) inside = false;
  });
  return inside;
}

VertexSource::Array VertexSource::array_of(const ArrayPointer& a, std::size_t first) noexcept {
  if (!a.enabled) return {};
  const unsigned char* base = a.buffer != nullptr
                                  ? reinterpret_cast<const unsigned char*>(a.buffer->data.data()) +
                                        reinterpret_cast<std::uintptr_t>(a.pointer)
                                  : static_cast<const unsigned char*>(a.pointer);
  if (base == nullptr) return {};
  return {base + first * a.step(), a.step(), a.type, a.size};
}

VertexSource::VertexSource(const ClientArrays& arrays, std::size_t first, std::size_t count,
                           const FixedVertex& current) noexcept
    : count_(count),
      current_(current),
      position_(array_of(arrays.vertex, first)),
      color_(array_of(arrays.color, first)),
      normal_(array_of(arrays.normal, first)),
      secondary_color_(array_of(arrays.secondary_color, first)),
      fog_coord_(array_of(arrays.fog_coord, first)),
      edge_flag_(array_of(arrays.edge_flag, first)) {
  for (std::size_t u = 0; u < arrays.tex_coords.size(); ++u) {
    tex_coords_[u] = array_of(arrays.tex_coords[u], first);
    if (tex_coords_[u].data != nullptr) tex_units_ = static_cast<int>(u) + 1;
  }
}

VertexSource::VertexSource(const ImmediateVertices& vertices, const FixedVertex& current) noexcept
    : count_(vertices.size()),
      current_(current),
      position_(floats_of(vertices.positions(), 4)),
      color_(floats_of(vertices.colors(), 4)),
      normal_(floats_of(vertices.normals(), 3)),
      secondary_color_(floats_of(vertices.secondary_colors(), 4)),
      fog_coord_(floats_of(vertices.fog_coords(), 1)) {
  if (!vertices.edge_flags().empty())
    edge_flag_ = {vertices.edge_flags().data(), 1, GL_UNSIGNED_BYTE, 1};
  if (!vertices.materials().empty()) materials_ = vertices.materials().data();
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    tex_coords_[static_cast<std::size_t>(u)] = floats_of(vertices.tex_coords(u), 4);
    if (!vertices.tex_coords(u).empty()) tex_units_ = u + 1;
  }
}

bool VertexSource::edge_flags(std::vector<std::uint8_t>& out) const {
  const auto flag = [&](std::size_t i) -> std::uint8_t {
    if (vertices_ != nullptr) return vertices_[i].edge_flag;
    if (edge_flag_.data != nullptr) return *element(edge_flag_, i) != 0;
    return current_.edge_flag;
  };
  bool any_off = false;
  for (std::size_t i = 0; i < count_ && !any_off; ++i) any_off = flag(i) == 0;
  if (!any_off) return false;
  out.resize(count_);
  for (std::size_t i = 0; i < count_; ++i) out[i] = flag(i);
  return true;
}

}  // namespace facet::gl
