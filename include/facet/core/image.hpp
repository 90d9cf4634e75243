// Image<F> — an owning 2D image of one pixel format, allocated once.
//
// The pixels are one contiguous block of width × height, allocated by the constructor after the
// size has been checked against ImageLimits (a request above them throws before allocating).
// A default-constructed image is empty and allocates nothing. Row y = 0 is the bottom row; the
// file readers and writers turn that into the files' top-first order (image_file.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>

#include "facet/core/image_limits.hpp"
#include "facet/core/image_view.hpp"
#include "facet/core/pixel_format.hpp"

namespace facet {

template <PixelFormat F>
class Image {
 public:
  using Pixel = typename PixelTraits<F>::Pixel;
  using View = ImageView<Pixel>;
  using ConstView = ImageView<const Pixel>;
  static constexpr PixelFormat kFormat = F;

  Image() = default;
  // All pixels are value-initialized (zero).
  Image(int width, int height, const ImageLimits& limits = {})
      : Image(width, height, Pixel{}, limits) {}
  Image(int width, int height, const Pixel& value, const ImageLimits& limits = {}) {
    check_image_size(width, height, limits);
    pixels_ = std::make_unique_for_overwrite<Pixel[]>(std::size_t(width) * std::size_t(height));
    width_ = width;
    height_ = height;
    std::fill_n(pixels_.get(), pixel_count(), value);
  }

  Image(const Image& other) : width_(other.width_), height_(other.height_) {
    if (other.pixels_) {
      pixels_ = std::make_unique_for_overwrite<Pixel[]>(other.pixel_count());
      std::copy_n(other.pixels_.get(), other.pixel_count(), pixels_.get());
    }
  }
  Image& operator=(const Image& other) {
    if (this != &other) *this = Image(other);
    return *this;
  }
  Image(Image&& other) noexcept { swap(other); }
  Image& operator=(Image&& other) noexcept {
    Image(std::move(other)).swap(*this);
    return *this;
  }
  ~Image() = default;

  void swap(Image& other) noexcept {
    std::swap(pixels_, other.pixels_);
    std::swap(width_, other.width_);
    std::swap(height_, other.height_);
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  bool empty() const noexcept { return pixels_ == nullptr; }
  std::size_t pixel_count() const noexcept { return std::size_t(width_) * std::size_t(height_); }

  Pixel* data() noexcept { return pixels_.get(); }
  const Pixel* data() const noexcept { return pixels_.get(); }
  std::span<Pixel> pixels() noexcept { return {pixels_.get(), pixel_count()}; }
  std::span<const Pixel> pixels() const noexcept { return {pixels_.get(), pixel_count()}; }

  View view() noexcept { return {pixels_.get(), width_, height_, width_}; }
  ConstView view() const noexcept { return {pixels_.get(), width_, height_, width_}; }
  operator View() noexcept { return view(); }             // NOLINT(google-explicit-constructor)
  operator ConstView() const noexcept { return view(); }  // NOLINT(google-explicit-constructor)

  View sub(int x, int y, int w, int h) { return view().sub(x, y, w, h); }
  ConstView sub(int x, int y, int w, int h) const { return view().sub(x, y, w, h); }

  Pixel& operator()(int x, int y) noexcept { return pixels_[std::size_t(y) * width_ + x]; }
  const Pixel& operator()(int x, int y) const noexcept {
    return pixels_[std::size_t(y) * width_ + x];
  }
  Pixel& at(int x, int y) { return view().at(x, y); }
  const Pixel& at(int x, int y) const { return view().at(x, y); }
  std::span<Pixel> row(int y) noexcept { return view().row(y); }
  std::span<const Pixel> row(int y) const noexcept { return view().row(y); }

  void fill(const Pixel& value) noexcept { std::fill_n(pixels_.get(), pixel_count(), value); }

 private:
  std::unique_ptr<Pixel[]> pixels_;
  int width_ = 0;
  int height_ = 0;
};

using ImageRgba8 = Image<PixelFormat::kRgba8>;
using ImageRgb8 = Image<PixelFormat::kRgb8>;
using ImageGray8 = Image<PixelFormat::kGray8>;
using ImageRgbaF32 = Image<PixelFormat::kRgbaF32>;
using DepthImage = Image<PixelFormat::kDepthF32>;
using StencilImage = Image<PixelFormat::kStencil8>;
using IndexImage = Image<PixelFormat::kIndex16>;

}  // namespace facet
