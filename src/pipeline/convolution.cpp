// Convolution by shifted accumulation passes, and the named kernels.
#include "facet/pipeline/convolution.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "facet/core/error.hpp"
#include "facet/pipeline/accumulation_buffer.hpp"

namespace facet::pipeline {

void Kernel::validate() const {
  for (const int side : {width, height})
    if (side < 1 || side > 15 || side % 2 == 0)
      throw_invalid_argument("kernel side", side, "must be odd and in [1, 15]");
  if (weights.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("kernel: ", weights.size(), " weights for ", width, "x", height));
  for (const float w : weights)
    if (!std::isfinite(w))
      throw Error(ErrorKind::kInvalidArgument, "kernel: a weight is not finite");
}

namespace {

// The outer product of a row of binomial weights with itself, normalized.
Kernel binomial(std::vector<float> row) {
  float sum = 0;
  for (const float w : row) sum += w;
  const int n = static_cast<int>(row.size());
  Kernel k{n, n, {}};
  for (const float a : row)
    for (const float b : row) k.weights.push_back(a * b / (sum * sum));
  return k;
}

std::optional<std::vector<float>> parse_row(std::string_view row) {
  std::vector<float> out;
  while (true) {
    const std::size_t comma = row.find(',');
    std::string_view item = row.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    float w = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), w);
    if (item.empty() || error != std::errc() || end != item.data() + item.size())
      return std::nullopt;
    out.push_back(w);
    if (comma == std::string_view::npos) return out;
    row.remove_prefix(comma + 1);
  }
}

}  // namespace

std::optional<Kernel> parse_kernel(std::string_view text) {
  if (text == "box3") return Kernel{3, 3, std::vector<float>(9, 1.0f / 9)};
  if (text == "gaussian3") return binomial({1, 2, 1});
  if (text == "gaussian5") return binomial({1, 4, 6, 4, 1});
  if (text == "sharpen") return Kernel{3, 3, {0, -1, 0, -1, 5, -1, 0, -1, 0}};
  if (text == "edges") return Kernel{3, 3, {-1, -1, -1, -1, 8, -1, -1, -1, -1}};
  if (text == "emboss") return Kernel{3, 3, {-2, -1, 0, -1, 1, 1, 0, 1, 2}};
  Kernel k{0, 0, {}};
  while (true) {
    const std::size_t semicolon = text.find(';');
    const std::optional<std::vector<float>> row = parse_row(text.substr(0, semicolon));
    if (!row || (k.height > 0 && static_cast<int>(row->size()) != k.width)) return std::nullopt;
    k.width = static_cast<int>(row->size());
    ++k.height;
    k.weights.insert(k.weights.end(), row->begin(), row->end());
    if (semicolon == std::string_view::npos) break;
    text.remove_prefix(semicolon + 1);
  }
  try {
    k.validate();
  } catch (const Error&) {
    return std::nullopt;
  }
  return k;
}

void convolve(const Kernel& kernel, Framebuffer& fb) {
  kernel.validate();
  AccumulationBuffer accumulation(fb.width(), fb.height());
  accumulation.clear(glm::dvec4(0));
  for (int r = 0; r < kernel.height; ++r)
    for (int c = 0; c < kernel.width; ++c) {
      const float w = kernel.weights[static_cast<std::size_t>(r * kernel.width + c)];
      if (w != 0)
        accumulation.accumulate_shifted(fb, c - kernel.width / 2, kernel.height / 2 - r, w);
    }
  RenderState colour_only;
  colour_only.color_mask = {true, true, true, false};
  accumulation.apply(AccumOp::kReturn, 1, fb, colour_only);
}

}  // namespace facet::pipeline
