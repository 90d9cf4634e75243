// The error flag, FACET_GL_DEBUG's printing, and glGetError.
#include "facet/gl/error_flag.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "entry.hpp"

namespace facet::gl {

ErrorFlag::ErrorFlag() {
  const char* env = std::getenv("FACET_GL_DEBUG");
  debug_ = env != nullptr && std::strcmp(env, "") != 0 && std::strcmp(env, "0") != 0;
}

void ErrorFlag::record(GLenum code, const char* function, std::string_view why) {
  if (debug_) {
    const std::string_view name = error_name(code);
    std::fprintf(stderr, "facet gl: %s: %.*s: %.*s\n", *function ? function : "(no function)",
                 static_cast<int>(name.size()), name.data(), static_cast<int>(why.size()),
                 why.data());
  }
  if (error_ == GL_NO_ERROR) error_ = code;
}

std::string_view error_name(GLenum code) {
  switch (code) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_TABLE_TOO_LARGE:
      return "GL_TABLE_TOO_LARGE";
    default:
      return "unknown error";
  }
}

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" GLenum glGetError() {
  // Between glBegin and glEnd it is itself an error (GL 1.5 §2.6.3), returned by the next call.
  return entry::query<GLenum>("glGetError", GL_NO_ERROR, [](Context& c) { return c.take_error(); });
}
