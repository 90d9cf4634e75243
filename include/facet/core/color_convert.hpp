// Conversion between any two colour models by name, with validation — what `facet trace color`
// runs.
//
// The models form a tree rooted at RGB: CMY, CMYK, HSV, HLS, YIQ and linear RGB hang off RGB;
// XYZ hangs off linear RGB; xyY and L*a*b* off XYZ. A conversion walks the tree path from one
// model to the other, so XYZ → L*a*b* never detours through RGB.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "facet/core/trace.hpp"

namespace facet {

enum class ColorModel { kRgb, kLinearRgb, kCmy, kCmyk, kHsv, kHls, kYiq, kXyz, kXyy, kLab };

// Names as the CLI spells them: rgb, linear-rgb, cmy, cmyk, hsv, hls, yiq, xyz, xyy, lab.
std::string_view to_string(ColorModel model) noexcept;
std::optional<ColorModel> parse_color_model(std::string_view name) noexcept;
std::span<const ColorModel> all_color_models() noexcept;

// The components' names ("H", "S", "V") and their number.
std::span<const char* const> component_names(ColorModel model) noexcept;

// Throws kInvalidArgument, naming the model, component and value, if `values` has the wrong count,
// a non-finite value, or a value outside the model's range (RGB-like components in [0, 1], hue in
// [0, 360], L* in [0, 100], XYZ non-negative, xyY with x, y in [0, 1]).
void validate_color(ColorModel model, std::span<const double> values);

// Validates, then converts, recording every intermediate step in `trace` when given.
std::vector<double> convert_color(ColorModel from, ColorModel to, std::span<const double> values,
                                  Trace* trace = nullptr);

}  // namespace facet
