// PNG through libpng's simplified (png_image) API, which reports errors through a message
// instead of longjmp, so no C++ object is ever skipped by a jump.
#include "facet/core/png.hpp"

#include <cstring>

#include <png.h>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"

namespace facet {
namespace {

constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Frees libpng's decoder state however the decode ends.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

png_uint_32 png_format(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgba8:
      return PNG_FORMAT_RGBA;
    case PixelFormat::kRgb8:
      return PNG_FORMAT_RGB;
    case PixelFormat::kGray8:
      return PNG_FORMAT_GRAY;
    default:
      throw Error(ErrorKind::kInvalidArgument,
                  str_cat("PNG: pixel format ", to_string(format), " cannot be encoded"));
  }
}

}  // namespace

bool is_png(std::span<const std::uint8_t> bytes) noexcept {
  return bytes.size() >= sizeof kSignature && std::memcmp(bytes.data(), kSignature, 8) == 0;
}

AnyImage decode_png(std::span<const std::uint8_t> bytes, const std::string& name,
                    const ImageLimits& limits) {
  if (!is_png(bytes)) throw Error(ErrorKind::kInput, str_cat(name, ": not a PNG file"));
  PngImage png;
  if (!png_image_begin_read_from_memory(&png.image, bytes.data(), bytes.size())) {
    throw Error(ErrorKind::kInput, str_cat(name, ": malformed PNG: ", png.image.message));
  }
  const png_uint_32 w = png.image.width;
  const png_uint_32 h = png.image.height;
  if (w > static_cast<png_uint_32>(limits.max_side) ||
      h > static_cast<png_uint_32>(limits.max_side)) {
    throw Error(ErrorKind::kInput, str_cat(name, ": PNG is ", w, "x", h,
                                           ", a side exceeds the limit of ", limits.max_side));
  }
  try {
    check_image_size(static_cast<int>(w), static_cast<int>(h), limits, "PNG");
  } catch (const Error& e) {
    throw Error(ErrorKind::kInput, str_cat(name, ": ", e.what()));
  }

  const bool color = (png.image.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  auto finish = [&](auto image, png_uint_32 format) -> AnyImage {
    png.image.format = format;
    // A negative stride makes libpng store the top file row last: our bottom-up order.
    const auto stride = -static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(png.image));
    if (!png_image_finish_read(&png.image, nullptr, image.data(), stride, nullptr)) {
      throw Error(ErrorKind::kInput, str_cat(name, ": malformed PNG: ", png.image.message));
    }
    return image;
  };
  const int iw = static_cast<int>(w), ih = static_cast<int>(h);
  if (alpha) return finish(ImageRgba8(iw, ih, limits), PNG_FORMAT_RGBA);
  if (color) return finish(ImageRgb8(iw, ih, limits), PNG_FORMAT_RGB);
  return finish(ImageGray8(iw, ih, limits), PNG_FORMAT_GRAY);
}

std::vector<std::uint8_t> encode_png(const ByteImageView& image) {
  PngImage png;
  png.image.width = static_cast<png_uint_32>(image.width);
  png.image.height = static_cast<png_uint_32>(image.height);
  png.image.format = png_format(image.format);
  // Stride in components; negative because our rows are stored bottom-up. The buffer pointer
  // must then address the first byte of the lowest row in memory, which is row 0.
  const auto stride = -static_cast<png_int_32>(image.row_bytes);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png.image, nullptr, &size, 0, image.data, stride, nullptr)) {
    throw Error(ErrorKind::kInvalidArgument, str_cat("PNG encoder: ", png.image.message));
  }
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&png.image, bytes.data(), &size, 0, image.data, stride, nullptr)) {
    throw Error(ErrorKind::kInvalidArgument, str_cat("PNG encoder: ", png.image.message));
  }
  bytes.resize(size);
  return bytes;
}

AnyImage read_png(const std::string& path, const ImageLimits& limits) {
  return decode_png(read_file(path), path, limits);
}

void write_png(const std::string& path, const ByteImageView& image) {
  write_file_atomic(path, encode_png(image));
}

}  // namespace facet
