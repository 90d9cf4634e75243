// Image filtering by convolution through the accumulation buffer (the texts' technique): one
// ACCUM pass of the image shifted by each tap's offset and weighted by the tap, then RETURN.
//
//   A(x, y) = Σ k(i, j) · C(x − i, y − j)        (C clamped to its edge pixels outside)
//
// The accumulation buffer keeps the negative and above-one sums a sharpening or edge kernel
// makes between passes; RETURN clamps once, at the end.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "facet/pipeline/framebuffer.hpp"

namespace facet::pipeline {

// An odd width × height of weights, written as it is read: row by row from the top, so that
// weights[r·width + c] is the tap at offset (c − width/2, height/2 − r) (y up, as the window).
struct Kernel {
  int width = 1, height = 1;
  std::vector<float> weights{1};

  // Throws kInvalidArgument unless both sides are odd and in [1, 15], there are width·height
  // weights and every one is finite.
  void validate() const;
};

// The usual kernels by name: "box3" (the 3 × 3 mean), "gaussian3" and "gaussian5" (binomial:
// 1 2 1 and 1 4 6 4 1 in each direction), "sharpen" (the 5-point sharpening: 5 at the centre, −1
// beside it), "edges" (8 at the centre, −1 around it: zero on flat colour) and "emboss"
// (−2 −1 0 / −1 1 1 / 0 1 2); or rows of weights separated by ';', each row's weights by ',' (for
// example "1,2,1;2,4,2;1,2,1", used as written). nullopt for anything else, or a kernel that
// fails validate().
std::optional<Kernel> parse_kernel(std::string_view text);

// Convolves attachment 0 of `fb` with the kernel in place, colour only (alpha is kept: a kernel
// whose weights sum to zero would clear it). Throws kInvalidArgument for an invalid kernel or a
// multisampled float attachment (which RETURN cannot write).
void convolve(const Kernel& kernel, Framebuffer& fb);

}  // namespace facet::pipeline
