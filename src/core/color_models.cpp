// RGB ↔ CMY, CMYK, HSV, HLS, YIQ (Foley et al. §13.3; Smith 1978 for the hexcones).
#include "facet/core/color_models.hpp"

#include <algorithm>
#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace facet {
namespace {

double wrap_degrees(double h) noexcept {
  h = std::fmod(h, 360.0);
  return h < 0 ? h + 360.0 : h;
}

// The hue shared by HSV and HLS: which component is largest picks the sector of the hexagon,
// and the other two place the colour within its 120° span.
double hexcone_hue(const glm::dvec3& c, double max, double delta, Trace* trace) {
  if (delta == 0) {
    trace_step(trace, "hue", "delta = 0: the colour is a grey, hue is undefined; H = 0",
               {{"H", 0}});
    return 0;
  }
  double h;
  if (c.r == max) {
    h = 60.0 * ((c.g - c.b) / delta);
    trace_step(trace, "sector",
               "R is the maximum: between yellow and magenta, H = 60 * (G - B) / delta",
               {{"H", h}});
  } else if (c.g == max) {
    h = 60.0 * (2.0 + (c.b - c.r) / delta);
    trace_step(trace, "sector",
               "G is the maximum: between cyan and yellow, H = 60 * (2 + (B - R) / delta)",
               {{"H", h}});
  } else {
    h = 60.0 * (4.0 + (c.r - c.g) / delta);
    trace_step(trace, "sector",
               "B is the maximum: between magenta and cyan, H = 60 * (4 + (R - G) / delta)",
               {{"H", h}});
  }
  if (h < 0) {
    h += 360.0;
    trace_step(trace, "wrap", "H < 0, so add 360", {{"H", h}});
  }
  return h;
}

void record_extremes(Trace* trace, double max, double min) {
  trace_step(trace, "max", "largest of R, G, B", {{"max", max}});
  trace_step(trace, "min", "smallest of R, G, B", {{"min", min}});
  trace_step(trace, "delta", "delta = max - min", {{"delta", max - min}});
}

// glm takes matrices column by column; the texts print them row by row.
constexpr glm::dmat3 from_rows(double a, double b, double c, double d, double e, double f, double g,
                               double h, double i) {
  return glm::dmat3(a, d, g, b, e, h, c, f, i);
}

const glm::dmat3& rgb_to_yiq_matrix() {
  static const glm::dmat3 m = from_rows(0.299, 0.587, 0.114,    //
                                        0.596, -0.275, -0.321,  //
                                        0.212, -0.523, 0.311);
  return m;
}

}  // namespace

glm::dvec3 rgb_to_cmy(const glm::dvec3& rgb, Trace* trace) {
  const glm::dvec3 cmy = 1.0 - rgb;
  trace_step(trace, "cmy", "[C M Y] = [1 1 1] - [R G B]",
             {{"C", cmy.x}, {"M", cmy.y}, {"Y", cmy.z}});
  return cmy;
}

glm::dvec3 cmy_to_rgb(const glm::dvec3& cmy, Trace* trace) {
  const glm::dvec3 rgb = 1.0 - cmy;
  trace_step(trace, "rgb", "[R G B] = [1 1 1] - [C M Y]",
             {{"R", rgb.x}, {"G", rgb.y}, {"B", rgb.z}});
  return rgb;
}

glm::dvec4 rgb_to_cmyk(const glm::dvec3& rgb, Trace* trace) {
  const glm::dvec3 cmy = rgb_to_cmy(rgb, trace);
  const double k = std::min({cmy.x, cmy.y, cmy.z});
  trace_step(trace, "K", "black generation: K = min(C, M, Y)", {{"K", k}});
  if (k >= 1.0) {
    trace_step(trace, "black", "K = 1: pure black, C = M = Y = 0", {});
    return {0, 0, 0, 1};
  }
  const glm::dvec3 c = (cmy - k) / (1.0 - k);
  trace_step(trace, "undercolour removal", "C' = (C - K) / (1 - K), likewise M' and Y'",
             {{"C", c.x}, {"M", c.y}, {"Y", c.z}, {"K", k}});
  return {c, k};
}

glm::dvec3 cmyk_to_rgb(const glm::dvec4& cmyk, Trace* trace) {
  const glm::dvec3 rgb = (1.0 - glm::dvec3(cmyk)) * (1.0 - cmyk.w);
  trace_step(trace, "rgb", "R = (1 - C)(1 - K), G = (1 - M)(1 - K), B = (1 - Y)(1 - K)",
             {{"R", rgb.x}, {"G", rgb.y}, {"B", rgb.z}});
  return rgb;
}

glm::dvec3 rgb_to_hsv(const glm::dvec3& rgb, Trace* trace) {
  const double max = std::max({rgb.r, rgb.g, rgb.b});
  const double min = std::min({rgb.r, rgb.g, rgb.b});
  const double delta = max - min;
  record_extremes(trace, max, min);
  const double v = max;
  trace_step(trace, "V", "V = max", {{"V", v}});
  const double s = max > 0 ? delta / max : 0;
  trace_step(trace, "S", max > 0 ? "S = delta / max" : "max = 0 (black): S = 0", {{"S", s}});
  const double h = hexcone_hue(rgb, max, delta, trace);
  return {h, s, v};
}

glm::dvec3 hsv_to_rgb(const glm::dvec3& hsv, Trace* trace) {
  const double s = hsv.y, v = hsv.z;
  if (s == 0) {
    trace_step(trace, "grey", "S = 0: R = G = B = V", {{"R", v}, {"G", v}, {"B", v}});
    return {v, v, v};
  }
  const double h = wrap_degrees(hsv.x) / 60.0;
  const int i = std::min(5, static_cast<int>(std::floor(h)));
  const double f = h - i;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  trace_step(trace, "sector", "i = floor(H / 60), f = H / 60 - i", {{"i", double(i)}, {"f", f}});
  trace_step(trace, "pqt", "p = V(1 - S), q = V(1 - S f), t = V(1 - S(1 - f))",
             {{"p", p}, {"q", q}, {"t", t}});
  glm::dvec3 rgb;
  switch (i) {
    case 0:
      rgb = {v, t, p};
      break;
    case 1:
      rgb = {q, v, p};
      break;
    case 2:
      rgb = {p, v, t};
      break;
    case 3:
      rgb = {p, q, v};
      break;
    case 4:
      rgb = {t, p, v};
      break;
    default:
      rgb = {v, p, q};
      break;
  }
  static const char* const kPick[6] = {
      "sector 0 gives (R, G, B) = (V, t, p)", "sector 1 gives (R, G, B) = (q, V, p)",
      "sector 2 gives (R, G, B) = (p, V, t)", "sector 3 gives (R, G, B) = (p, q, V)",
      "sector 4 gives (R, G, B) = (t, p, V)", "sector 5 gives (R, G, B) = (V, p, q)"};
  trace_step(trace, "rgb", kPick[i], {{"R", rgb.r}, {"G", rgb.g}, {"B", rgb.b}});
  return rgb;
}

glm::dvec3 rgb_to_hls(const glm::dvec3& rgb, Trace* trace) {
  const double max = std::max({rgb.r, rgb.g, rgb.b});
  const double min = std::min({rgb.r, rgb.g, rgb.b});
  const double delta = max - min;
  record_extremes(trace, max, min);
  const double l = (max + min) / 2;
  trace_step(trace, "L", "L = (max + min) / 2", {{"L", l}});
  if (delta == 0) {
    trace_step(trace, "S", "delta = 0 (a grey): S = 0, H undefined (0)", {{"S", 0}, {"H", 0}});
    return {0, l, 0};
  }
  const double s = l <= 0.5 ? delta / (max + min) : delta / (2 - max - min);
  trace_step(
      trace, "S",
      l <= 0.5 ? "L <= 0.5: S = delta / (max + min)" : "L > 0.5: S = delta / (2 - max - min)",
      {{"S", s}});
  const double h = hexcone_hue(rgb, max, delta, trace);
  return {h, l, s};
}

glm::dvec3 hls_to_rgb(const glm::dvec3& hls, Trace* trace) {
  const double h = hls.x, l = hls.y, s = hls.z;
  if (s == 0) {
    trace_step(trace, "grey", "S = 0: R = G = B = L", {{"R", l}, {"G", l}, {"B", l}});
    return {l, l, l};
  }
  const double m2 = l <= 0.5 ? l * (1 + s) : l + s - l * s;
  const double m1 = 2 * l - m2;
  trace_step(trace, "m2", l <= 0.5 ? "L <= 0.5: m2 = L(1 + S)" : "L > 0.5: m2 = L + S - L S",
             {{"m2", m2}});
  trace_step(trace, "m1", "m1 = 2L - m2", {{"m1", m1}});
  // Each component reads the same trapezoid profile at a hue offset by 120°.
  auto value = [&](double hue) {
    hue = wrap_degrees(hue);
    if (hue < 60) return m1 + (m2 - m1) * hue / 60;
    if (hue < 180) return m2;
    if (hue < 240) return m1 + (m2 - m1) * (240 - hue) / 60;
    return m1;
  };
  const glm::dvec3 rgb{value(h + 120), value(h), value(h - 120)};
  trace_step(trace, "rgb",
             "R = value(m1, m2, H + 120), G = value(m1, m2, H), B = value(m1, m2, H - 120)",
             {{"R", rgb.r}, {"G", rgb.g}, {"B", rgb.b}});
  return rgb;
}

glm::dvec3 rgb_to_yiq(const glm::dvec3& rgb, Trace* trace) {
  const glm::dvec3 yiq = rgb_to_yiq_matrix() * rgb;
  trace_step(
      trace, "yiq",
      "Y = 0.299R + 0.587G + 0.114B, I = 0.596R - 0.275G - 0.321B, Q = 0.212R - 0.523G + 0.311B",
      {{"Y", yiq.x}, {"I", yiq.y}, {"Q", yiq.z}});
  return yiq;
}

glm::dvec3 yiq_to_rgb(const glm::dvec3& yiq, Trace* trace) {
  static const glm::dmat3 inverse = glm::inverse(rgb_to_yiq_matrix());
  const glm::dvec3 rgb = inverse * yiq;
  trace_step(trace, "rgb", "[R G B] = M_YIQ^-1 [Y I Q] (the inverse of the NTSC matrix)",
             {{"R", rgb.r}, {"G", rgb.g}, {"B", rgb.b}});
  return rgb;
}

}  // namespace facet
