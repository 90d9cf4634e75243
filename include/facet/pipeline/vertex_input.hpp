// Vertex input from untyped buffers, as glVertexAttribPointer describes it: each attribute
// reads `components` values of a component type from a buffer at offset + i · stride (i the
// vertex index, or the instance index / divisor for per-instance attributes), converts them to
// float — normalized integers to [0, 1] or [−1, 1] (c / (2ᵇ − 1) unsigned, max(c / (2ᵇ⁻¹ − 1), −1)
// signed), other integers by value — and fills the missing components from (0, 0, 0, 1). The
// vertex shader receives the attributes as a VertexInput<K>, attribute `location` in element
// `location`.
//
// Index buffers hold 8-, 16- or 32-bit indices.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

namespace facet::pipeline {

enum class ComponentType : std::uint8_t {
  kFloat32,
  kInt32,
  kUint32,
  kInt16,
  kUint16,
  kInt8,
  kUint8
};

constexpr std::size_t component_size(ComponentType type) noexcept {
  switch (type) {
    case ComponentType::kFloat32:
    case ComponentType::kInt32:
    case ComponentType::kUint32:
      return 4;
    case ComponentType::kInt16:
    case ComponentType::kUint16:
      return 2;
    case ComponentType::kInt8:
    case ComponentType::kUint8:
      return 1;
  }
  return 4;
}

struct VertexAttribute {
  int location = 0;
  int buffer = 0;  // which of the draw's buffers
  ComponentType type = ComponentType::kFloat32;
  int components = 4;  // 1 to 4
  bool normalized = false;
  std::size_t offset = 0;  // bytes to the first vertex's value
  std::size_t stride = 0;  // bytes between vertices; 0: tightly packed
  int divisor = 0;         // 0: per vertex; d > 0: advances every d instances
};

template <int K>
using VertexInput = std::array<glm::vec4, K>;

// Bytes of vertex data.
class VertexBuffer {
 public:
  VertexBuffer() = default;
  template <typename T>
  explicit VertexBuffer(std::span<const T> values)
      : bytes_(reinterpret_cast<const std::byte*>(values.data()),
               reinterpret_cast<const std::byte*>(values.data()) + values.size_bytes()) {}
  template <typename T>
  explicit VertexBuffer(const std::vector<T>& values) : VertexBuffer(std::span<const T>(values)) {}

  std::span<const std::byte> bytes() const noexcept { return bytes_; }
  std::size_t size() const noexcept { return bytes_.size(); }

 private:
  std::vector<std::byte> bytes_;
};

enum class IndexType : std::uint8_t { kUint8, kUint16, kUint32 };

// The attributes of one vertex (no bounds checks: check_vertex_input comes first).
template <int K>
VertexInput<K> fetch_vertex(std::span<const VertexAttribute> attributes,
                            std::span<const VertexBuffer* const> buffers, std::size_t vertex,
                            int instance) noexcept;

// Throws kInvalidArgument when an attribute is malformed (location outside [0, K), a component
// count outside 1–4, a missing buffer) or would read past its buffer for vertices below
// `vertex_count` or instances below `instances`.
void check_vertex_input(std::span<const VertexAttribute> attributes,
                        std::span<const VertexBuffer* const> buffers, int locations,
                        std::size_t vertex_count, int instances);

// Indices widened to 32 bits; throws kInvalidArgument when the byte count is not a multiple of
// the index size.
void widen_indices(std::span<const std::byte> bytes, IndexType type,
                   std::vector<std::uint32_t>& out);

namespace detail {

float read_component(const std::byte* p, ComponentType type, bool normalized) noexcept;

inline std::size_t attribute_stride(const VertexAttribute& a) noexcept {
  return a.stride != 0 ? a.stride : component_size(a.type) * static_cast<std::size_t>(a.components);
}

}  // namespace detail

template <int K>
VertexInput<K> fetch_vertex(std::span<const VertexAttribute> attributes,
                            std::span<const VertexBuffer* const> buffers, std::size_t vertex,
                            int instance) noexcept {
  VertexInput<K> in;
  in.fill(glm::vec4(0, 0, 0, 1));
  for (const VertexAttribute& a : attributes) {
    const std::size_t element =
        a.divisor > 0 ? static_cast<std::size_t>(instance / a.divisor) : vertex;
    const std::byte* p = buffers[static_cast<std::size_t>(a.buffer)]->bytes().data() + a.offset +
                         element * detail::attribute_stride(a);
    glm::vec4& v = in[static_cast<std::size_t>(a.location)];
    const std::size_t size = component_size(a.type);
    for (int c = 0; c < a.components; ++c)
      v[c] = detail::read_component(p + static_cast<std::size_t>(c) * size, a.type, a.normalized);
  }
  return in;
}

}  // namespace facet::pipeline
