// Wall-clock timing of a piece of work, for the frame times the tools report and the benchmarks.
#pragma once

#include <chrono>
#include <utility>

namespace facet {

// Seconds that f() takes, on the monotonic clock.
template <typename F>
double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  std::forward<F>(f)();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace facet
