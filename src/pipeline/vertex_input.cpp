// Vertex attribute conversion and checks.
#include "facet/pipeline/vertex_input.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>

#include "facet/core/error.hpp"

namespace facet::pipeline {

namespace detail {

namespace {

template <typename T>
float convert(const std::byte* p, bool normalized) noexcept {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::is_floating_point_v<T>) {
    return v;
  } else {
    if (!normalized) return static_cast<float>(v);
    constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
    return static_cast<float>(std::max(static_cast<double>(v) / kMax, -1.0));
  }
}

}  // namespace

float read_component(const std::byte* p, ComponentType type, bool normalized) noexcept {
  switch (type) {
    case ComponentType::kFloat32:
      return convert<float>(p, normalized);
    case ComponentType::kInt32:
      return convert<std::int32_t>(p, normalized);
    case ComponentType::kUint32:
      return convert<std::uint32_t>(p, normalized);
    case ComponentType::kInt16:
      return convert<std::int16_t>(p, normalized);
    case ComponentType::kUint16:
      return convert<std::uint16_t>(p, normalized);
    case ComponentType::kInt8:
      return convert<std::int8_t>(p, normalized);
    case ComponentType::kUint8:
      return convert<std::uint8_t>(p, normalized);
  }
  return 0;
}

}  // namespace detail

void check_vertex_input(std::span<const VertexAttribute> attributes,
                        std::span<const VertexBuffer* const> buffers, int locations,
                        std::size_t vertex_count, int instances) {
  for (const VertexAttribute& a : attributes) {
    if (a.location < 0 || a.location >= locations) {
      throw_invalid_argument("attribute location", a.location,
                             str_cat("the vertex input has locations 0 to ", locations - 1));
    }
    if (a.components < 1 || a.components > 4)
      throw_invalid_argument("attribute components", a.components, "must be 1 to 4");
    if (a.divisor < 0) throw_invalid_argument("attribute divisor", a.divisor, "must be ≥ 0");
    if (a.buffer < 0 || static_cast<std::size_t>(a.buffer) >= buffers.size() ||
        buffers[static_cast<std::size_t>(a.buffer)] == nullptr) {
      throw_invalid_argument("attribute buffer", a.buffer,
                             str_cat("the draw has ", buffers.size(), " buffers"));
    }
    const std::size_t elements =
        a.divisor > 0 ? static_cast<std::size_t>((std::max(instances, 1) - 1) / a.divisor + 1)
                      : vertex_count;
    if (elements == 0) continue;
    const std::size_t bytes = component_size(a.type) * static_cast<std::size_t>(a.components);
    const std::size_t size = buffers[static_cast<std::size_t>(a.buffer)]->size();
    const std::size_t stride = detail::attribute_stride(a);
    // The last element's end, checked without overflow.
    const bool fits = a.offset <= size && bytes <= size - a.offset &&
                      (elements - 1) <= (size - a.offset - bytes) / stride;
    if (!fits) {
      throw_invalid_argument("attribute at location", a.location,
                             str_cat("reads past its ", size, "-byte buffer for ", elements,
                                     a.divisor > 0 ? " instances" : " vertices"));
    }
  }
}

void widen_indices(std::span<const std::byte> bytes, IndexType type,
                   std::vector<std::uint32_t>& out) {
  const std::size_t size = type == IndexType::kUint8 ? 1 : type == IndexType::kUint16 ? 2 : 4;
  if (bytes.size() % size != 0) {
    throw_invalid_argument("index buffer size", bytes.size(),
                           str_cat("is not a multiple of the ", size, "-byte index"));
  }
  out.resize(bytes.size() / size);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::byte* p = bytes.data() + i * size;
    if (type == IndexType::kUint8) {
      out[i] = static_cast<std::uint8_t>(*p);
    } else if (type == IndexType::kUint16) {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p, 4);
    }
  }
}

}  // namespace facet::pipeline
