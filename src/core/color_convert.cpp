// Routing between colour models along the model tree, with validation and tracing.
#include "facet/core/color_convert.hpp"

#include <array>
#include <cmath>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/core/cie.hpp"
#include "facet/core/color_models.hpp"
#include "facet/core/error.hpp"
#include "facet/core/transfer.hpp"

namespace facet {
namespace {

constexpr std::array kModels{ColorModel::kRgb,  ColorModel::kLinearRgb, ColorModel::kCmy,
                             ColorModel::kCmyk, ColorModel::kHsv,       ColorModel::kHls,
                             ColorModel::kYiq,  ColorModel::kXyz,       ColorModel::kXyy,
                             ColorModel::kLab};

// Parent in the model tree; RGB is the root.
ColorModel parent(ColorModel m) noexcept {
  switch (m) {
    case ColorModel::kXyz:
      return ColorModel::kLinearRgb;
    case ColorModel::kXyy:
    case ColorModel::kLab:
      return ColorModel::kXyz;
    default:
      return ColorModel::kRgb;
  }
}

int depth(ColorModel m) noexcept {
  int d = 0;
  for (; m != ColorModel::kRgb; m = parent(m)) ++d;
  return d;
}

using Values = std::vector<double>;
glm::dvec3 v3(const Values& v) {
  return {v[0], v[1], v[2]};
}
Values from3(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}

// One edge of the tree, upward: child model → its parent.
Values up(ColorModel m, const Values& v, Trace* t) {
  switch (m) {
    case ColorModel::kLinearRgb: {
      const glm::dvec3 c{srgb_encode(v[0]), srgb_encode(v[1]), srgb_encode(v[2])};
      trace_step(t, "encode", "sRGB curve: 12.92 v below 0.0031308, else 1.055 v^(1/2.4) - 0.055",
                 {{"R", c.r}, {"G", c.g}, {"B", c.b}});
      return from3(c);
    }
    case ColorModel::kCmy:
      return from3(cmy_to_rgb(v3(v), t));
    case ColorModel::kCmyk:
      return from3(cmyk_to_rgb({v[0], v[1], v[2], v[3]}, t));
    case ColorModel::kHsv:
      return from3(hsv_to_rgb(v3(v), t));
    case ColorModel::kHls:
      return from3(hls_to_rgb(v3(v), t));
    case ColorModel::kYiq:
      return from3(yiq_to_rgb(v3(v), t));
    case ColorModel::kXyz:
      return from3(xyz_to_linear_rgb(v3(v), t));
    case ColorModel::kXyy:
      return from3(xyY_to_xyz(v3(v), t));
    case ColorModel::kLab:
      return from3(lab_to_xyz(v3(v), t));
    case ColorModel::kRgb:
      break;
  }
  return v;
}

// One edge downward: the parent of `m` → m.
Values down(ColorModel m, const Values& v, Trace* t) {
  switch (m) {
    case ColorModel::kLinearRgb: {
      const glm::dvec3 c{srgb_decode(v[0]), srgb_decode(v[1]), srgb_decode(v[2])};
      trace_step(t, "decode", "sRGB curve: v / 12.92 below 0.04045, else ((v + 0.055) / 1.055)^2.4",
                 {{"R", c.r}, {"G", c.g}, {"B", c.b}});
      return from3(c);
    }
    case ColorModel::kCmy:
      return from3(rgb_to_cmy(v3(v), t));
    case ColorModel::kCmyk: {
      const glm::dvec4 c = rgb_to_cmyk(v3(v), t);
      return {c.x, c.y, c.z, c.w};
    }
    case ColorModel::kHsv:
      return from3(rgb_to_hsv(v3(v), t));
    case ColorModel::kHls:
      return from3(rgb_to_hls(v3(v), t));
    case ColorModel::kYiq:
      return from3(rgb_to_yiq(v3(v), t));
    case ColorModel::kXyz:
      return from3(linear_rgb_to_xyz(v3(v), t));
    case ColorModel::kXyy:
      return from3(xyz_to_xyY(v3(v), t));
    case ColorModel::kLab:
      return from3(xyz_to_lab(v3(v), t));
    case ColorModel::kRgb:
      break;
  }
  return v;
}

// Values computed by another conversion may overshoot a bound by rounding error; that much slack
// is accepted so that any model's output is a valid input.
constexpr double kRangeSlack = 1e-9;

void check_range(ColorModel model, int i, double v, double lo, double hi) {
  if (v < lo - kRangeSlack || v > hi + kRangeSlack) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat(to_string(model), " component ", component_names(model)[i], " = ",
                        format_number(v), ": must be in [", lo, ", ", hi, "]"));
  }
}

}  // namespace

std::string_view to_string(ColorModel model) noexcept {
  switch (model) {
    case ColorModel::kRgb:
      return "rgb";
    case ColorModel::kLinearRgb:
      return "linear-rgb";
    case ColorModel::kCmy:
      return "cmy";
    case ColorModel::kCmyk:
      return "cmyk";
    case ColorModel::kHsv:
      return "hsv";
    case ColorModel::kHls:
      return "hls";
    case ColorModel::kYiq:
      return "yiq";
    case ColorModel::kXyz:
      return "xyz";
    case ColorModel::kXyy:
      return "xyy";
    case ColorModel::kLab:
      return "lab";
  }
  return "unknown";
}

std::optional<ColorModel> parse_color_model(std::string_view name) noexcept {
  for (ColorModel m : kModels) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

std::span<const ColorModel> all_color_models() noexcept {
  return kModels;
}

std::span<const char* const> component_names(ColorModel model) noexcept {
  static const char* const kRgbNames[] = {"R", "G", "B"};
  static const char* const kCmyNames[] = {"C", "M", "Y"};
  static const char* const kCmykNames[] = {"C", "M", "Y", "K"};
  static const char* const kHsvNames[] = {"H", "S", "V"};
  static const char* const kHlsNames[] = {"H", "L", "S"};
  static const char* const kYiqNames[] = {"Y", "I", "Q"};
  static const char* const kXyzNames[] = {"X", "Y", "Z"};
  static const char* const kXyyNames[] = {"x", "y", "Y"};
  static const char* const kLabNames[] = {"L", "a", "b"};
  switch (model) {
    case ColorModel::kRgb:
    case ColorModel::kLinearRgb:
      return kRgbNames;
    case ColorModel::kCmy:
      return kCmyNames;
    case ColorModel::kCmyk:
      return kCmykNames;
    case ColorModel::kHsv:
      return kHsvNames;
    case ColorModel::kHls:
      return kHlsNames;
    case ColorModel::kYiq:
      return kYiqNames;
    case ColorModel::kXyz:
      return kXyzNames;
    case ColorModel::kXyy:
      return kXyyNames;
    case ColorModel::kLab:
      return kLabNames;
  }
  return {};
}

void validate_color(ColorModel model, std::span<const double> values) {
  const auto names = component_names(model);
  if (values.size() != names.size()) {
    throw Error(ErrorKind::kInvalidArgument, str_cat(to_string(model), " takes ", names.size(),
                                                     " components, got ", values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error(ErrorKind::kInvalidArgument, str_cat(to_string(model), " component ", names[i],
                                                       " = ", values[i], ": must be finite"));
    }
  }
  const int n = static_cast<int>(values.size());
  switch (model) {
    case ColorModel::kRgb:
    case ColorModel::kLinearRgb:
    case ColorModel::kCmy:
    case ColorModel::kCmyk:
      for (int i = 0; i < n; ++i) check_range(model, i, values[i], 0, 1);
      break;
    case ColorModel::kHsv:
    case ColorModel::kHls:
      check_range(model, 0, values[0], 0, 360);
      check_range(model, 1, values[1], 0, 1);
      check_range(model, 2, values[2], 0, 1);
      break;
    case ColorModel::kYiq:
      // The NTSC matrix maps the unit cube to Y ∈ [0,1], |I| ≤ 0.596, |Q| ≤ 0.523.
      check_range(model, 0, values[0], 0, 1);
      check_range(model, 1, values[1], -0.596, 0.596);
      check_range(model, 2, values[2], -0.523, 0.523);
      break;
    case ColorModel::kXyz:
      for (int i = 0; i < n; ++i) check_range(model, i, values[i], 0, 2);
      break;
    case ColorModel::kXyy:
      check_range(model, 0, values[0], 0, 1);
      check_range(model, 1, values[1], 0, 1);
      check_range(model, 2, values[2], 0, 2);
      break;
    case ColorModel::kLab:
      check_range(model, 0, values[0], 0, 100);
      check_range(model, 1, values[1], -200, 200);
      check_range(model, 2, values[2], -200, 200);
      break;
  }
}

std::vector<double> convert_color(ColorModel from, ColorModel to, std::span<const double> values,
                                  Trace* trace) {
  validate_color(from, values);
  Values v(values.begin(), values.end());
  // Climb from both ends to the lowest common ancestor, then descend to `to`.
  ColorModel a = from, b = to;
  std::vector<ColorModel> descent;
  int da = depth(a), db = depth(b);
  for (; da > db; --da) {
    v = up(a, v, trace);
    a = parent(a);
  }
  for (; db > da; --db) {
    descent.push_back(b);
    b = parent(b);
  }
  while (a != b) {
    v = up(a, v, trace);
    a = parent(a);
    descent.push_back(b);
    b = parent(b);
  }
  for (auto it = descent.rbegin(); it != descent.rend(); ++it) v = down(*it, v, trace);
  return v;
}

}  // namespace facet
