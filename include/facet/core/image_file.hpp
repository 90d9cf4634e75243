// Image files by path: the format is detected from the content when reading and chosen from the
// extension when writing (.png, .ppm, .pgm, .pnm). Callers that do not care which format a file
// is in use these; png.hpp and pnm.hpp hold the codecs.
#pragma once

#include <string>

#include "facet/core/any_image.hpp"
#include "facet/core/image_limits.hpp"
#include "facet/core/pnm.hpp"

namespace facet {

enum class ImageFileFormat { kPng, kPbm, kPgm, kPpm };

std::string_view to_string(ImageFileFormat format) noexcept;

// What `facet info` reports: the container, its size, and what the pixels decode to.
struct ImageFileInfo {
  ImageFileFormat file_format = ImageFileFormat::kPng;
  std::string encoding;  // "raw" or "plain" for Netpbm, "png"
  int width = 0;
  int height = 0;
  int channels = 0;   // as decoded (gray 1, rgb 3, rgba 4)
  int bit_depth = 8;  // bits per sample in the file
  int maxval = 255;   // Netpbm maxval (1 for PBM); 2^bit_depth − 1 for PNG
  PixelFormat pixel_format = PixelFormat::kRgba8;
};

// Throws kIo if the file cannot be read and kInput if it is not a supported image or is malformed.
AnyImage read_image(const std::string& path, const ImageLimits& limits = {});
ImageFileInfo read_image_info(const std::string& path, const ImageLimits& limits = {});

// The format that write_image picks for `path`; throws kInvalidArgument for an unknown extension.
ImageFileFormat format_for_path(const std::string& path);

struct WriteOptions {
  PnmEncoding pnm_encoding = PnmEncoding::kRaw;
};

// Converts as the target needs (PPM drops alpha, PGM takes luma) and writes atomically.
void write_image(const std::string& path, const ByteImageView& image, const WriteOptions& = {});

}  // namespace facet
