// Line styles as pixel patterns: a mask such as "11100110011" repeated along the line (1 = draw),
// or on/off run lengths (dashed 6 on 3 off, dotted 1 on 2 off, dot-dashed …). The pattern's phase
// is counted in plotted pixels and carries over from one segment of a polyline to the next.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace facet::raster {

class LinePattern {
 public:
  LinePattern() = default;  // solid

  // Throws kInvalidArgument for an empty mask, a character other than 0 and 1, or more than 4096.
  static LinePattern mask(std::string_view bits);
  // Alternating on and off lengths, starting with on; an even number of positive lengths.
  static LinePattern dashes(std::span<const int> on_off);
  static LinePattern dashed() { return mask("111111000"); }
  static LinePattern dotted() { return mask("100"); }
  static LinePattern dot_dashed() { return mask("11111100100"); }

  bool solid() const noexcept { return bits_.empty(); }
  // Whether the pixel at position `index` along the pattern is drawn.
  bool on(std::int64_t index) const noexcept {
    return bits_.empty() ||
           bits_[static_cast<std::size_t>(index % static_cast<std::int64_t>(bits_.size()))];
  }
  std::size_t period() const noexcept { return bits_.empty() ? 1 : bits_.size(); }
  // The pattern as alternating on/off run lengths starting with an on run (empty when solid),
  // the form in which thick lines use it as dashes. A mask starting with 0 becomes runs with
  // a leading on run of 0.
  std::vector<int> runs() const;

 private:
  std::vector<bool> bits_;
};

}  // namespace facet::raster
