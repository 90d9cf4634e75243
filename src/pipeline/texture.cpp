// Texture storage: uploads in GL's formats, sub-image updates and mipmap generation.
#include "facet/pipeline/texture.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "facet/core/error.hpp"

namespace facet::pipeline {

int channels_of(TextureFormat format) noexcept {
  switch (format) {
    case TextureFormat::kRgb8:
      return 3;
    case TextureFormat::kL8:
    case TextureFormat::kA8:
    case TextureFormat::kI8:
      return 1;
    case TextureFormat::kLa8:
      return 2;
    case TextureFormat::kRgba8:
    case TextureFormat::kRgba32f:
      return 4;
  }
  return 4;
}

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(ErrorKind::kInvalidArgument, "texture: " + what);
}

std::string size_text(int w, int h, int d) {
  return std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d);
}

float to_float(std::uint8_t v) noexcept {
  return static_cast<float>(v) / 255.0f;
}
float to_float(float v) noexcept {
  return v;
}

bool is_8bit(TextureFormat format) noexcept {
  return format != TextureFormat::kRgba32f;
}

// What the format keeps of a value: 8-bit formats round to the nearest k/255 (clamped to [0, 1],
// as GL's conversion of floats to normalized bytes does).
float store(TextureFormat format, float v) noexcept {
  if (!is_8bit(format)) return v;
  return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}

// One texel from channels_of(format) values in the format's layout.
template <typename T>
glm::vec4 unpack(TextureFormat format, const T* v) noexcept {
  auto c = [&](int i) { return store(format, to_float(v[i])); };
  switch (format) {
    case TextureFormat::kRgb8:
      return {c(0), c(1), c(2), 1};
    case TextureFormat::kL8:
      return {c(0), c(0), c(0), 1};
    case TextureFormat::kLa8:
      return {c(0), c(0), c(0), c(1)};
    case TextureFormat::kA8:
      return {0, 0, 0, c(0)};
    case TextureFormat::kI8:
      return {c(0), c(0), c(0), c(0)};
    case TextureFormat::kRgba8:
    case TextureFormat::kRgba32f:
      break;
  }
  return {c(0), c(1), c(2), c(3)};
}

int chain_length(int w, int h, int d) noexcept {
  return std::bit_width(static_cast<unsigned>(std::max({w, h, d})));
}

// The weights a minified side takes from the side above: output i covers source [i·n/m,
// (i+1)·n/m), and source j contributes its overlap with that interval.
struct Footprint {
  int first = 0, last = 0;  // source texels [first, last]
  double weight(int j, int i, int n, int m) const noexcept {
    double lo = static_cast<double>(i) * n / m, hi = static_cast<double>(i + 1) * n / m;
    return std::min<double>(j + 1, hi) - std::max<double>(j, lo);
  }
};

Footprint footprint(int i, int n, int m) noexcept {
  Footprint f;
  f.first = static_cast<int>(std::floor(static_cast<double>(i) * n / m));
  f.last = std::min(n - 1, static_cast<int>(std::ceil(static_cast<double>(i + 1) * n / m)) - 1);
  return f;
}

TextureLevel minify(const TextureLevel& src, TextureFormat format) {
  TextureLevel dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.depth = std::max(1, src.depth / 2);
  dst.texels.resize(static_cast<std::size_t>(dst.width) * dst.height * dst.depth);
  for (int z = 0; z < dst.depth; ++z) {
    Footprint fz = footprint(z, src.depth, dst.depth);
    for (int y = 0; y < dst.height; ++y) {
      Footprint fy = footprint(y, src.height, dst.height);
      for (int x = 0; x < dst.width; ++x) {
        Footprint fx = footprint(x, src.width, dst.width);
        glm::dvec4 sum{0};
        double total = 0;
        for (int k = fz.first; k <= fz.last; ++k)
          for (int j = fy.first; j <= fy.last; ++j)
            for (int i = fx.first; i <= fx.last; ++i) {
              double w = fx.weight(i, x, src.width, dst.width) *
                         fy.weight(j, y, src.height, dst.height) *
                         fz.weight(k, z, src.depth, dst.depth);
              sum += w * glm::dvec4(src.at(i, j, k));
              total += w;
            }
        glm::vec4 avg(sum / total);
        dst.at(x, y, z) = {store(format, avg.r), store(format, avg.g), store(format, avg.b),
                           store(format, avg.a)};
      }
    }
  }
  return dst;
}

}  // namespace

int Texture::level_count(CubeFace face) const noexcept {
  return static_cast<int>(faces_[static_cast<std::size_t>(face)].size());
}

int Texture::full_chain_length() const noexcept {
  return width_ == 0 ? 0 : chain_length(width_, height_, depth_);
}

void Texture::check_size(int level, int w, int h, int d, CubeFace face) const {
  if (level < 0) fail("level " + std::to_string(level) + " is negative");
  int max_side = target_ == TextureTarget::k3d ? 2048 : kMaxSize;
  if (w < 1 || h < 1 || d < 1 || w > max_side || h > max_side || d > max_side)
    fail("size " + size_text(w, h, d) + " is outside 1 to " + std::to_string(max_side));
  switch (target_) {
    case TextureTarget::k1d:
      if (h != 1 || d != 1)
        fail("a 1D texture's height and depth are 1, not " + size_text(w, h, d));
      break;
    case TextureTarget::k2d:
      if (d != 1) fail("a 2D texture's depth is 1, not " + size_text(w, h, d));
      break;
    case TextureTarget::kCubeMap:
      if (d != 1 || w != h) fail("a cube map face is square, not " + size_text(w, h, d));
      break;
    case TextureTarget::k3d:
      break;
  }
  if (level == 0) {
    if (target_ != TextureTarget::kCubeMap || width_ == 0 || (w == width_ && h == height_)) return;
    for (int f = 0; f < kCubeFaces; ++f)
      if (f != static_cast<int>(face) && !faces_[static_cast<std::size_t>(f)].empty())
        fail("cube map faces are all " + size_text(width_, height_, 1) + ", not " +
             size_text(w, h, d));
    return;
  }
  if (level_count(face) < level)
    fail("level " + std::to_string(level) + " needs level " + std::to_string(level - 1) + " first");
  if (level >= full_chain_length())
    fail("level " + std::to_string(level) + " is past the mipmap chain of a " +
         size_text(width_, height_, depth_) + " texture");
  int ew = std::max(1, width_ >> level), eh = std::max(1, height_ >> level),
      ed = std::max(1, depth_ >> level);
  if (w != ew || h != eh || d != ed)
    fail("level " + std::to_string(level) + " is " + size_text(ew, eh, ed) + ", not " +
         size_text(w, h, d));
}

template <typename T>
void Texture::upload(int level, int w, int h, int d, std::span<const T> data, CubeFace face) {
  if (target_ != TextureTarget::kCubeMap) face = CubeFace::kPositiveX;
  check_size(level, w, h, d, face);
  std::size_t count = static_cast<std::size_t>(w) * h * d;
  std::size_t channels = static_cast<std::size_t>(channels_of(format_));
  if (data.size() != count * channels)
    fail(std::to_string(data.size()) + " values for " + std::to_string(count) + " texels of " +
         std::to_string(channels) + " channels");
  TextureLevel image;
  image.width = w;
  image.height = h;
  image.depth = d;
  image.texels.resize(count);
  for (std::size_t i = 0; i < count; ++i) image.texels[i] = unpack(format_, &data[i * channels]);
  store_level(level, std::move(image), face);
}

void Texture::set_level(int level, TextureLevel image, CubeFace face) {
  if (target_ != TextureTarget::kCubeMap) face = CubeFace::kPositiveX;
  check_size(level, image.width, image.height, image.depth, face);
  if (image.texels.size() != static_cast<std::size_t>(image.width) * image.height * image.depth)
    fail(std::to_string(image.texels.size()) + " texels for a level of " +
         size_text(image.width, image.height, image.depth));
  store_level(level, std::move(image), face);
}

void Texture::store_level(int level, TextureLevel image, CubeFace face) {
  if (level == 0) {
    bool resized = image.width != width_ || image.height != height_ || image.depth != depth_;
    width_ = image.width;
    height_ = image.height;
    depth_ = image.depth;
    if (resized)
      for (auto& c : faces_) c.clear();
  }
  auto& levels = chain(face);
  if (static_cast<int>(levels.size()) == level)
    levels.push_back(std::move(image));
  else
    levels[static_cast<std::size_t>(level)] = std::move(image);
}

template <typename T>
void Texture::update(int level, const TextureRegion& r, std::span<const T> data, CubeFace face) {
  if (target_ != TextureTarget::kCubeMap) face = CubeFace::kPositiveX;
  if (level < 0 || level >= level_count(face))
    fail("level " + std::to_string(level) + " has no image to update");
  TextureLevel& image = chain(face)[static_cast<std::size_t>(level)];
  if (r.width < 0 || r.height < 0 || r.depth < 0 || r.x < 0 || r.y < 0 || r.z < 0 ||
      r.x + r.width > image.width || r.y + r.height > image.height || r.z + r.depth > image.depth)
    fail("region " + size_text(r.width, r.height, r.depth) + " at " + std::to_string(r.x) + "," +
         std::to_string(r.y) + "," + std::to_string(r.z) + " is outside level " +
         std::to_string(level) + " (" + size_text(image.width, image.height, image.depth) + ")");
  std::size_t count = static_cast<std::size_t>(r.width) * r.height * r.depth;
  std::size_t channels = static_cast<std::size_t>(channels_of(format_));
  if (data.size() != count * channels)
    fail(std::to_string(data.size()) + " values for " + std::to_string(count) + " texels of " +
         std::to_string(channels) + " channels");
  std::size_t i = 0;
  for (int z = 0; z < r.depth; ++z)
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x, ++i)
        image.at(r.x + x, r.y + y, r.z + z) = unpack(format_, &data[i * channels]);
}

void Texture::set_image(int level, int w, int h, int d, std::span<const std::uint8_t> data,
                        CubeFace face) {
  upload(level, w, h, d, data, face);
}

void Texture::set_image(int level, int w, int h, int d, std::span<const float> data,
                        CubeFace face) {
  upload(level, w, h, d, data, face);
}

void Texture::set_image(int level, const ImageRgba8& image, CubeFace face) {
  if (image.width() == 0) fail("the image is empty");
  std::size_t channels = static_cast<std::size_t>(channels_of(format_));
  std::vector<std::uint8_t> data;
  data.reserve(static_cast<std::size_t>(image.width()) * image.height() * channels);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const auto& p = image.at(x, y);
      const std::uint8_t rgba[4] = {p.r, p.g, p.b, p.a};
      switch (format_) {
        case TextureFormat::kL8:
        case TextureFormat::kI8:
          data.push_back(rgba[0]);
          break;
        case TextureFormat::kA8:
          data.push_back(rgba[3]);
          break;
        case TextureFormat::kLa8:
          data.push_back(rgba[0]);
          data.push_back(rgba[3]);
          break;
        default:
          data.insert(data.end(), rgba, rgba + std::min<std::size_t>(channels, 4));
      }
    }
  if (format_ == TextureFormat::kRgba32f) {
    std::vector<float> floats(data.size());
    std::transform(data.begin(), data.end(), floats.begin(),
                   [](std::uint8_t v) { return to_float(v); });
    upload(level, image.width(), image.height(), 1, std::span<const float>(floats), face);
  } else {
    upload(level, image.width(), image.height(), 1, std::span<const std::uint8_t>(data), face);
  }
}

void Texture::set_sub_image(int level, const TextureRegion& region,
                            std::span<const std::uint8_t> data, CubeFace face) {
  update(level, region, data, face);
}

void Texture::set_sub_image(int level, const TextureRegion& region, std::span<const float> data,
                            CubeFace face) {
  update(level, region, data, face);
}

void Texture::generate_mipmaps() {
  int faces = target_ == TextureTarget::kCubeMap ? kCubeFaces : 1;
  for (int f = 0; f < faces; ++f)
    if (faces_[static_cast<std::size_t>(f)].empty())
      fail(faces == 1 ? "no level 0 to generate mipmaps from"
                      : "cube face " + std::to_string(f) + " has no level 0 to generate from");
  int n = full_chain_length();
  for (int f = 0; f < faces; ++f) {
    auto& levels = faces_[static_cast<std::size_t>(f)];
    levels.resize(1);
    while (static_cast<int>(levels.size()) < n) levels.push_back(minify(levels.back(), format_));
  }
}

Texture texture_from_image(const ByteImageView& image) {
  TextureFormat format = TextureFormat::kRgba8;
  if (image.format == PixelFormat::kGray8) format = TextureFormat::kL8;
  if (image.format == PixelFormat::kRgb8) format = TextureFormat::kRgb8;
  if (image.width < 1 || image.height < 1) fail("the image is empty");
  const std::size_t row = static_cast<std::size_t>(image.width) * image.channels();
  std::vector<std::uint8_t> data;
  data.reserve(row * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) data.insert(data.end(), image.row(y), image.row(y) + row);
  Texture t(TextureTarget::k2d, format);
  t.set_image(0, image.width, image.height, 1, std::span<const std::uint8_t>(data));
  t.generate_mipmaps();
  return t;
}

}  // namespace facet::pipeline
