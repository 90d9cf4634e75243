// Reducing an image to a few intensity levels per channel without losing its mean: ordered
// dithering with Bayer's matrices, Floyd–Steinberg error diffusion, and the n × n halftone
// patterns of the texts (each pixel becomes a cell with as many dots lit as its intensity).
// Alpha is left as it is.
#pragma once

#include <vector>

#include "facet/core/image.hpp"

namespace facet {

// Bayer's n × n threshold matrix (n = 2, 4, 8 or 16): M₂ = [[0, 2], [3, 1]] and
// M₂ₙ = [[4Mₙ, 4Mₙ + 2], [4Mₙ + 3, 4Mₙ + 1]], entries 0 … n² − 1, row-major. Throws
// kInvalidArgument for another n.
std::vector<int> bayer_matrix(int n);

// Each channel quantized to `levels` (2 to 256) evenly spaced values: v·(L − 1) is rounded up
// where its fraction exceeds the matrix's threshold (M(x mod n, y mod n) + ½) / n².
ImageRgba8 ordered_dither(const ImageRgba8& image, int levels, int matrix_size = 4);

// Each channel quantized to `levels`, the error pushed to the unvisited neighbours with weights
// 7/16 (right), 3/16 (below left), 5/16 (below), 1/16 (below right), in serpentine order (odd
// rows right to left, the weights mirrored) when asked.
ImageRgba8 floyd_steinberg(const ImageRgba8& image, int levels, bool serpentine = true);

// The texts' halftone patterns: a gray image becomes one n times larger (n = 2 to 4), each pixel
// an n × n cell in which round(v / 255 · n²) dots are lit (255) in the order of Bayer's matrix
// (n = 2, 4) or of the texts' 3 × 3 pattern (n = 3), so a brighter cell lights every dot a
// darker one does. The patterns give n² + 1 intensities.
ImageGray8 halftone(const ImageGray8& image, int n);

}  // namespace facet
