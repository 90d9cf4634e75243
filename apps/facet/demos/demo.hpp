// The demo registry behind `facet demo`: named pictures that Facet draws from scratch.
#pragma once

#include <span>
#include <string_view>

#include "facet/core/image.hpp"
#include "facet/core/thread_pool.hpp"

namespace facet::demos {

struct Demo {
  std::string_view name;
  std::string_view description;
  int default_width;
  int default_height;
  ImageRgba8 (*render)(int width, int height, ThreadPool& pool);
};

std::span<const Demo> all_demos() noexcept;
// nullptr when there is no demo of that name.
const Demo* find_demo(std::string_view name) noexcept;
// What `facet demo` renders without a name (and `make run` writes to out/default.png).
const Demo& default_demo() noexcept;

}  // namespace facet::demos
