// The size limits every user-controlled image size is checked against (DESIGN.md "Errors").
//
// A request above the limits is an Error before any allocation is attempted. Callers that really
// need a larger image raise the limits explicitly by passing their own ImageLimits.
#pragma once

#include <cstdint>

namespace facet {

struct ImageLimits {
  int max_side = 32768;                 // widest or tallest image, in pixels
  std::int64_t max_pixels = 1LL << 28;  // width × height

  static constexpr ImageLimits defaults() { return {}; }
};

// Throws kInvalidArgument (naming `what`, the width and the height) unless 1 ≤ width, height ≤
// max_side and width·height ≤ max_pixels.
void check_image_size(int width, int height, const ImageLimits& limits = {},
                      const char* what = "image");

}  // namespace facet
