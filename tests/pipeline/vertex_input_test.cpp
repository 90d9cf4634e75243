// Vertex input from buffers: attribute conversion (normalized and plain integers, floats,
// missing components), interleaved and per-instance attributes, 8/16/32-bit index buffers — the
// same image as typed vertices — and the checks that keep a draw from reading past a buffer.
#include "facet/pipeline/vertex_input.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/pipeline_draw.hpp"

namespace facet::pipeline {
namespace {

template <typename T>
float read_one(T value, ComponentType type, bool normalized) {
  std::byte bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  return detail::read_component(bytes, type, normalized);
}

TEST(VertexInput, ConvertsComponentsAsGlDoes) {
  EXPECT_EQ(read_one<std::uint8_t>(255, ComponentType::kUint8, true), 1.0f);
  EXPECT_EQ(read_one<std::uint8_t>(51, ComponentType::kUint8, true), 0.2f);
  EXPECT_EQ(read_one<std::uint8_t>(200, ComponentType::kUint8, false), 200.0f);
  EXPECT_EQ(read_one<std::int8_t>(127, ComponentType::kInt8, true), 1.0f);
  EXPECT_EQ(read_one<std::int8_t>(-127, ComponentType::kInt8, true), -1.0f);
  EXPECT_EQ(read_one<std::int8_t>(-128, ComponentType::kInt8, true), -1.0f);  // clamped
  EXPECT_EQ(read_one<std::uint16_t>(65535, ComponentType::kUint16, true), 1.0f);
  EXPECT_EQ(read_one<std::int16_t>(-16384, ComponentType::kInt16, false), -16384.0f);
  EXPECT_EQ(read_one<std::int32_t>(-5, ComponentType::kInt32, false), -5.0f);
  EXPECT_EQ(read_one<std::uint32_t>(7, ComponentType::kUint32, false), 7.0f);
  EXPECT_EQ(read_one<float>(-2.5f, ComponentType::kFloat32, false), -2.5f);
}

TEST(VertexInput, FetchesInterleavedAndPerInstanceAttributes) {
  struct Packed {
    float x, y;
    std::uint8_t rgba[4];
  };
  const std::vector<Packed> vertices = {{1, 2, {255, 0, 51, 255}}, {3, 4, {0, 255, 0, 0}}};
  const std::vector<float> offsets = {10, 20, 30};
  const VertexBuffer a(vertices), b(offsets);
  const VertexBuffer* buffers[] = {&a, &b};
  const VertexAttribute attributes[] = {
      {.location = 0, .components = 2, .offset = 0, .stride = sizeof(Packed)},
      {.location = 1,
       .type = ComponentType::kUint8,
       .normalized = true,
       .offset = offsetof(Packed, rgba),
       .stride = sizeof(Packed)},
      {.location = 2, .buffer = 1, .components = 1, .divisor = 2},
  };
  check_vertex_input(attributes, buffers, 3, 2, 6);
  const VertexInput<3> v = fetch_vertex<3>(attributes, buffers, 1, 5);
  EXPECT_EQ(v[0], glm::vec4(3, 4, 0, 1));  // missing components from (0, 0, 0, 1)
  EXPECT_EQ(v[1], glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(v[2], glm::vec4(30, 0, 0, 1));  // instance 5 / divisor 2 = element 2
  EXPECT_EQ(fetch_vertex<3>(attributes, buffers, 0, 0)[1], glm::vec4(1, 0, 0.2f, 1));
}

TEST(VertexInput, ChecksBeforeReading) {
  const std::vector<float> data(12);  // 48 bytes
  const VertexBuffer buffer(data);
  const VertexBuffer* buffers[] = {&buffer};
  auto check = [&](VertexAttribute a, std::size_t vertices, int instances = 1) {
    const VertexAttribute list[] = {a};
    check_vertex_input(list, buffers, 2, vertices, instances);
  };
  EXPECT_NO_THROW(check({.components = 4}, 3));
  EXPECT_THROW(check({.components = 4}, 4), Error);  // 64 bytes
  EXPECT_NO_THROW(check({.components = 1, .offset = 44}, 1));
  EXPECT_THROW(check({.components = 2, .offset = 44}, 1), Error);
  EXPECT_NO_THROW(check({.components = 3, .stride = 16}, 3));  // the last vertex ends at 44
  EXPECT_THROW(check({.components = 3, .offset = 8, .stride = 16}, 3), Error);
  EXPECT_THROW(check({.location = 2}, 1), Error);
  EXPECT_THROW(check({.components = 5}, 1), Error);
  EXPECT_THROW(check({.buffer = 1}, 1), Error);
  EXPECT_THROW(check({.offset = 1u << 31}, 1), Error);
  EXPECT_NO_THROW(check({.components = 4, .divisor = 1}, 100, 3));
  EXPECT_THROW(check({.components = 4, .divisor = 1}, 100, 4), Error);
  std::vector<std::uint32_t> out;
  const std::byte three[3] = {};
  EXPECT_THROW(widen_indices(three, IndexType::kUint16, out), Error);
  EXPECT_NO_THROW(widen_indices(three, IndexType::kUint8, out));
  EXPECT_EQ(out.size(), 3u);
}

TEST(VertexInput, DrawsTheSameAsTypedVertices) {
  // A fan of coloured triangles, instanced twice with a per-instance offset.
  struct Packed {
    float x, y;
    std::uint8_t rgba[4];
  };
  std::vector<Packed> packed;
  std::vector<testing::ColoredVertex> typed;
  for (int i = 0; i < 7; ++i) {
    const float a = 0.9f * static_cast<float>(i);
    const Packed p{
        12 + 10 * std::cos(a),
        14 + 10 * std::sin(a),
        {static_cast<std::uint8_t>(40 * i), 200, static_cast<std::uint8_t>(255 - 30 * i), 255}};
    packed.push_back(p);
  }
  const std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3, 0, 3, 4, 4, 5, 6};
  const std::vector<float> offsets = {0, 0, 30, 20};
  for (int instance = 0; instance < 2; ++instance) {
    for (std::uint16_t i : indices) {
      const Packed& p = packed[i];
      typed.push_back(
          {testing::pixel(p.x + offsets[2 * instance], p.y + offsets[2 * instance + 1], 64, 48),
           glm::vec4(p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]) / 255.0f});
    }
  }
  Renderer r(2);
  Framebuffer expected(64, 48), actual(64, 48);
  expected.clear_color({0, 0, 0, 1});
  actual.clear_color({0, 0, 0, 1});
  testing::draw(r, expected, typed);

  const VertexBuffer vb(packed), ib(indices), instance_offsets(offsets);
  const VertexBuffer* buffers[] = {&vb, &instance_offsets};
  const VertexAttribute attributes[] = {
      {.location = 0, .components = 2, .stride = sizeof(Packed)},
      {.location = 1,
       .type = ComponentType::kUint8,
       .normalized = true,
       .offset = offsetof(Packed, rgba),
       .stride = sizeof(Packed)},
      {.location = 2, .buffer = 1, .components = 2, .divisor = 1},
  };
  BufferDrawCall call;
  call.buffers = buffers;
  call.attributes = attributes;
  call.vertex_count = packed.size();
  call.indices = ib.bytes();
  call.index_type = IndexType::kUint16;
  call.instances = 2;
  auto vs = [](const VertexInput<3>& in) {
    ShadedVertex<4> out;
    const glm::vec2 p = glm::vec2(in[0]) + glm::vec2(in[2]);
    out.position = testing::pixel(p.x, p.y, 64, 48);
    out.varyings = {in[1].r, in[1].g, in[1].b, in[1].a};
    return out;
  };
  r.draw<3>(actual, call, vs, &testing::vertex_color);
  EXPECT_EQ(actual.color().pixels().size(), expected.color().pixels().size());
  int differing = 0, lit = 0;
  for (std::size_t i = 0; i < actual.color().pixels().size(); ++i) {
    differing += !(actual.color().pixels()[i] == expected.color().pixels()[i]);
    lit += !(actual.color().pixels()[i] == Rgba8{0, 0, 0, 255});
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(lit, 300);
  // An index past the vertices, or an attribute past its buffer, throws before drawing.
  const std::vector<std::uint8_t> bad = {0, 1, 9};
  const VertexBuffer bad_indices(bad);
  call.indices = bad_indices.bytes();
  call.index_type = IndexType::kUint8;
  EXPECT_THROW(r.draw<3>(actual, call, vs, &testing::vertex_color), Error);
  call.indices = ib.bytes();
  call.index_type = IndexType::kUint16;
  call.instances = 3;  // the offsets hold two instances
  EXPECT_THROW(r.draw<3>(actual, call, vs, &testing::vertex_color), Error);
}

}  // namespace
}  // namespace facet::pipeline
