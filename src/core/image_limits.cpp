// Validation of image sizes against ImageLimits.
#include "facet/core/image_limits.hpp"

#include "facet/core/error.hpp"

namespace facet {

void check_image_size(int width, int height, const ImageLimits& limits, const char* what) {
  if (width < 1 || height < 1) {
    throw Error(ErrorKind::kInvalidArgument, str_cat(what, " size ", width, "x", height,
                                                     ": width and height must be at least 1"));
  }
  if (width > limits.max_side || height > limits.max_side) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat(what, " size ", width, "x", height, ": a side exceeds the limit of ",
                        limits.max_side, " pixels"));
  }
  const std::int64_t pixels = std::int64_t{width} * height;
  if (pixels > limits.max_pixels) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat(what, " size ", width, "x", height, ": ", pixels,
                        " pixels exceed the limit of ", limits.max_pixels));
  }
}

}  // namespace facet
