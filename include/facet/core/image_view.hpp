// ImageView — a non-owning window onto rows of pixels with a stride.
//
// Views are how algorithms take images: an Image, a sub-rectangle of one, or memory owned by
// someone else. Coordinates follow GL window conventions: (0, 0) is the bottom-left pixel and row
// y = 0 is the bottom row. `at` is checked and throws; `operator()` and `row` are unchecked for
// inner loops.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <type_traits>

#include "facet/core/error.hpp"

namespace facet {

template <typename Pixel>
class ImageView {
 public:
  ImageView() = default;
  // `stride` is the distance between the starts of consecutive rows, in pixels (≥ width).
  ImageView(Pixel* data, int width, int height, std::ptrdiff_t stride) noexcept
      : data_(data), width_(width), height_(height), stride_(stride) {}

  // A view of mutable pixels converts to a view of const pixels.
  operator ImageView<const Pixel>() const noexcept  // NOLINT(google-explicit-constructor)
      requires(!std::is_const_v<Pixel>) {
    return {data_, width_, height_, stride_};
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::ptrdiff_t stride() const noexcept { return stride_; }
  bool empty() const noexcept { return width_ == 0 || height_ == 0; }
  bool contains(int x, int y) const noexcept {
    return x >= 0 && y >= 0 && x < width_ && y < height_;
  }
  Pixel* data() const noexcept { return data_; }

  Pixel& operator()(int x, int y) const noexcept { return data_[y * stride_ + x]; }
  std::span<Pixel> row(int y) const noexcept {
    return {data_ + y * stride_, static_cast<std::size_t>(width_)};
  }

  Pixel& at(int x, int y) const {
    if (!contains(x, y)) {
      throw Error(ErrorKind::kInvalidArgument, str_cat("pixel (", x, ", ", y, ") is outside the ",
                                                       width_, "x", height_, " image"));
    }
    return (*this)(x, y);
  }

  // The w×h rectangle whose bottom-left pixel is (x, y); it must lie inside this view.
  ImageView sub(int x, int y, int w, int h) const {
    if (x < 0 || y < 0 || w < 0 || h < 0 || x > width_ - w || y > height_ - h) {
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("sub-view ", w, "x", h, " at (", x, ", ", y, ") is outside the ", width_,
                          "x", height_, " image"));
    }
    return {data_ + y * stride_ + x, w, h, stride_};
  }

 private:
  Pixel* data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::ptrdiff_t stride_ = 0;
};

template <typename Pixel>
void fill(ImageView<Pixel> view, const Pixel& value) noexcept {
  for (int y = 0; y < view.height(); ++y) std::ranges::fill(view.row(y), value);
}

// Copies src into dst; both must have the same size.
template <typename Pixel>
void copy(ImageView<const Pixel> src, ImageView<Pixel> dst) {
  if (src.width() != dst.width() || src.height() != dst.height()) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("copy: source is ", src.width(), "x", src.height(), " but destination is ",
                        dst.width(), "x", dst.height()));
  }
  for (int y = 0; y < src.height(); ++y) std::ranges::copy(src.row(y), dst.row(y).begin());
}

// Mirrors the rows top to bottom, in place.
template <typename Pixel>
void flip_vertical(ImageView<Pixel> view) noexcept {
  for (int y = 0, z = view.height() - 1; y < z; ++y, --z) {
    std::ranges::swap_ranges(view.row(y), view.row(z));
  }
}

// Mirrors the columns left to right, in place.
template <typename Pixel>
void flip_horizontal(ImageView<Pixel> view) noexcept {
  for (int y = 0; y < view.height(); ++y) std::ranges::reverse(view.row(y));
}

}  // namespace facet
