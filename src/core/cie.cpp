// CIE XYZ, xyY and L*a*b*, the sRGB matrix from its primaries, and the 1931 observer.
#include "facet/core/cie.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <glm/matrix.hpp>

namespace facet {
namespace {

glm::dvec3 xyz_at_unit_y(glm::dvec2 c) {
  return {c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y};
}

// L*a*b*'s compressive function: a cube root, with a linear segment near black (δ = 6/29).
constexpr double kDelta = 6.0 / 29.0;
double lab_f(double t) {
  return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3 * kDelta * kDelta) + 4.0 / 29.0;
}
double lab_f_inverse(double t) {
  return t > kDelta ? t * t * t : 3 * kDelta * kDelta * (t - 4.0 / 29.0);
}

// CIE 1931 2° observer: chromaticity of the spectral colours, 380 nm to 700 nm every 5 nm.
constexpr glm::dvec2 kLocus[] = {
    {0.1741, 0.0050}, {0.1740, 0.0050}, {0.1738, 0.0049}, {0.1736, 0.0049}, {0.1733, 0.0048},
    {0.1730, 0.0048}, {0.1726, 0.0048}, {0.1721, 0.0048}, {0.1714, 0.0051}, {0.1703, 0.0058},
    {0.1689, 0.0069}, {0.1669, 0.0086}, {0.1644, 0.0109}, {0.1611, 0.0138}, {0.1566, 0.0177},
    {0.1510, 0.0227}, {0.1440, 0.0297}, {0.1355, 0.0399}, {0.1241, 0.0578}, {0.1096, 0.0868},
    {0.0913, 0.1327}, {0.0687, 0.2007}, {0.0454, 0.2950}, {0.0235, 0.4127}, {0.0082, 0.5384},
    {0.0039, 0.6548}, {0.0139, 0.7502}, {0.0389, 0.8120}, {0.0743, 0.8338}, {0.1142, 0.8262},
    {0.1547, 0.8059}, {0.1929, 0.7816}, {0.2296, 0.7543}, {0.2658, 0.7243}, {0.3016, 0.6923},
    {0.3373, 0.6589}, {0.3731, 0.6245}, {0.4087, 0.5896}, {0.4441, 0.5547}, {0.4788, 0.5202},
    {0.5125, 0.4866}, {0.5448, 0.4544}, {0.5752, 0.4242}, {0.6029, 0.3965}, {0.6270, 0.3725},
    {0.6482, 0.3514}, {0.6658, 0.3340}, {0.6801, 0.3197}, {0.6915, 0.3083}, {0.7006, 0.2993},
    {0.7079, 0.2920}, {0.7140, 0.2859}, {0.7190, 0.2809}, {0.7230, 0.2770}, {0.7260, 0.2740},
    {0.7283, 0.2717}, {0.7300, 0.2700}, {0.7311, 0.2689}, {0.7320, 0.2680}, {0.7327, 0.2673},
    {0.7334, 0.2666}, {0.7340, 0.2660}, {0.7344, 0.2656}, {0.7346, 0.2654}, {0.7347, 0.2653},
};
static_assert(std::size(kLocus) == 65, "380..700 nm in 5 nm steps");

}  // namespace

glm::dvec3 xyY_to_xyz(const glm::dvec3& xyY, Trace* trace) {
  const double x = xyY.x, y = xyY.y, Y = xyY.z;
  if (y == 0) {
    trace_step(trace, "xyz", "y = 0: X = Y = Z = 0", {{"X", 0}, {"Y", 0}, {"Z", 0}});
    return {0, 0, 0};
  }
  const glm::dvec3 xyz{x * Y / y, Y, (1 - x - y) * Y / y};
  trace_step(trace, "xyz", "X = x Y / y, Z = (1 - x - y) Y / y",
             {{"X", xyz.x}, {"Y", xyz.y}, {"Z", xyz.z}});
  return xyz;
}

glm::dvec3 xyz_to_xyY(const glm::dvec3& xyz, Trace* trace) {
  const double sum = xyz.x + xyz.y + xyz.z;
  trace_step(trace, "sum", "X + Y + Z", {{"sum", sum}});
  if (sum == 0) {
    trace_step(trace, "xyY", "black: chromaticity of the white point",
               {{"x", kD65.x}, {"y", kD65.y}, {"Y", 0}});
    return {kD65.x, kD65.y, 0};
  }
  const glm::dvec3 r{xyz.x / sum, xyz.y / sum, xyz.y};
  trace_step(trace, "xyY", "x = X / sum, y = Y / sum, Y kept",
             {{"x", r.x}, {"y", r.y}, {"Y", r.z}});
  return r;
}

glm::dmat3 rgb_to_xyz_matrix(glm::dvec2 red, glm::dvec2 green, glm::dvec2 blue, glm::dvec2 white) {
  const glm::dmat3 p(xyz_at_unit_y(red), xyz_at_unit_y(green), xyz_at_unit_y(blue));
  // Scale each primary so that R = G = B = 1 lands on the white point.
  const glm::dvec3 s = glm::inverse(p) * xyz_at_unit_y(white);
  return glm::dmat3(p[0] * s.x, p[1] * s.y, p[2] * s.z);
}

const glm::dmat3& srgb_to_xyz_matrix() {
  static const glm::dmat3 m = rgb_to_xyz_matrix(kSrgbRed, kSrgbGreen, kSrgbBlue, kD65);
  return m;
}

const glm::dmat3& xyz_to_srgb_matrix() {
  static const glm::dmat3 m = glm::inverse(srgb_to_xyz_matrix());
  return m;
}

glm::dvec3 d65_white_xyz() {
  return xyz_at_unit_y(kD65);
}

glm::dvec3 linear_rgb_to_xyz(const glm::dvec3& rgb, Trace* trace) {
  const glm::dvec3 xyz = srgb_to_xyz_matrix() * rgb;
  if (trace) {
    const glm::dmat3& m = srgb_to_xyz_matrix();
    trace_step(trace, "matrix", "M from the sRGB primaries and D65: row X",
               {{"m11", m[0][0]}, {"m12", m[1][0]}, {"m13", m[2][0]}});
    trace_step(trace, "matrix", "row Y", {{"m21", m[0][1]}, {"m22", m[1][1]}, {"m23", m[2][1]}});
    trace_step(trace, "matrix", "row Z", {{"m31", m[0][2]}, {"m32", m[1][2]}, {"m33", m[2][2]}});
  }
  trace_step(trace, "xyz", "[X Y Z] = M [R G B] (linear)",
             {{"X", xyz.x}, {"Y", xyz.y}, {"Z", xyz.z}});
  return xyz;
}

glm::dvec3 xyz_to_linear_rgb(const glm::dvec3& xyz, Trace* trace) {
  const glm::dvec3 rgb = xyz_to_srgb_matrix() * xyz;
  trace_step(trace, "linear rgb", "[R G B] = M^-1 [X Y Z]",
             {{"R", rgb.r}, {"G", rgb.g}, {"B", rgb.b}});
  return rgb;
}

glm::dvec3 xyz_to_lab(const glm::dvec3& xyz, Trace* trace) {
  const glm::dvec3 w = d65_white_xyz();
  const double fx = lab_f(xyz.x / w.x), fy = lab_f(xyz.y / w.y), fz = lab_f(xyz.z / w.z);
  trace_step(trace, "f",
             "f(t) = t^(1/3) above (6/29)^3, else t / (3 (6/29)^2) + 4/29, of X/Xn, Y/Yn, Z/Zn",
             {{"fx", fx}, {"fy", fy}, {"fz", fz}});
  const glm::dvec3 lab{116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
  trace_step(trace, "lab", "L* = 116 fy - 16, a* = 500 (fx - fy), b* = 200 (fy - fz)",
             {{"L", lab.x}, {"a", lab.y}, {"b", lab.z}});
  return lab;
}

glm::dvec3 lab_to_xyz(const glm::dvec3& lab, Trace* trace) {
  const double fy = (lab.x + 16) / 116, fx = fy + lab.y / 500, fz = fy - lab.z / 200;
  trace_step(trace, "f", "fy = (L* + 16) / 116, fx = fy + a*/500, fz = fy - b*/200",
             {{"fx", fx}, {"fy", fy}, {"fz", fz}});
  const glm::dvec3 w = d65_white_xyz();
  const glm::dvec3 xyz{w.x * lab_f_inverse(fx), w.y * lab_f_inverse(fy), w.z * lab_f_inverse(fz)};
  trace_step(trace, "xyz", "X = Xn f^-1(fx), Y = Yn f^-1(fy), Z = Zn f^-1(fz)",
             {{"X", xyz.x}, {"Y", xyz.y}, {"Z", xyz.z}});
  return xyz;
}

glm::dvec2 spectral_locus(double nm) noexcept {
  const double t = std::clamp((nm - kSpectralLocusFirstNm) / 5.0, 0.0, 64.0);
  const int i = std::min(63, static_cast<int>(t));
  const double f = t - i;
  return kLocus[i] * (1.0 - f) + kLocus[i + 1] * f;
}

bool inside_spectral_locus(glm::dvec2 p) noexcept {
  bool inside = false;
  glm::dvec2 a = kLocus[std::size(kLocus) - 1];  // the line of purples closes the polygon
  for (const glm::dvec2& b : kLocus) {
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
    a = b;
  }
  return inside;
}

}  // namespace facet
