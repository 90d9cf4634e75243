// PNG decoding and encoding through libpng's simplified API.
//
// Decoding yields rgb8, rgba8 or gray8 (gray with alpha and palettes with transparency become
// rgba8; 16-bit files are scaled to 8 bits). Rows are flipped here so that row 0 is the bottom.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "facet/core/any_image.hpp"
#include "facet/core/image_limits.hpp"

namespace facet {

// True if `bytes` start with the PNG signature.
bool is_png(std::span<const std::uint8_t> bytes) noexcept;

// `name` is used in error messages (normally the file path). Throws kInput on a malformed,
// truncated or oversized stream.
AnyImage decode_png(std::span<const std::uint8_t> bytes, const std::string& name,
                    const ImageLimits& limits = {});
std::vector<std::uint8_t> encode_png(const ByteImageView& image);

AnyImage read_png(const std::string& path, const ImageLimits& limits = {});
void write_png(const std::string& path, const ByteImageView& image);

}  // namespace facet
