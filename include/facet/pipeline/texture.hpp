// Texture — a texture object's images: 1D, 2D and 3D textures and cube maps, each image a chain
// of mipmap levels. Shaders sample them through a Sampler (sampler.hpp); this file is concerned
// with storage: uploading images in GL's formats, updating parts of them, and generating the
// mipmap chain.
//
// Texels are kept as RGBA floats whatever the format, holding exactly what GL would store: an
// 8-bit format's values are k/255, luminance is replicated into R, G and B, intensity into all
// four, a missing alpha is 1 and an alpha texture's colour 0. Texel (0, 0, 0) is the one at s = t =
// r = 0, the first in the data (GL's order: rows of increasing t, so an Image's bottom row, row 0,
// lands at t = 0).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "facet/core/any_image.hpp"
#include "facet/core/image.hpp"

namespace facet::pipeline {

enum class TextureTarget : std::uint8_t { k1d, k2d, k3d, kCubeMap };

// GL's internal formats Facet keeps. The 8-bit ones take their data as bytes, channels_of(format)
// per texel (L8: luminance; LA8: luminance then alpha; A8: alpha; I8: intensity, one value for
// all four components); RGBA32F takes four floats per texel.
enum class TextureFormat : std::uint8_t { kRgba8, kRgb8, kL8, kLa8, kA8, kI8, kRgba32f };

int channels_of(TextureFormat format) noexcept;

// What a texel of the format has of its own (GL's base formats, which the texture environment
// distinguishes): an alpha texture has no colour, luminance and RGB ones no alpha.
constexpr bool has_color(TextureFormat format) noexcept {
  return format != TextureFormat::kA8;
}
constexpr bool has_alpha(TextureFormat format) noexcept {
  return format != TextureFormat::kL8 && format != TextureFormat::kRgb8;
}

// A cube map's faces in GL's order (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i).
enum class CubeFace : std::uint8_t {
  kPositiveX,
  kNegativeX,
  kPositiveY,
  kNegativeY,
  kPositiveZ,
  kNegativeZ
};
inline constexpr int kCubeFaces = 6;

struct TextureLevel {
  int width = 0, height = 0, depth = 0;
  std::vector<glm::vec4> texels;  // x fastest, then y, then z

  const glm::vec4& at(int x, int y, int z = 0) const noexcept {
    return texels[(static_cast<std::size_t>(z) * height + y) * width + x];
  }
  glm::vec4& at(int x, int y, int z = 0) noexcept {
    return texels[(static_cast<std::size_t>(z) * height + y) * width + x];
  }
};

// Where a sub-image update goes: its corner and size in texels (unused dimensions 0 and 1).
struct TextureRegion {
  int x = 0, y = 0, z = 0;
  int width = 1, height = 1, depth = 1;
};

class Texture {
 public:
  // The largest side Facet accepts (GL_MAX_TEXTURE_SIZE; 3D textures: 2048).
  static constexpr int kMaxSize = 16384;

  Texture(TextureTarget target, TextureFormat format) noexcept : target_(target), format_(format) {}

  TextureTarget target() const noexcept { return target_; }
  TextureFormat format() const noexcept { return format_; }

  // glTexImage1D/2D/3D: level `level` of one image (`face` for a cube map; ignored otherwise),
  // from data in the texture's format. Level 0 sets the texture's size and drops any other levels
  // that no longer fit; a higher level must have the size GL's mipmap chain gives it. Throws
  // kInvalidArgument (naming what) for a size the target cannot have (a 1D texture's height and
  // depth, a 2D one's depth, a cube face that is not square), a size outside [1, kMaxSize], a
  // level past the chain, or data of the wrong length.
  void set_image(int level, int width, int height, int depth, std::span<const std::uint8_t> data,
                 CubeFace face = CubeFace::kPositiveX);
  void set_image(int level, int width, int height, int depth, std::span<const float> data,
                 CubeFace face = CubeFace::kPositiveX);
  // A 2D texture's or a cube face's level from an RGBA image (converted to the texture's format:
  // luminance and intensity take the red channel, as GL's RGBA-to-luminance upload does).
  void set_image(int level, const ImageRgba8& image, CubeFace face = CubeFace::kPositiveX);

  // A level whose texels are already at the format's precision (a level of another texture of
  // this format, say), with set_image's rules for its size.
  void set_level(int level, TextureLevel image, CubeFace face = CubeFace::kPositiveX);

  // glTexSubImage: part of an existing level. Throws kInvalidArgument for a level that does not
  // exist, a region outside it, or data of the wrong length.
  void set_sub_image(int level, const TextureRegion& region, std::span<const std::uint8_t> data,
                     CubeFace face = CubeFace::kPositiveX);
  void set_sub_image(int level, const TextureRegion& region, std::span<const float> data,
                     CubeFace face = CubeFace::kPositiveX);

  // glGenerateMipmap: levels 1 to log2(largest side) from level 0, each texel the average of the
  // texels of the level above that its footprint covers (a 2×2 box, 2×2×2 in 3D, when sides are
  // even; overlap-weighted when odd), rounded to the format's precision. Throws kInvalidArgument
  // when level 0 (of every cube face) is missing.
  void generate_mipmaps();

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int depth() const noexcept { return depth_; }
  // Levels present without a gap from level 0 (0: no image yet).
  int level_count(CubeFace face = CubeFace::kPositiveX) const noexcept;
  // The level as stored; level < level_count(face).
  const TextureLevel& level(int level, CubeFace face = CubeFace::kPositiveX) const noexcept {
    return faces_[static_cast<std::size_t>(face)][static_cast<std::size_t>(level)];
  }
  // Levels of the full chain for the current size: 1 + floor(log2(largest side)).
  int full_chain_length() const noexcept;

 private:
  std::vector<TextureLevel>& chain(CubeFace face) noexcept {
    return faces_[static_cast<std::size_t>(face)];
  }
  void check_size(int level, int width, int height, int depth, CubeFace face) const;
  void store_level(int level, TextureLevel image, CubeFace face);
  template <typename T>
  void upload(int level, int width, int height, int depth, std::span<const T> data, CubeFace face);
  template <typename T>
  void update(int level, const TextureRegion& region, std::span<const T> data, CubeFace face);

  TextureTarget target_;
  TextureFormat format_;
  int width_ = 0, height_ = 0, depth_ = 0;
  std::array<std::vector<TextureLevel>, kCubeFaces> faces_;
};

// A 2D texture of an 8-bit image as stored (gray: L8, RGB: RGB8, RGBA: RGBA8), its mipmaps
// generated. Throws kInvalidArgument for an empty image or one past kMaxSize.
Texture texture_from_image(const ByteImageView& image);

}  // namespace facet::pipeline
