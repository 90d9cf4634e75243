// Netpbm images: PPM (P3 plain, P6 raw) read and write, PGM (P2, P5) read and write, PBM (P1, P4)
// read.
//
// Headers may hold `#` comments anywhere and any whitespace between fields; maxval may be 1 to
// 65535 (two bytes per sample, big-endian, above 255) and samples are rescaled to 8 bits by
// round(v·255/maxval). PBM's 1 is black. Rows are flipped here so that row 0 is the bottom.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "facet/core/any_image.hpp"
#include "facet/core/image_limits.hpp"

namespace facet {

enum class PnmEncoding { kRaw, kPlain };  // binary (P5, P6) or ASCII (P2, P3)

// True if `bytes` start with a Netpbm magic number P1 to P6.
bool is_pnm(std::span<const std::uint8_t> bytes) noexcept;

// What a PNM header says, without decoding the raster.
struct PnmHeader {
  char magic = 0;  // '1' to '6'
  int width = 0;
  int height = 0;
  int maxval = 1;  // 1 for PBM
};

// `name` is used in error messages, which give the header line where the problem is. Throws
// kInput on malformed, truncated or oversized data. Yields gray8 for PBM/PGM and rgb8 for PPM.
PnmHeader decode_pnm_header(std::span<const std::uint8_t> bytes, const std::string& name,
                            const ImageLimits& limits = {});
AnyImage decode_pnm(std::span<const std::uint8_t> bytes, const std::string& name,
                    const ImageLimits& limits = {});

// gray8 is written as PGM (P5/P2), rgb8 and rgba8 as PPM (P6/P3, alpha dropped); maxval 255.
std::vector<std::uint8_t> encode_pnm(const ByteImageView& image,
                                     PnmEncoding encoding = PnmEncoding::kRaw);

AnyImage read_pnm(const std::string& path, const ImageLimits& limits = {});
void write_pnm(const std::string& path, const ByteImageView& image,
               PnmEncoding encoding = PnmEncoding::kRaw);

}  // namespace facet
