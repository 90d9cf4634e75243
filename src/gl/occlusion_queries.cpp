// Occlusion queries: query objects, glBeginQuery/glEndQuery around the draws whose samples
// the pipeline counts, and the results (GL 1.5 §4.1.6A, §6.1.12), with ARB_occlusion_query's
// errors.
#include "facet/gl/occlusion_queries.hpp"

#include <algorithm>
#include <climits>

#include <GL/glext.h>

#include "entry.hpp"

namespace facet::gl {

void OcclusionQueries::generate(GLsizei n, GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    while (next_ == 0 || results_.count(next_) != 0 || reserved_.count(next_) != 0) ++next_;
    reserved_.emplace(next_, true);
    names[i] = next_++;
  }
}

void OcclusionQueries::remove(GLuint name) {
  if (name == active_) active_ = 0;
  results_.erase(name);
  reserved_.erase(name);
}

bool OcclusionQueries::exists(GLuint name) const {
  return results_.count(name) != 0;
}

void OcclusionQueries::begin(GLuint name) {
  reserved_.erase(name);
  results_[name] = 0;
  counter_.store(0, std::memory_order_relaxed);
  active_ = name;
}

void OcclusionQueries::end() {
  results_[active_] = counter_.load(std::memory_order_relaxed);
  active_ = 0;
}

std::uint64_t OcclusionQueries::result(GLuint name) const {
  const auto it = results_.find(name);
  return it == results_.end() ? 0 : it->second;
}

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

// A query object's value for glGetQueryObject*, or false after recording the error.
bool query_object(Context& c, GLuint id, GLenum pname, std::uint64_t& value) {
  if (pname != GL_QUERY_RESULT && pname != GL_QUERY_RESULT_AVAILABLE) {
    c.invalid_enum("pname", pname);
    return false;
  }
  if (!c.queries.exists(id)) {
    c.error(GL_INVALID_OPERATION, "id names no query object");
    return false;
  }
  if (id == c.queries.active()) {
    c.error(GL_INVALID_OPERATION, "the query is active");
    return false;
  }
  value = pname == GL_QUERY_RESULT ? c.queries.result(id) : GL_TRUE;
  return true;
}

}  // namespace

extern "C" {

void glGenQueries(GLsizei n, GLuint* ids) {
  entry::immediate("glGenQueries", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    c.queries.generate(n, ids);
  });
}

void glDeleteQueries(GLsizei n, const GLuint* ids) {
  entry::immediate("glDeleteQueries", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    for (GLsizei i = 0; i < n; ++i)
      if (ids[i] != 0) c.queries.remove(ids[i]);
  });
}

GLboolean glIsQuery(GLuint id) {
  return entry::query<GLboolean>("glIsQuery", GL_FALSE, [=](Context& c) -> GLboolean {
    return c.queries.exists(id) ? GL_TRUE : GL_FALSE;
  });
}

void glBeginQuery(GLenum target, GLuint id) {
  entry::command("glBeginQuery", [=](Context& c) {
    if (target != GL_SAMPLES_PASSED) return c.invalid_enum("target", target);
    if (id == 0) return c.error(GL_INVALID_OPERATION, "id is 0");
    if (c.queries.active() != 0) return c.error(GL_INVALID_OPERATION, "a query is active");
    c.queries.begin(id);
  });
}

void glEndQuery(GLenum target) {
  entry::command("glEndQuery", [=](Context& c) {
    if (target != GL_SAMPLES_PASSED) return c.invalid_enum("target", target);
    if (c.queries.active() == 0) return c.error(GL_INVALID_OPERATION, "no query is active");
    c.queries.end();
  });
}

void glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetQueryiv", [=](Context& c) {
    if (target != GL_SAMPLES_PASSED) return c.invalid_enum("target", target);
    switch (pname) {
      case GL_QUERY_COUNTER_BITS:
        *params = 64;
        return;
      case GL_CURRENT_QUERY:
        *params = static_cast<GLint>(c.queries.active());
        return;
      default:
        c.invalid_enum("pname", pname);
    }
  });
}

void glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  entry::immediate("glGetQueryObjectiv", [=](Context& c) {
    std::uint64_t value = 0;
    if (query_object(c, id, pname, value))
      *params = static_cast<GLint>(std::min<std::uint64_t>(value, INT_MAX));
  });
}

void glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  entry::immediate("glGetQueryObjectuiv", [=](Context& c) {
    std::uint64_t value = 0;
    if (query_object(c, id, pname, value))
      *params = static_cast<GLuint>(std::min<std::uint64_t>(value, UINT_MAX));
  });
}

}  // extern "C"
