// Construction and validation of line patterns.
#include "facet/raster/line_pattern.hpp"

#include <string>

#include "facet/core/error.hpp"

namespace facet::raster {

LinePattern LinePattern::mask(std::string_view bits) {
  if (bits.empty() || bits.size() > 4096) {
    throw_invalid_argument("line pattern", std::string(bits), "needs 1 to 4096 characters");
  }
  LinePattern p;
  for (char c : bits) {
    if (c != '0' && c != '1') {
      throw_invalid_argument("line pattern", std::string(bits), "may hold only 0 and 1");
    }
    p.bits_.push_back(c == '1');
  }
  return p;
}

LinePattern LinePattern::dashes(std::span<const int> on_off) {
  if (on_off.empty() || on_off.size() % 2 != 0) {
    throw_invalid_argument("dash lengths", on_off.size(),
                           "need an even, non-zero count (on, off, ...)");
  }
  std::string bits;
  for (std::size_t i = 0; i < on_off.size(); ++i) {
    if (on_off[i] < 1 || bits.size() + static_cast<std::size_t>(on_off[i]) > 4096) {
      throw_invalid_argument("dash length", on_off[i],
                             "must be positive, 4096 pixels in all at most");
    }
    bits.append(static_cast<std::size_t>(on_off[i]), i % 2 == 0 ? '1' : '0');
  }
  return mask(bits);
}

std::vector<int> LinePattern::runs() const {
  std::vector<int> runs;
  bool value = true;
  int length = 0;
  for (bool bit : bits_) {
    if (bit != value) {
      runs.push_back(length);
      value = bit;
      length = 0;
    }
    ++length;
  }
  if (!bits_.empty()) runs.push_back(length);
  if (runs.size() % 2 != 0) runs.push_back(0);
  return runs;
}

}  // namespace facet::raster
