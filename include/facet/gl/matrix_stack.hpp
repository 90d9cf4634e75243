// A GL matrix stack (GL 1.5 §2.11.2): the top is the current matrix of its mode; push copies it,
// pop discards it. The depth is fixed at creation, as an implementation's GL_MAX_*_STACK_DEPTH
// is; push on a full stack and pop on a stack of one fail (GL_STACK_OVERFLOW/UNDERFLOW), leaving
// the stack as it was. Matrices are single precision, as Mesa's are, so that transformed
// coordinates round alike.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

namespace facet::gl {

class MatrixStack {
 public:
  explicit MatrixStack(int max_depth) : max_depth_(max_depth) { stack_.reserve(max_depth); }

  glm::mat4& top() noexcept { return stack_.back(); }
  const glm::mat4& top() const noexcept { return stack_.back(); }
  int depth() const noexcept { return static_cast<int>(stack_.size()); }
  int max_depth() const noexcept { return max_depth_; }

  // False (and nothing changes) when the stack is full.
  bool push() {
    if (depth() == max_depth_) return false;
    stack_.push_back(stack_.back());
    return true;
  }
  // False (and nothing changes) when only one matrix is left.
  bool pop() noexcept {
    if (depth() == 1) return false;
    stack_.pop_back();
    return true;
  }

 private:
  int max_depth_;
  std::vector<glm::mat4> stack_{glm::mat4(1.0f)};
};

}  // namespace facet::gl
