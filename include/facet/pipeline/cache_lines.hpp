// Reading memory ahead of its use, a cache line at a time: prefetches, which the core may drop,
// and loads of a byte per line, which it never drops. The renderer reads a tile's pixels ahead
// of drawing it, and the fragment stage the setups a few ahead of rasterizing them.
#pragma once

#include <cstddef>
#include <cstring>

namespace facet::pipeline::detail {

// Calls f(address) once in each cache line of the `size` bytes from p (size > 0).
template <typename F>
void for_each_line(const void* p, std::size_t size, F f) noexcept {
  const char* bytes = static_cast<const char*>(p);
  for (std::size_t o = 0; o < size; o += 64) f(bytes + o);
  f(bytes + size - 1);  // the last line, where p is not on a line boundary
}
// Asks for the cache lines of the `size` bytes from p (size > 0) ahead of their use.
inline void prefetch_bytes(const void* p, std::size_t size) noexcept {
  for_each_line(p, size, [](const char* b) { __builtin_prefetch(b); });
}
template <typename T>
void prefetch(const T* p) noexcept {
  prefetch_bytes(p, sizeof(T));
}
// Reads a byte of each cache line of the `size` bytes from p (size > 0): unlike prefetches,
// which the core may drop when too many are in flight, loads are never dropped, and independent
// ones overlap.
inline void touch_bytes(const void* p, std::size_t size) noexcept {
  for_each_line(p, size, [](const char* b) {
    char c;
    std::memcpy(&c, b, 1);
    asm volatile("" : : "r"(c));
  });
}

}  // namespace facet::pipeline::detail
