// The checkerboard texture.
#include "facet/shading/procedural_textures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "facet/core/error.hpp"

namespace facet::shading {

pipeline::Texture checkerboard_texture(const Checkerboard& board) {
  if (board.size < 1 || board.size > pipeline::Texture::kMaxSize)
    throw_invalid_argument("checkerboard size", board.size, "must be in [1, 16384]");
  if (board.square < 1) throw_invalid_argument("checkerboard square", board.square, "must be ≥ 1");
  auto byte = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  const std::uint8_t dark[3] = {byte(board.dark.r), byte(board.dark.g), byte(board.dark.b)};
  const std::uint8_t light[3] = {byte(board.light.r), byte(board.light.g), byte(board.light.b)};
  const std::size_t n = static_cast<std::size_t>(board.size);
  std::vector<std::uint8_t> data(n * n * 3);
  for (int i = 0; i < board.size; ++i)
    for (int j = 0; j < board.size; ++j) {
      // The texts' test generalized: which square of a side a texel falls in, by parity.
      const bool light_texel = ((i / board.square) % 2 == 0) != ((j / board.square) % 2 == 0);
      const std::uint8_t* c = light_texel ? light : dark;
      std::copy(c, c + 3, &data[(static_cast<std::size_t>(i) * n + j) * 3]);
    }
  pipeline::Texture t(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgb8);
  t.set_image(0, board.size, board.size, 1, std::span<const std::uint8_t>(data));
  t.generate_mipmaps();
  return t;
}

pipeline::Texture bumps_texture(int size, int count) {
  if (size < 4 || size > 4096) throw_invalid_argument("bumps size", size, "must be in [4, 4096]");
  if (count < 1 || count > size / 4)
    throw_invalid_argument("bumps count", count, "must be in [1, size / 4]");
  std::vector<float> data;
  data.reserve(static_cast<std::size_t>(size) * size * 4);
  const double k = 3.14159265358979323846 * count;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double s = (x + 0.5) / size, t = (y + 0.5) / size;
      const auto h = static_cast<float>(std::pow(std::sin(k * s) * std::sin(k * t), 2));
      data.insert(data.end(), {h, h, h, 1});
    }
  pipeline::Texture out(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kRgba32f);
  out.set_image(0, size, size, 1, std::span<const float>(data));
  out.generate_mipmaps();
  return out;
}

}  // namespace facet::shading
