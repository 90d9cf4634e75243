// Generating the benchmark triangles.
#include "bench/triangle_workload.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace facet::bench {

std::vector<TriangleVertex> make_triangles(const TriangleWorkload& w) {
  std::mt19937 rng(w.seed);
  const double leg = std::min<double>(w.leg, std::min(w.width, w.height));
  std::uniform_real_distribution<double> x(0, w.width - leg), y(0, w.height - leg), z(-1, 1);
  std::uniform_real_distribution<float> c(0, 1);
  std::vector<TriangleVertex> v;
  v.reserve(static_cast<std::size_t>(w.count) * 3);
  for (int i = 0; i < w.count; ++i) {
    const double x0 = x(rng), y0 = y(rng);
    const auto depth = static_cast<float>(z(rng));
    const glm::vec3 corners[3] = {{x0, y0, depth}, {x0 + leg, y0, depth}, {x0, y0 + leg, depth}};
    for (const glm::vec3& p : corners) v.push_back({p, {c(rng), c(rng), c(rng), 1}});
  }
  return v;
}

std::vector<glm::vec3> make_normals(const TriangleWorkload& w) {
  std::mt19937 rng(w.seed + 1);
  std::uniform_real_distribution<float> xy(-1, 1);
  std::vector<glm::vec3> n(static_cast<std::size_t>(w.count) * 3);
  for (glm::vec3& v : n) {
    // tan 60° ≈ 1.73: x and y within ±1 of a unit z keep the normal inside the cone.
    v = glm::normalize(glm::vec3(xy(rng), xy(rng), 1.0f));
  }
  return n;
}

std::vector<shading::Light> bench_lights(const TriangleWorkload& w, int count) {
  std::vector<shading::Light> lights;
  for (int i = 0; i < count; ++i) {
    // Around an ellipse over the frame's centre.
    const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(count);
    const auto width = static_cast<float>(w.width), height = static_cast<float>(w.height);
    const glm::vec3 p{width * (0.5f + 0.3f * std::cos(a)), height * (0.5f + 0.3f * std::sin(a)),
                      0.5f * width};
    shading::Light l = shading::Light::at_point(p, glm::vec3(1.0f / static_cast<float>(count)));
    l.linear_attenuation = 1e-4f;
    lights.push_back(l);
  }
  return lights;
}

shading::Material bench_material() {
  shading::Material m;
  m.diffuse = {0.7f, 0.5f, 0.3f};
  m.specular = glm::vec3(0.6f);
  m.shininess = 32;
  return m;
}

pipeline::Texture bench_texture() {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> data(static_cast<std::size_t>(kBenchTextureSize) * kBenchTextureSize *
                                 4);
  for (std::size_t i = 0; i < data.size(); ++i)
    data[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(byte(rng));
  pipeline::Texture t(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba8);
  t.set_image(0, kBenchTextureSize, kBenchTextureSize, 1, std::span<const std::uint8_t>(data));
  t.generate_mipmaps();
  return t;
}

std::vector<glm::vec2> make_texcoords(const std::vector<TriangleVertex>& vertices) {
  std::vector<glm::vec2> st;
  st.reserve(vertices.size());
  const float k = kBenchTexelsPerPixel / kBenchTextureSize;
  for (const TriangleVertex& v : vertices) st.emplace_back(v.position.x * k, v.position.y * k);
  return st;
}

}  // namespace facet::bench
