// The draw language: a small line-oriented language that reaches every 2D primitive and
// attribute of the raster module, and the clippers of the clip module (docs/draw-language.md).
#pragma once

#include <string>
#include <string_view>

#include "facet/core/image.hpp"

namespace facet::draw {

struct DrawResult {
  ImageRgba8 image;
  int commands = 0;  // commands run
};

// Runs a script; `name` labels errors, which read "NAME:LINE: what was wrong" (Error, kInput).
DrawResult run_script(std::string_view source, const std::string& name);

}  // namespace facet::draw
