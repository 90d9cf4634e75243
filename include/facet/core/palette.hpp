// Palette — indexed colour: a look-up table from small integers to colours (typically 256 or
// 512 entries), the frame buffer of the texts' colour-table displays and raster animation.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/core/any_image.hpp"
#include "facet/core/image.hpp"

namespace facet {

class Palette {
 public:
  static constexpr int kMaxSize = 65536;  // every value of an index16 pixel

  // `size` entries in [1, kMaxSize], all opaque black.
  explicit Palette(int size);

  // n grey levels from black to white.
  static Palette grayscale(int n);
  // The uniform r×g×b colour cube (8×8×4 = 256 is the classic 3-3-2 palette); index
  // i = (ri·g + gi)·b + bi.
  static Palette color_cube(int r_levels, int g_levels, int b_levels);

  int size() const noexcept { return static_cast<int>(entries_.size()); }
  const Rgba8& operator[](int index) const noexcept { return entries_[index]; }
  const Rgba8& at(int index) const;         // checked
  void set(int index, const Rgba8& color);  // checked

  // Rotates entries [first, last] by `shift` places (colour-table animation): after the call,
  // entry first + ((i − first + shift) mod n) holds what entry i held.
  void rotate(int first, int last, int shift);

  // The index of the entry nearest to `color` in RGB (squared Euclidean distance; the lowest
  // index wins a tie).
  int nearest(const Rgba8& color) const noexcept;

 private:
  void check_index(const char* what, int index) const;
  std::vector<Rgba8> entries_;
};

// Looks every index up in `palette`. Throws kInvalidArgument naming the first pixel whose index
// is outside the table.
ImageRgba8 apply_palette(ImageView<const std::uint16_t> indices, const Palette& palette);
ImageRgba8 apply_palette(ImageView<const std::uint8_t> indices, const Palette& palette);

// Maps each pixel to the index of its nearest palette entry.
IndexImage quantize(const ByteImageView& image, const Palette& palette);

}  // namespace facet
