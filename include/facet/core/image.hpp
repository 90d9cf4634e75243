// Image<F> — an owning 2D image of one pixel format, allocated once.
//
// The pixels are one contiguous block of width × height, allocated by the constructor after the
// size has been checked against ImageLimits (a request above them throws before allocating).
// A default-constructed image is empty and allocates nothing. Row y = 0 is the bottom row; the
// file readers and writers turn that into the files' top-first order (image_file.hpp).
//
// The pixels start on a cache-line boundary (64 bytes): the rasterizers load and store rows in
// vectors of 16 or 32 bytes at multiples of their size from a row's start, and a block aligned
// only to malloc's 16 bytes would make every other such vector straddle two lines.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <type_traits>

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
    pixels_ = allocate(std::size_t(width) * std::size_t(height));
    width_ = width;
    height_ = height;
    std::fill_n(pixels_.get(), pixel_count(), value);
  }

  Image(const Image& other) : width_(other.width_), height_(other.height_) {
    if (other.pixels_) {
      pixels_ = allocate(other.pixel_count());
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
  static_assert(std::is_trivially_copyable_v<Pixel> && std::is_trivially_destructible_v<Pixel>,
                "pixels are created by the allocation and never destroyed");
  static constexpr std::align_val_t kAlignment{64};
  struct Free {
    void operator()(Pixel* p) const noexcept { ::operator delete[](p, kAlignment); }
  };
  using Pixels = std::unique_ptr<Pixel[], Free>;
  // Storage for n pixels, uninitialized; throws as new Pixel[n] does.
  static Pixels allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(PTRDIFF_MAX) / sizeof(Pixel))
      throw std::bad_array_new_length();
    return Pixels(static_cast<Pixel*>(::operator new[](n * sizeof(Pixel), kAlignment)));
  }

  Pixels pixels_;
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
