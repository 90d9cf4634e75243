// Texture storage: formats, levels, sub-images and mipmap generation.
#include "facet/pipeline/texture.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet::pipeline {
namespace {

TEST(Texture, EachFormatStoresWhatGlWould) {
  const std::uint8_t rgb[] = {255, 0, 51};
  const std::uint8_t l[] = {102};
  const std::uint8_t la[] = {102, 204};
  const std::uint8_t rgba[] = {1, 2, 3, 4};
  const float f[] = {-0.5f, 0.25f, 2.0f, 0.125f};
  Texture t_rgb(TextureTarget::k2d, TextureFormat::kRgb8);
  t_rgb.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(rgb));
  EXPECT_EQ(t_rgb.level(0).at(0, 0), glm::vec4(1, 0, 0.2f, 1));
  Texture t_l(TextureTarget::k2d, TextureFormat::kL8);
  t_l.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(l));
  EXPECT_EQ(t_l.level(0).at(0, 0), glm::vec4(0.4f, 0.4f, 0.4f, 1));
  Texture t_la(TextureTarget::k2d, TextureFormat::kLa8);
  t_la.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(la));
  EXPECT_EQ(t_la.level(0).at(0, 0), glm::vec4(0.4f, 0.4f, 0.4f, 0.8f));
  Texture t_a(TextureTarget::k2d, TextureFormat::kA8);
  t_a.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(l));
  EXPECT_EQ(t_a.level(0).at(0, 0), glm::vec4(0, 0, 0, 0.4f));
  Texture t_i(TextureTarget::k2d, TextureFormat::kI8);
  t_i.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(l));
  EXPECT_EQ(t_i.level(0).at(0, 0), glm::vec4(0.4f));
  Texture t_rgba(TextureTarget::k2d, TextureFormat::kRgba8);
  t_rgba.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(rgba));
  EXPECT_EQ(t_rgba.level(0).at(0, 0), glm::vec4(1, 2, 3, 4) / 255.0f);
  // Floats into an 8-bit format clamp and round; RGBA32F keeps them as given.
  Texture t_q(TextureTarget::k2d, TextureFormat::kRgba8);
  t_q.set_image(0, 1, 1, 1, std::span<const float>(f));
  EXPECT_EQ(t_q.level(0).at(0, 0), glm::vec4(0, 64 / 255.0f, 1, 32 / 255.0f));
  Texture t_f(TextureTarget::k2d, TextureFormat::kRgba32f);
  t_f.set_image(0, 1, 1, 1, std::span<const float>(f));
  EXPECT_EQ(t_f.level(0).at(0, 0), glm::vec4(-0.5f, 0.25f, 2.0f, 0.125f));
}

TEST(Texture, DataRunsInGlOrderWithRowZeroAtTZero) {
  ImageRgba8 image(2, 2);
  image.at(1, 0) = {255, 0, 0, 255};  // bottom right
  image.at(0, 1) = {0, 255, 0, 255};  // top left
  Texture t(TextureTarget::k2d, TextureFormat::kRgba8);
  t.set_image(0, image);
  EXPECT_EQ(t.level(0).at(1, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(t.level(0).at(0, 1), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(t.width(), 2);
  EXPECT_EQ(t.full_chain_length(), 2);
}

TEST(Texture, RefusesSizesTheTargetCannotHave) {
  std::vector<std::uint8_t> data(4 * 4 * 4 * 4);
  auto bytes = [&](std::size_t n) { return std::span<const std::uint8_t>(data.data(), n); };
  Texture one(TextureTarget::k1d, TextureFormat::kRgba8);
  EXPECT_THROW(one.set_image(0, 2, 2, 1, bytes(16)), Error);
  Texture two(TextureTarget::k2d, TextureFormat::kRgba8);
  EXPECT_THROW(two.set_image(0, 2, 2, 2, bytes(32)), Error);
  EXPECT_THROW(two.set_image(0, 0, 2, 1, bytes(0)), Error);
  EXPECT_THROW(two.set_image(0, 2, 2, 1, bytes(15)), Error);  // wrong length
  EXPECT_THROW(two.set_image(1, 1, 1, 1, bytes(4)), Error);   // no level 0
  two.set_image(0, 4, 2, 1, bytes(32));
  EXPECT_THROW(two.set_image(1, 1, 1, 1, bytes(4)), Error);  // level 1 of 4×2 is 2×1
  two.set_image(1, 2, 1, 1, bytes(8));
  EXPECT_THROW(two.set_image(3, 1, 1, 1, bytes(4)), Error);  // level 2 first
  two.set_image(2, 1, 1, 1, bytes(4));
  EXPECT_THROW(two.set_image(3, 1, 1, 1, bytes(4)), Error);  // past the chain
  EXPECT_EQ(two.level_count(), 3);
  // A new level 0 of another size drops the old chain.
  two.set_image(0, 2, 2, 1, bytes(16));
  EXPECT_EQ(two.level_count(), 1);
  Texture cube(TextureTarget::kCubeMap, TextureFormat::kRgba8);
  EXPECT_THROW(cube.set_image(0, 2, 1, 1, bytes(8)), Error);
  cube.set_image(0, 2, 2, 1, bytes(16), CubeFace::kPositiveX);
  EXPECT_THROW(cube.set_image(0, 4, 4, 1, bytes(64), CubeFace::kNegativeZ), Error);
  try {
    two.set_image(0, 2, 2, 1, bytes(3));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "texture: 3 values for 4 texels of 4 channels");
  }
}

TEST(Texture, SetLevelTakesTexelsAsStoredUnderTheSameSizeRules) {
  Texture t(TextureTarget::k2d, TextureFormat::kRgba8);
  TextureLevel base{2, 2, 1, std::vector<glm::vec4>(4, glm::vec4(0.5f))};
  t.set_level(0, base);
  t.set_level(1, TextureLevel{1, 1, 1, {glm::vec4(0.25f)}});
  EXPECT_EQ(t.level_count(), 2);
  EXPECT_EQ(t.level(1).at(0, 0), glm::vec4(0.25f));
  EXPECT_THROW(t.set_level(1, TextureLevel{2, 1, 1, std::vector<glm::vec4>(2)}), Error);
  EXPECT_THROW(t.set_level(0, TextureLevel{2, 2, 1, std::vector<glm::vec4>(3)}), Error);
}

TEST(Texture, SubImageReplacesOnlyItsRegion) {
  Texture t(TextureTarget::k2d, TextureFormat::kL8);
  std::vector<std::uint8_t> zeros(4 * 3, 0);
  t.set_image(0, 4, 3, 1, std::span<const std::uint8_t>(zeros));
  const std::uint8_t patch[] = {255, 255};
  t.set_sub_image(0, {.x = 2, .y = 1, .width = 2, .height = 1},
                  std::span<const std::uint8_t>(patch));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(t.level(0).at(x, y).r, (y == 1 && x >= 2) ? 1.0f : 0.0f) << x << "," << y;
  EXPECT_THROW(t.set_sub_image(0, {.x = 3, .y = 1, .width = 2, .height = 1},
                               std::span<const std::uint8_t>(patch)),
               Error);
  EXPECT_THROW(
      t.set_sub_image(1, {.width = 1, .height = 1}, std::span<const std::uint8_t>(patch, 1)),
      Error);
}

TEST(Texture, MipmapsAverageTwoByTwoAndRoundLikeGl) {
  // A 4×2 luminance image: level 1 is 2×1, each the rounded mean of a 2×2 block; level 2 is 1×1.
  const std::uint8_t l[] = {0, 1, 10, 20, 2, 2, 30, 41};
  Texture t(TextureTarget::k2d, TextureFormat::kL8);
  t.set_image(0, 4, 2, 1, std::span<const std::uint8_t>(l));
  t.generate_mipmaps();
  ASSERT_EQ(t.level_count(), 3);
  EXPECT_EQ(t.level(1).width, 2);
  EXPECT_EQ(t.level(1).height, 1);
  EXPECT_EQ(t.level(1).at(0, 0).r, 1 / 255.0f);   // (0 + 1 + 2 + 2)/4 = 1.25
  EXPECT_EQ(t.level(1).at(1, 0).r, 25 / 255.0f);  // (10 + 20 + 30 + 41)/4 = 25.25
  EXPECT_EQ(t.level(2).at(0, 0).r, 13 / 255.0f);  // (1 + 25)/2 = 13
}

TEST(Texture, OddSidesWeighTexelsByTheirOverlap) {
  // 3 texels to 1: each weighs 1/3; 5 to 2: (1, 1, ½)/2.5 and (½, 1, 1)/2.5.
  const float row3[] = {0, 0, 0, 0, 3, 3, 3, 3, 6, 6, 6, 6};
  Texture t(TextureTarget::k1d, TextureFormat::kRgba32f);
  t.set_image(0, 3, 1, 1, std::span<const float>(row3));
  t.generate_mipmaps();
  ASSERT_EQ(t.level_count(), 2);
  EXPECT_FLOAT_EQ(t.level(1).at(0, 0).r, 3);
  std::vector<float> row5;
  for (float v : {0.0f, 10.0f, 20.0f, 30.0f, 40.0f})
    for (int c = 0; c < 4; ++c) row5.push_back(v);
  Texture u(TextureTarget::k1d, TextureFormat::kRgba32f);
  u.set_image(0, 5, 1, 1, std::span<const float>(row5));
  u.generate_mipmaps();
  ASSERT_EQ(u.level_count(), 3);
  EXPECT_FLOAT_EQ(u.level(1).at(0, 0).r, (0 + 10 + 10) / 2.5f);
  EXPECT_FLOAT_EQ(u.level(1).at(1, 0).r, (10 + 30 + 40) / 2.5f);
}

TEST(Texture, ThreeDimensionalAndCubeChains) {
  std::vector<float> cube_data(4 * 4 * 4 * 4);
  for (std::size_t i = 0; i < cube_data.size(); ++i) cube_data[i] = static_cast<float>(i % 7);
  Texture volume(TextureTarget::k3d, TextureFormat::kRgba32f);
  volume.set_image(0, 4, 4, 4, std::span<const float>(cube_data));
  volume.generate_mipmaps();
  ASSERT_EQ(volume.level_count(), 3);
  // The last level is the mean of everything (a 2×2×2 box of 2×2×2 boxes).
  double mean = 0;
  for (std::size_t i = 0; i < cube_data.size(); i += 4) mean += cube_data[i];
  mean /= 64;
  EXPECT_NEAR(volume.level(2).at(0, 0, 0).r, mean, 1e-5);

  Texture cube(TextureTarget::kCubeMap, TextureFormat::kL8);
  std::vector<std::uint8_t> face(4, 0);
  for (int f = 0; f < kCubeFaces - 1; ++f)
    cube.set_image(0, 2, 2, 1, std::span<const std::uint8_t>(face), static_cast<CubeFace>(f));
  EXPECT_THROW(cube.generate_mipmaps(), Error);  // −Z is missing
  cube.set_image(0, 2, 2, 1, std::span<const std::uint8_t>(face), CubeFace::kNegativeZ);
  cube.generate_mipmaps();
  for (int f = 0; f < kCubeFaces; ++f) EXPECT_EQ(cube.level_count(static_cast<CubeFace>(f)), 2);
}

}  // namespace
}  // namespace facet::pipeline
