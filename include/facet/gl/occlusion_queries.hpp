// Occlusion queries (GL 1.5 §4.1.6A): query objects, and the one GL_SAMPLES_PASSED query that
// may be active, counting the samples that pass the depth test (pipeline::RenderState's
// samples_passed). Draws finish before their calls return, so a result is available as soon as
// its query ends.
#pragma once

#include <cstdint>
#include <unordered_map>

#include <GL/gl.h>

#include "facet/pipeline/render_state.hpp"

namespace facet::gl {

class OcclusionQueries {
 public:
  // glGenQueries: names reserved; each becomes a query object at its first glBeginQuery.
  void generate(GLsizei n, GLuint* names);
  // glDeleteQueries' one name: the active query ends first, uncounted.
  void remove(GLuint name);
  // glIsQuery: whether `name` has been begun (and not deleted since).
  bool exists(GLuint name) const;

  GLuint active() const noexcept { return active_; }
  // glBeginQuery and glEndQuery, the caller having checked that no query (or one) is active.
  void begin(GLuint name);
  void end();
  // Where a draw counts while a query is active, or null.
  pipeline::SampleCounter* counter() const noexcept { return active_ != 0 ? &counter_ : nullptr; }
  // The result of a query that exists and has ended.
  std::uint64_t result(GLuint name) const;

 private:
  std::unordered_map<GLuint, std::uint64_t> results_;  // begun queries; 0 while active
  std::unordered_map<GLuint, bool> reserved_;          // generated names not yet begun
  GLuint next_ = 1;
  GLuint active_ = 0;
  mutable pipeline::SampleCounter counter_{0};  // what the draws add to
};

}  // namespace facet::gl
