// Dispatch between the PNG and Netpbm codecs by content (reading) or by extension (writing).
#include "facet/core/image_file.hpp"

#include <algorithm>
#include <cctype>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"
#include "facet/core/png.hpp"

namespace facet {
namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

ImageFileInfo png_info(const std::vector<std::uint8_t>& bytes, const std::string& path,
                       const ImageLimits& limits) {
  // Decoding validates the whole stream; a malformed file must not pass `info`.
  const AnyImage image = decode_png(bytes, path, limits);
  ImageFileInfo info;
  info.file_format = ImageFileFormat::kPng;
  info.encoding = "png";
  info.width = width_of(image);
  info.height = height_of(image);
  info.pixel_format = format_of(image);
  info.channels = channel_count(info.pixel_format);
  // Bit depth is byte 24 of the stream (the IHDR chunk follows the 8-byte signature).
  info.bit_depth = bytes.size() > 24 ? bytes[24] : 8;
  info.maxval = (1 << info.bit_depth) - 1;
  return info;
}

}  // namespace

std::string_view to_string(ImageFileFormat format) noexcept {
  switch (format) {
    case ImageFileFormat::kPng:
      return "PNG";
    case ImageFileFormat::kPbm:
      return "PBM";
    case ImageFileFormat::kPgm:
      return "PGM";
    case ImageFileFormat::kPpm:
      return "PPM";
  }
  return "unknown";
}

AnyImage read_image(const std::string& path, const ImageLimits& limits) {
  const std::vector<std::uint8_t> bytes = read_file(path);
  if (is_png(bytes)) return decode_png(bytes, path, limits);
  if (is_pnm(bytes)) return decode_pnm(bytes, path, limits);
  throw Error(ErrorKind::kInput, str_cat(path, ": not a PNG or Netpbm (PBM/PGM/PPM) image"));
}

ImageFileInfo read_image_info(const std::string& path, const ImageLimits& limits) {
  const std::vector<std::uint8_t> bytes = read_file(path);
  if (is_png(bytes)) return png_info(bytes, path, limits);
  if (!is_pnm(bytes)) {
    throw Error(ErrorKind::kInput, str_cat(path, ": not a PNG or Netpbm (PBM/PGM/PPM) image"));
  }
  const PnmHeader header = decode_pnm_header(bytes, path, limits);
  const AnyImage image = decode_pnm(bytes, path, limits);  // validates the raster too
  ImageFileInfo info;
  const char m = header.magic;
  info.file_format = (m == '1' || m == '4')   ? ImageFileFormat::kPbm
                     : (m == '2' || m == '5') ? ImageFileFormat::kPgm
                                              : ImageFileFormat::kPpm;
  info.encoding = m <= '3' ? "plain" : "raw";
  info.width = header.width;
  info.height = header.height;
  info.pixel_format = format_of(image);
  info.channels = channel_count(info.pixel_format);
  info.maxval = header.maxval;
  info.bit_depth = 1;
  while ((1 << info.bit_depth) - 1 < header.maxval) ++info.bit_depth;
  return info;
}

ImageFileFormat format_for_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "png") return ImageFileFormat::kPng;
  if (ext == "ppm" || ext == "pnm") return ImageFileFormat::kPpm;
  if (ext == "pgm") return ImageFileFormat::kPgm;
  throw_invalid_argument("output file", path,
                         "unknown image extension (use .png, .ppm, .pnm or .pgm)");
}

void write_image(const std::string& path, const ByteImageView& image, const WriteOptions& options) {
  switch (format_for_path(path)) {
    case ImageFileFormat::kPng:
      write_png(path, image);
      return;
    case ImageFileFormat::kPgm:
      if (image.format == PixelFormat::kGray8) {
        write_pnm(path, image, options.pnm_encoding);
      } else {
        write_pnm(path, to_gray8(image), options.pnm_encoding);
      }
      return;
    case ImageFileFormat::kPpm:
    case ImageFileFormat::kPbm:
      if (image.format == PixelFormat::kGray8) {
        write_pnm(path, to_rgb8(image), options.pnm_encoding);
      } else {
        write_pnm(path, image, options.pnm_encoding);  // rgba8 drops alpha in the encoder
      }
      return;
  }
}

}  // namespace facet
