// The GL error flag (GL 1.5 §2.5): the first error recorded since the last glGetError, which
// returns it and clears the flag; later errors are dropped until then. A call that records an
// error changes no other state. With FACET_GL_DEBUG=1 in the environment every error is also
// printed to stderr, one line naming the entry point, the error and what was wrong — the
// errors that the flag drops included.
#pragma once

#include <string_view>

#include <GL/gl.h>

namespace facet::gl {

class ErrorFlag {
 public:
  ErrorFlag();

  void record(GLenum code, const char* function, std::string_view why);
  GLenum take() noexcept {
    const GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
  }

 private:
  GLenum error_ = GL_NO_ERROR;
  bool debug_ = false;
};

// "GL_INVALID_ENUM" and the rest; "0x…" for a code that is not an error.
std::string_view error_name(GLenum code);

}  // namespace facet::gl
