// The one shape of every GL entry point: find the current context, then either record the
// call into the display list being compiled or run it — refusing it between glBegin and glEnd
// where the spec does, and turning an exception from below (Facet's facet::Error, an allocation
// that failed) into a GL error, so that nothing is ever thrown into a C program.
//
//   void glDepthFunc(GLenum func) {
//     entry::command("glDepthFunc", [=](Context& c) { ... validate, c.error(...) or set ... });
//   }
//
// The work is a lambda that captures the arguments by value: that is what a display list keeps.
#pragma once

#include <algorithm>
#include <cmath>
#include <new>
#include <utility>
#include <vector>

#include "facet/core/error.hpp"
#include "facet/gl/context.hpp"

namespace facet::gl::entry {

// Whether a command may be called between glBegin and glEnd (GL 1.5 §2.6.3: vertex
// attributes, glMaterial, glEdgeFlag, glEvalCoord/Point, glArrayElement, glCallList(s)).
enum class Placement { kOutsideBeginEnd, kInsideBeginEnd };
inline constexpr Placement kInside = Placement::kInsideBeginEnd;

// Runs `work` as entry point `name`, with the errors of exceptions from below.
template <typename Work>
void run(Context& c, const char* name, Work& work) {
  const char* const outer = c.function();
  c.set_function(name);
  try {
    work(c);
  } catch (const Error& e) {
    c.error(GL_INVALID_VALUE, e.what());
  } catch (const std::bad_alloc&) {
    c.error(GL_OUT_OF_MEMORY, "out of memory");
  }
  c.set_function(outer);
}

// Runs one command of a display list, as its entry point would.
void run_list_command(Context& c, const ListCommand& command);

// A command that display lists compile (most of GL).
template <typename Work>
void command(const char* name, Work&& work, Placement placement = Placement::kOutsideBeginEnd) {
  Context* const c = current_context();
  if (c == nullptr) return;  // no context: GL calls do nothing (Mesa's behaviour)
  const bool inside = placement == Placement::kInsideBeginEnd;
  if (c->lists().compiling()) {
    c->lists().record({name, inside, work});
    if (c->lists().compile_mode() != GL_COMPILE_AND_EXECUTE) return;
  }
  if (!inside && c->inside_begin_end()) {
    c->set_function(name);
    c->error(GL_INVALID_OPERATION, "called between glBegin and glEnd");
    c->set_function("");
    return;
  }
  run(*c, name, work);
}

// A command that runs at once even while a list is compiled (GL 1.5 §5.4's list: glGen*,
// glDelete*, glIsList, glFlush, glFinish, client state, glPixelStore, glReadPixels, glRenderMode,
// glGet*...), and is refused between glBegin and glEnd.
template <typename Work>
void immediate(const char* name, Work&& work) {
  Context* const c = current_context();
  if (c == nullptr) return;
  if (c->inside_begin_end()) {
    c->set_function(name);
    c->error(GL_INVALID_OPERATION, "called between glBegin and glEnd");
    c->set_function("");
    return;
  }
  run(*c, name, work);
}

// An immediate command that returns a value: `none` without a context or when refused.
template <typename R, typename Work>
R query(const char* name, R none, Work&& work) {
  R result = none;
  immediate(name, [&](Context& c) { result = work(c); });
  return result;
}

// The values of a glGet…Parameterfv/iv-style getter, computed as floats, written as the type
// asked for: floats as they are; integers rounded to the nearest, or for a colour (`color`)
// [−1, 1] mapped onto the integers' range by table 2.9 inverted, (2³² − 1)·c − 1 over 2.
inline void write_values(const std::vector<float>& v, GLfloat* out) {
  std::copy(v.begin(), v.end(), out);
}
inline void write_values(const std::vector<float>& v, GLint* out, bool color = false) {
  for (const float f : v) {
    const double c = color ? std::clamp(static_cast<double>(f), -1.0, 1.0) : f;
    *out++ =
        static_cast<GLint>(color ? std::llround((c * 4294967295.0 - 1.0) / 2.0) : std::llround(c));
  }
}

}  // namespace facet::gl::entry
