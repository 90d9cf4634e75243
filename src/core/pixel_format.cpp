// Names and channel counts of the pixel formats.
#include "facet/core/pixel_format.hpp"

namespace facet {

std::string_view to_string(PixelFormat format) noexcept {
  switch (format) {
    case PixelFormat::kRgba8:
      return "rgba8";
    case PixelFormat::kRgb8:
      return "rgb8";
    case PixelFormat::kGray8:
      return "gray8";
    case PixelFormat::kRgbaF32:
      return "rgba-f32";
    case PixelFormat::kDepthF32:
      return "depth-f32";
    case PixelFormat::kStencil8:
      return "stencil8";
    case PixelFormat::kIndex16:
      return "index16";
  }
  return "unknown";
}

int channel_count(PixelFormat format) noexcept {
  switch (format) {
    case PixelFormat::kRgba8:
      return PixelTraits<PixelFormat::kRgba8>::kChannels;
    case PixelFormat::kRgb8:
      return PixelTraits<PixelFormat::kRgb8>::kChannels;
    case PixelFormat::kGray8:
      return PixelTraits<PixelFormat::kGray8>::kChannels;
    case PixelFormat::kRgbaF32:
      return PixelTraits<PixelFormat::kRgbaF32>::kChannels;
    case PixelFormat::kDepthF32:
      return PixelTraits<PixelFormat::kDepthF32>::kChannels;
    case PixelFormat::kStencil8:
      return PixelTraits<PixelFormat::kStencil8>::kChannels;
    case PixelFormat::kIndex16:
      return PixelTraits<PixelFormat::kIndex16>::kChannels;
  }
  return 0;
}

}  // namespace facet
