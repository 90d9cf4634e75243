// The accumulation buffer's operations.
#include "facet/pipeline/accumulation_buffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "facet/core/error.hpp"
#include "facet/core/image_limits.hpp"

namespace facet::pipeline {

namespace {

struct Rect {
  int x0, y0, x1, y1;
};

Rect region(int width, int height, const std::optional<ScissorRect>& scissor) {
  if (!scissor) return {0, 0, width, height};
  return {std::clamp(scissor->x, 0, width), std::clamp(scissor->y, 0, height),
          std::clamp(scissor->x + scissor->width, 0, width),
          std::clamp(scissor->y + scissor->height, 0, height)};
}

}  // namespace

AccumulationBuffer::AccumulationBuffer(int width, int height, int bits)
    : width_(width), height_(height) {
  check_image_size(width, height, {}, "accumulation buffer");
  if (bits != 0 && (bits < 2 || bits > 32))
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("accumulation buffer: ", bits, " bits (expected 0 or 2 to 32)"));
  if (bits != 0) scale_ = std::ldexp(1.0, bits - 1) - 1;
  values_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::dvec4(0));
}

glm::dvec4 AccumulationBuffer::kept(const glm::dvec4& v) const noexcept {
  if (scale_ == 0) return v;
  glm::dvec4 out;
  for (int k = 0; k < 4; ++k) {
    // Towards zero; a value a rounding error from a multiple is that multiple (so that what
    // the buffer keeps, it keeps).
    const double n = v[k] * scale_;
    const double whole = std::round(n);
    out[k] = (std::abs(n - whole) < 1e-6 ? whole : std::trunc(n)) / scale_;
  }
  return out;
}

void AccumulationBuffer::clear(glm::dvec4 color, const std::optional<ScissorRect>& scissor) {
  color = kept(color);
  const Rect r = region(width_, height_, scissor);
  for (int y = r.y0; y < r.y1; ++y)
    std::fill_n(values_.begin() + static_cast<std::ptrdiff_t>(y) * width_ + r.x0, r.x1 - r.x0,
                color);
}

void AccumulationBuffer::apply(AccumOp op, float value, Framebuffer& fb, const RenderState& state) {
  if (fb.width() != width_ || fb.height() != height_)
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("accumulation buffer: ", width_, "x", height_, " against a framebuffer of ",
                        fb.width(), "x", fb.height()));
  const Rect r = region(width_, height_, state.scissor);
  if (r.x1 <= r.x0 || r.y1 <= r.y0) return;
  const double v = value;
  if (op == AccumOp::kAdd || op == AccumOp::kMult) {
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        glm::dvec4& a = values_[static_cast<std::size_t>(y) * width_ + x];
        a = op == AccumOp::kAdd ? a + kept(glm::dvec4(v)) : kept(a * v);
      }
    return;
  }
  if (op == AccumOp::kAccum || op == AccumOp::kLoad) {
    const ImageRgbaF32 c = fb.read_pixels_f32(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        glm::dvec4& a = values_[static_cast<std::size_t>(y) * width_ + x];
        const glm::dvec4 term = kept(v * glm::dvec4(c.at(x - r.x0, y - r.y0)));
        a = op == AccumOp::kAccum ? a + term : term;
      }
    return;
  }
  // RETURN: value·A into every sample of attachment 0, through the colour mask.
  const std::array<bool, 4>& mask = state.color_mask;
  const bool f32 = fb.color_format(0) == ColorFormat::kRgba32F;
  if (f32 && fb.samples() > 1)
    throw Error(ErrorKind::kInvalidArgument,
                "accumulation buffer: RETURN into a multisampled float framebuffer");
  for (int s = 0; s < fb.samples(); ++s)
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        const glm::vec4 out(v * values_[static_cast<std::size_t>(y) * width_ + x]);
        if (f32) {
          glm::vec4& p = fb.color_f32().at(x, y);
          for (int k = 0; k < 4; ++k)
            if (mask[static_cast<std::size_t>(k)]) p[k] = std::clamp(out[k], 0.0f, 1.0f);
        } else {
          Rgba8& p = fb.samples() == 1 ? fb.color().at(x, y) : fb.color_sample(s).at(x, y);
          const Rgba8 q = to_rgba8(out);
          if (mask[0]) p.r = q.r;
          if (mask[1]) p.g = q.g;
          if (mask[2]) p.b = q.b;
          if (mask[3]) p.a = q.a;
        }
      }
}

void AccumulationBuffer::accumulate_shifted(const Framebuffer& fb, int dx, int dy, float value) {
  if (fb.width() != width_ || fb.height() != height_)
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("accumulation buffer: ", width_, "x", height_, " against a framebuffer of ",
                        fb.width(), "x", fb.height()));
  const ImageRgbaF32 c = fb.read_pixels_f32(0, 0, width_, height_);
  for (int y = 0; y < height_; ++y) {
    const int sy = std::clamp(y - dy, 0, height_ - 1);
    for (int x = 0; x < width_; ++x) {
      const int sx = std::clamp(x - dx, 0, width_ - 1);
      values_[static_cast<std::size_t>(y) * width_ + x] +=
          static_cast<double>(value) * glm::dvec4(c.at(sx, sy));
    }
  }
}

}  // namespace facet::pipeline
