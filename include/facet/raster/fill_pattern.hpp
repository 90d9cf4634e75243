// Fill patterns — a small image tiled over the plane, the texts' pattern fill. Anchored to the
// canvas, the tile's origin is the canvas origin, so neighbouring shapes continue one another's
// pattern; anchored to the shape, it is the bottom-left corner of the shape's bounding box, so
// the pattern moves with the shape.
#pragma once

#include <string_view>

#include "facet/core/image.hpp"

namespace facet::raster {

enum class PatternAnchor { kCanvas, kShape };

class FillPattern {
 public:
  // Throws kInvalidArgument for an empty tile.
  explicit FillPattern(ImageRgba8 tile, PatternAnchor anchor = PatternAnchor::kCanvas);

  // A two-colour tile from rows of '1' (foreground) and '0' (background), top row first, all of
  // one length; rows are separated by '/' or whitespace: "1100/0110/0011/1001".
  static FillPattern from_mask(std::string_view rows, Rgba8 foreground, Rgba8 background,
                               PatternAnchor anchor = PatternAnchor::kCanvas);
  // Named patterns of the given cell size in pixels: "checker", "hatch" (diagonal lines),
  // "crosshatch", "horizontal", "vertical", "dots". Throws kInvalidArgument for another name.
  static FillPattern named(std::string_view name, int size, Rgba8 foreground, Rgba8 background,
                           PatternAnchor anchor = PatternAnchor::kCanvas);

  PatternAnchor anchor() const noexcept { return anchor_; }
  const ImageRgba8& tile() const noexcept { return tile_; }

  // The colour at canvas pixel (x, y) for a tile whose origin is at `origin`.
  Rgba8 at(int x, int y, int origin_x, int origin_y) const noexcept {
    const int w = tile_.width(), h = tile_.height();
    int u = (x - origin_x) % w, v = (y - origin_y) % h;
    if (u < 0) u += w;
    if (v < 0) v += h;
    return tile_(u, v);
  }

 private:
  ImageRgba8 tile_;
  PatternAnchor anchor_;
};

}  // namespace facet::raster
