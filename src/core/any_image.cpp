// Run-time-typed 8-bit images and conversions between the 8-bit formats.
#include "facet/core/any_image.hpp"

#include <algorithm>
#include <cmath>

namespace facet {

PixelFormat format_of(const AnyImage& image) noexcept {
  return std::visit([](const auto& im) { return std::decay_t<decltype(im)>::kFormat; }, image);
}
int width_of(const AnyImage& image) noexcept {
  return std::visit([](const auto& im) { return im.width(); }, image);
}
int height_of(const AnyImage& image) noexcept {
  return std::visit([](const auto& im) { return im.height(); }, image);
}

ByteImageView::ByteImageView(ImageView<const Rgba8> v) noexcept
    : format(PixelFormat::kRgba8),
      data(reinterpret_cast<const std::uint8_t*>(v.data())),
      width(v.width()),
      height(v.height()),
      row_bytes(v.stride() * std::ptrdiff_t{sizeof(Rgba8)}) {}
ByteImageView::ByteImageView(ImageView<const Rgb8> v) noexcept
    : format(PixelFormat::kRgb8),
      data(reinterpret_cast<const std::uint8_t*>(v.data())),
      width(v.width()),
      height(v.height()),
      row_bytes(v.stride() * std::ptrdiff_t{sizeof(Rgb8)}) {}
ByteImageView::ByteImageView(ImageView<const std::uint8_t> v) noexcept
    : format(PixelFormat::kGray8),
      data(v.data()),
      width(v.width()),
      height(v.height()),
      row_bytes(v.stride()) {}
ByteImageView::ByteImageView(const AnyImage& image) noexcept
    : ByteImageView(std::visit([](const auto& im) { return ByteImageView(im); }, image)) {}

namespace {

static_assert(sizeof(Rgba8) == 4 && sizeof(Rgb8) == 3, "pixel structs must be tightly packed");

// Reads pixel x of a row as RGBA.
Rgba8 load_rgba(const ByteImageView& image, const std::uint8_t* row, int x) noexcept {
  switch (image.format) {
    case PixelFormat::kRgba8: {
      const std::uint8_t* p = row + 4 * x;
      return {p[0], p[1], p[2], p[3]};
    }
    case PixelFormat::kRgb8: {
      const std::uint8_t* p = row + 3 * x;
      return {p[0], p[1], p[2], 255};
    }
    default:
      return {row[x], row[x], row[x], 255};
  }
}

std::uint8_t luma(const Rgba8& c) noexcept {
  // Rec. 601 weights in 16-bit fixed point (sum 65536), rounded.
  const unsigned y = 19595u * c.r + 38470u * c.g + 7471u * c.b;
  return static_cast<std::uint8_t>((y + 32768u) >> 16);
}

template <typename Image, typename Store>
Image convert(const ByteImageView& src, Store store) {
  Image out(src.width, src.height);
  for (int y = 0; y < src.height; ++y) {
    const std::uint8_t* row = src.row(y);
    auto dst = out.row(y);
    for (int x = 0; x < src.width; ++x) dst[x] = store(load_rgba(src, row, x));
  }
  return out;
}

}  // namespace

ImageRgba8 to_rgba8(const ByteImageView& image) {
  return convert<ImageRgba8>(image, [](const Rgba8& c) { return c; });
}

ImageRgb8 to_rgb8(const ByteImageView& image) {
  return convert<ImageRgb8>(image, [](const Rgba8& c) { return Rgb8{c.r, c.g, c.b}; });
}

ImageGray8 to_gray8(const ByteImageView& image) {
  return convert<ImageGray8>(image, [](const Rgba8& c) { return luma(c); });
}

ImageRgba8 to_rgba8(ImageView<const glm::vec4> image) {
  ImageRgba8 out(image.width(), image.height());
  auto q = [](float v) {
    // NaN compares false and so lands on 0, like a negative value.
    const float c = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(std::lround(c * 255.0f));
  };
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const glm::vec4& p = image(x, y);
      out(x, y) = {q(p.r), q(p.g), q(p.b), q(p.a)};
    }
  }
  return out;
}

}  // namespace facet
