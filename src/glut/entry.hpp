// What every GLUT entry point checks first, with freeglut's messages (the program exits 1):
// that glutInit was called, and, for those that act on it, that there is a current window.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "facet/glut/runtime.hpp"

namespace facet::glut::entry {

inline Runtime& initialized(const char* function) {
  Runtime& r = runtime();
  if (!r.initialized())
    fatal(std::string(" ERROR:  Function <") + function +
          "> called without first calling 'glutInit'.");
  return r;
}

inline Window& current_window(const char* function) {
  Runtime& r = initialized(function);
  if (r.current() == nullptr)
    fatal(std::string(" ERROR:  Function <") + function +
          "> called with no current window defined.");
  return *r.current();
}

// A callback of the current window: set where there is one (freeglut ignores the call
// otherwise).
template <typename F>
void set_callback(const char* function, F Callbacks::*slot, F callback) {
  Runtime& r = initialized(function);
  if (r.current() != nullptr) r.current()->callbacks.*slot = callback;
}

// freeglut's warning for a font name `function` does not know: `kind` ("bitmap" or "stroke")
// and the kind it may have been given instead.
inline void unknown_font(const char* function, const void* id, const char* kind,
                         const char* other) {
  char address[16];
  std::snprintf(address, sizeof address, "0x%08x",
                static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(id)));
  warning(std::string(function) + ": " + kind + " font " + address +
          " not found. Make sure you're not passing a " + other + " font.\n");
}

}  // namespace facet::glut::entry
