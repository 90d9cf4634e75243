// Vertex sources (vertex_source.hpp): the client arrays read in place, the bounds they are read
// within, and the conversion of their components.
#include "facet/gl/vertex_source.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace facet::gl {

namespace {

// A component of type T as float, normalized integers by GL 1.5 table 2.9.
template <typename T>
float component_value(T v, bool normalize) noexcept {
  if constexpr (std::is_same_v<T, GLbyte>)
    return normalize ? (2.0f * v + 1.0f) / 255.0f : v;
  else if constexpr (std::is_same_v<T, GLubyte>)
    return normalize ? v / 255.0f : v;
  else if constexpr (std::is_same_v<T, GLshort>)
    return normalize ? (2.0f * v + 1.0f) / 65535.0f : v;
  else if constexpr (std::is_same_v<T, GLushort>)
    return normalize ? v / 65535.0f : v;
  else if constexpr (std::is_same_v<T, GLint>)
    return normalize ? static_cast<float>((2.0 * v + 1.0) / 4294967295.0) : static_cast<float>(v);
  else if constexpr (std::is_same_v<T, GLuint>)
    return normalize ? static_cast<float>(v / 4294967295.0) : static_cast<float>(v);
  else
    return static_cast<float>(v);  // GLfloat, GLdouble
}

template <typename T>
T component(const unsigned char* p, int k) noexcept {
  T v;
  std::memcpy(&v, p + k * static_cast<int>(sizeof v), sizeof v);
  return v;
}

// Calls f(T{}) for the C type of GL type `type` (float for any other).
template <typename F>
decltype(auto) with_type(GLenum type, F&& f) {
  switch (type) {
    case GL_BYTE:
      return f(GLbyte{});
    case GL_UNSIGNED_BYTE:
      return f(GLubyte{});
    case GL_SHORT:
      return f(GLshort{});
    case GL_UNSIGNED_SHORT:
      return f(GLushort{});
    case GL_INT:
      return f(GLint{});
    case GL_UNSIGNED_INT:
      return f(GLuint{});
    case GL_DOUBLE:
      return f(GLdouble{});
    default:
      return f(GLfloat{});
  }
}

}  // namespace

float array_component(const unsigned char* p, GLenum type, int k, bool normalize) noexcept {
  return with_type(
      type, [&](auto t) { return component_value(component<decltype(t)>(p, k), normalize); });
}

namespace {

// The arrays a draw reads, enabled or not.
template <typename F>
void for_each_array(const ClientArrays& arrays, F&& f) {
  for (const ArrayPointer* a : {&arrays.vertex, &arrays.normal, &arrays.color,
                                &arrays.secondary_color, &arrays.fog_coord, &arrays.edge_flag})
    f(*a);
  for (const ArrayPointer& t : arrays.tex_coords) f(t);
  // (Instanced generic arrays are read by instance, not by vertex: instanced_arrays_hold.)
  for (const ArrayPointer& g : arrays.generic)
    if (g.divisor == 0) f(g);
}

}  // namespace

namespace {

// Whether an enabled array in a buffer holds elements [first, first + count) (arrays in client
// memory are the program's to size).
bool array_holds(const ArrayPointer& a, std::size_t first, std::size_t count) noexcept {
  if (!a.enabled || a.buffer == nullptr || count == 0) return true;
  // The last element's bytes, from the pointer's offset into the buffer (the product stays
  // below 2⁶⁴: at most 2³² elements of a stride below 2³¹).
  const std::size_t size = a.buffer->data.size();
  const auto start = reinterpret_cast<std::uintptr_t>(a.pointer);
  const std::size_t offset = (first + count - 1) * a.step();
  const std::size_t bytes =
      static_cast<std::size_t>(a.size) * static_cast<std::size_t>(type_bytes(a.type));
  return !(start > size || offset > size - start || bytes > size - start - offset);
}

}  // namespace

bool arrays_hold(const ClientArrays& arrays, std::size_t first, std::size_t count) noexcept {
  bool inside = true;
  for_each_array(arrays,
                 [&](const ArrayPointer& a) { inside = inside && array_holds(a, first, count); });
  return inside;
}

bool instanced_arrays_hold(const ClientArrays& arrays, std::size_t instances) noexcept {
  if (instances == 0) return true;
  for (const ArrayPointer& g : arrays.generic)
    if (g.divisor != 0 && !array_holds(g, 0, (instances + g.divisor - 1) / g.divisor)) return false;
  return true;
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
      first_(first),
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
  for (std::size_t k = 0; k < arrays.generic.size(); ++k) {
    const ArrayPointer& a = arrays.generic[k];
    generic_[k] = {array_of(a, 0), first, a.normalized, a.integer, a.divisor};
  }
}

bool VertexSource::generic(std::size_t i, int instance, int location,
                           std::uint32_t* out) const noexcept {
  const GenericArray& g = generic_[static_cast<std::size_t>(location)];
  if (g.array.data == nullptr) return false;
  const std::size_t element =
      g.divisor != 0 ? static_cast<std::size_t>(instance) / g.divisor : g.first + i;
  const unsigned char* p = VertexSource::element(g.array, element);
  out[0] = out[1] = out[2] = 0;
  out[3] = g.integer ? 1u : 0x3f800000u;
  if (!g.integer && g.array.type == GL_FLOAT) {  // the common case: the floats as they are
    std::memcpy(out, p, sizeof(float) * static_cast<std::size_t>(g.array.size));
    return true;
  }
  for (int k = 0; k < g.array.size; ++k) {
    if (g.integer) {
      std::int64_t v = 0;
      switch (g.array.type) {
        case GL_BYTE:
          v = static_cast<GLbyte>(p[k]);
          break;
        case GL_UNSIGNED_BYTE:
          v = p[k];
          break;
        case GL_SHORT: {
          GLshort x;
          std::memcpy(&x, p + 2 * k, 2);
          v = x;
          break;
        }
        case GL_UNSIGNED_SHORT: {
          GLushort x;
          std::memcpy(&x, p + 2 * k, 2);
          v = x;
          break;
        }
        default: {
          std::uint32_t x;
          std::memcpy(&x, p + 4 * k, 4);
          out[k] = x;
          continue;
        }
      }
      out[k] = static_cast<std::uint32_t>(v);
    } else {
      out[k] = std::bit_cast<std::uint32_t>(array_component(p, g.array.type, k, g.normalized));
    }
  }
  return true;
}

bool VertexSource::generic(std::size_t i, int count, int instance, int location, int components,
                           std::uint32_t* out, std::size_t row) const noexcept {
  const GenericArray& g = generic_[static_cast<std::size_t>(location)];
  if (g.array.data == nullptr) return false;
  const auto at = [&](int k, int l) -> std::uint32_t& {
    return out[static_cast<std::size_t>(k) * row + static_cast<std::size_t>(l)];
  };
  if (g.integer || g.divisor != 0) {
    for (int l = 0; l < count; ++l) {
      std::uint32_t words[4];
      generic(i + static_cast<std::size_t>(l), instance, location, words);
      for (int k = 0; k < components; ++k) at(k, l) = words[k];
    }
    return true;
  }
  const int size = std::min(g.array.size, components);
  for (int k = size; k < components; ++k)
    for (int l = 0; l < count; ++l) at(k, l) = k == 3 ? 0x3f800000u : 0u;
  // (The type's conversion chosen once for all the lanes.)
  with_type(g.array.type, [&](auto t) {
    using T = decltype(t);
    const unsigned char* p = element(g.array, g.first + i);
    for (int l = 0; l < count; ++l, p += g.array.stride)
      for (int k = 0; k < size; ++k)
        at(k, l) = std::bit_cast<std::uint32_t>(component_value(component<T>(p, k), g.normalized));
  });
  return true;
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
