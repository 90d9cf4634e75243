// What every GLUT entry point checks first, with freeglut's messages (the program exits 1):
// that glutInit was called, and, for those that act on it, that there is a current window.
#pragma once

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

}  // namespace facet::glut::entry
