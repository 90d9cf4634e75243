// Netpbm (PBM, PGM, PPM) parsing and writing. The parser is a cursor over the bytes that knows
// its line number, so every error names the file, the line and the problem.
#include "facet/core/pnm.hpp"

#include <string_view>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"

namespace facet {
namespace {

bool is_space(std::uint8_t c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}
bool is_digit(std::uint8_t c) noexcept {
  return c >= '0' && c <= '9';
}

class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> bytes, const std::string& name)
      : bytes_(bytes), name_(name) {}

  [[noreturn]] void fail(std::string_view why) const {
    throw Error(ErrorKind::kInput, str_cat(name_, ":", line_, ": ", why));
  }

  bool at_end() const noexcept { return pos_ >= bytes_.size(); }
  std::size_t remaining() const noexcept { return bytes_.size() - pos_; }
  const std::uint8_t* here() const noexcept { return bytes_.data() + pos_; }
  void advance(std::size_t n) noexcept { pos_ += n; }

  std::uint8_t take() noexcept {
    const std::uint8_t c = bytes_[pos_++];
    if (c == '\n') ++line_;
    return c;
  }

  // Skips whitespace and `#` comments (which run to the end of the line).
  void skip_space_and_comments() noexcept {
    while (!at_end()) {
      const std::uint8_t c = bytes_[pos_];
      if (c == '#') {
        while (!at_end() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') take();
      } else if (is_space(c)) {
        take();
      } else {
        return;
      }
    }
  }

  // Reads an unsigned decimal no larger than `max`, naming `what` in any error.
  int number(std::string_view what, int max) {
    skip_space_and_comments();
    if (at_end()) fail(str_cat("file ends before the ", what));
    if (!is_digit(bytes_[pos_])) {
      fail(str_cat("expected the ", what, " (a decimal number), found '",
                   static_cast<char>(bytes_[pos_]), "'"));
    }
    long value = 0;
    while (!at_end() && is_digit(bytes_[pos_])) {
      value = value * 10 + (take() - '0');
      if (value > max) fail(str_cat(what, " is larger than ", max));
    }
    if (!at_end() && !is_space(bytes_[pos_]) && bytes_[pos_] != '#') {
      fail(
          str_cat("unexpected character '", static_cast<char>(bytes_[pos_]), "' after the ", what));
    }
    return static_cast<int>(value);
  }

  // The single whitespace character that ends the header of a raw (binary) file. A comment may
  // stand before it; its line end is then the separator.
  void end_of_raw_header() {
    if (at_end()) fail("file ends before the pixel data");
    if (bytes_[pos_] == '#') {
      skip_space_and_comments();  // only a comment and its newline are skipped here
      return;
    }
    take();
  }

  int line() const noexcept { return line_; }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

bool is_plain(char magic) noexcept {
  return magic <= '3';
}
bool is_bitmap(char magic) noexcept {
  return magic == '1' || magic == '4';
}
int channels_of(char magic) noexcept {
  return magic == '3' || magic == '6' ? 3 : 1;
}

PnmHeader parse_header(Cursor& in, const ImageLimits& limits) {
  if (in.remaining() < 2 || in.here()[0] != 'P' || in.here()[1] < '1' || in.here()[1] > '6') {
    in.fail("not a Netpbm file (expected magic number P1 to P6)");
  }
  PnmHeader header;
  header.magic = static_cast<char>(in.here()[1]);
  in.advance(2);
  if (!in.at_end() && !is_space(*in.here()) && *in.here() != '#') {
    in.fail("magic number must be followed by whitespace");
  }
  header.width = in.number("width", 1 << 30);
  header.height = in.number("height", 1 << 30);
  try {
    check_image_size(header.width, header.height, limits, "image");
  } catch (const Error& e) {
    in.fail(e.what());
  }
  if (!is_bitmap(header.magic)) {
    header.maxval = in.number("maxval", 65536);
    if (header.maxval < 1 || header.maxval > 65535) {
      in.fail(str_cat("maxval ", header.maxval, " is outside 1..65535"));
    }
  }
  return header;
}

// Rescales a sample from 0..maxval to 0..255 with rounding.
std::uint8_t scale(unsigned v, unsigned maxval) noexcept {
  return static_cast<std::uint8_t>((v * 255u + maxval / 2) / maxval);
}

// Decodes the raster into `image`, whose rows are bottom-up: file row r is image row h-1-r.
template <typename Image>
void read_raster(Cursor& in, const PnmHeader& h, Image& image) {
  const int channels = channels_of(h.magic);
  auto store = [&](int x, int file_row, int c, std::uint8_t v) {
    auto& p = image(x, h.height - 1 - file_row);
    if constexpr (std::is_same_v<typename Image::Pixel, Rgb8>) {
      (c == 0 ? p.r : c == 1 ? p.g : p.b) = v;
    } else {
      p = v;
    }
  };
  const std::size_t samples = std::size_t(h.width) * h.height * channels;

  if (is_plain(h.magic)) {
    std::size_t n = 0;
    for (int r = 0; r < h.height; ++r) {
      for (int x = 0; x < h.width; ++x) {
        for (int c = 0; c < channels; ++c, ++n) {
          if (h.magic == '1') {
            // PBM plain samples are single digits and need no separator: "0110" is four pixels.
            in.skip_space_and_comments();
            if (in.at_end())
              in.fail(str_cat("truncated: expected ", samples, " pixels, found ", n));
            const std::uint8_t d = in.take();
            if (d != '0' && d != '1') {
              in.fail(str_cat("PBM pixel must be 0 or 1, found '", static_cast<char>(d), "'"));
            }
            store(x, r, c, d == '1' ? 0 : 255);
            continue;
          }
          in.skip_space_and_comments();
          if (in.at_end()) {
            in.fail(str_cat("truncated: expected ", samples, " samples, found ", n));
          }
          const int v = in.number("sample", 65535);
          if (v > h.maxval) in.fail(str_cat("sample ", v, " exceeds maxval ", h.maxval));
          store(x, r, c, scale(static_cast<unsigned>(v), static_cast<unsigned>(h.maxval)));
        }
      }
    }
    return;
  }

  in.end_of_raw_header();
  if (h.magic == '4') {
    const std::size_t row_bytes = (std::size_t(h.width) + 7) / 8;
    const std::size_t need = row_bytes * h.height;
    if (in.remaining() < need) {
      in.fail(str_cat("truncated pixel data: expected ", need, " bytes, found ", in.remaining()));
    }
    const std::uint8_t* bits = in.here();
    for (int r = 0; r < h.height; ++r) {
      for (int x = 0; x < h.width; ++x) {
        const bool black = (bits[r * row_bytes + x / 8] >> (7 - x % 8)) & 1;
        store(x, r, 0, black ? 0 : 255);
      }
    }
    return;
  }

  const int bytes_per_sample = h.maxval > 255 ? 2 : 1;
  const std::size_t need = samples * bytes_per_sample;
  if (in.remaining() < need) {
    in.fail(str_cat("truncated pixel data: expected ", need, " bytes, found ", in.remaining()));
  }
  const std::uint8_t* p = in.here();
  const auto maxval = static_cast<unsigned>(h.maxval);
  for (int r = 0; r < h.height; ++r) {
    for (int x = 0; x < h.width; ++x) {
      for (int c = 0; c < channels; ++c) {
        unsigned v = *p++;
        if (bytes_per_sample == 2) v = (v << 8) | *p++;
        if (v > maxval) in.fail(str_cat("sample ", v, " exceeds maxval ", maxval));
        store(x, r, c, scale(v, maxval));
      }
    }
  }
}

}  // namespace

bool is_pnm(std::span<const std::uint8_t> bytes) noexcept {
  return bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6';
}

PnmHeader decode_pnm_header(std::span<const std::uint8_t> bytes, const std::string& name,
                            const ImageLimits& limits) {
  Cursor in(bytes, name);
  return parse_header(in, limits);
}

AnyImage decode_pnm(std::span<const std::uint8_t> bytes, const std::string& name,
                    const ImageLimits& limits) {
  Cursor in(bytes, name);
  const PnmHeader header = parse_header(in, limits);
  // Binary rasters are checked against the file size before anything is allocated.
  if (!is_plain(header.magic)) {
    const std::size_t samples = std::size_t(header.width) * header.height *
                                channels_of(header.magic) * (header.maxval > 255 ? 2 : 1);
    const std::size_t need =
        header.magic == '4' ? (std::size_t(header.width) + 7) / 8 * header.height : samples;
    if (in.remaining() < need + 1) {
      in.fail(str_cat("truncated pixel data: expected ", need, " bytes, found ",
                      in.remaining() > 0 ? in.remaining() - 1 : 0));
    }
  }
  if (channels_of(header.magic) == 3) {
    ImageRgb8 image(header.width, header.height, limits);
    read_raster(in, header, image);
    return image;
  }
  ImageGray8 image(header.width, header.height, limits);
  read_raster(in, header, image);
  return image;
}

std::vector<std::uint8_t> encode_pnm(const ByteImageView& image, PnmEncoding encoding) {
  const bool gray = image.format == PixelFormat::kGray8;
  const int channels = gray ? 1 : 3;
  const bool plain = encoding == PnmEncoding::kPlain;
  const char magic = gray ? (plain ? '2' : '5') : (plain ? '3' : '6');
  const std::string header = str_cat('P', magic, '\n', image.width, ' ', image.height, "\n255\n");

  std::vector<std::uint8_t> out(header.begin(), header.end());
  out.reserve(out.size() + std::size_t(image.width) * image.height * channels * (plain ? 4 : 1));
  const int stride = image.channels();
  for (int y = image.height - 1; y >= 0; --y) {  // files store the top row first
    const std::uint8_t* row = image.row(y);
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < channels; ++c) {
        const std::uint8_t v = row[x * stride + c];
        if (!plain) {
          out.push_back(v);
          continue;
        }
        // Plain files: samples separated by spaces, one image row per line.
        char digits[4];
        int n = 0;
        unsigned u = v;
        do digits[n++] = static_cast<char>('0' + u % 10);
        while ((u /= 10) != 0);
        if (x != 0 || c != 0) out.push_back(' ');
        while (n > 0) out.push_back(static_cast<std::uint8_t>(digits[--n]));
      }
    }
    if (plain) out.push_back('\n');
  }
  return out;
}

AnyImage read_pnm(const std::string& path, const ImageLimits& limits) {
  return decode_pnm(read_file(path), path, limits);
}

void write_pnm(const std::string& path, const ByteImageView& image, PnmEncoding encoding) {
  write_file_atomic(path, encode_pnm(image, encoding));
}

}  // namespace facet
