// Matrix stacks with OpenGL's conventions: the top is the current matrix; load replaces it;
// multiply, translate, rotate and scale post-multiply it (top = top·M), so the transform named last
// is applied to vertices first; push copies the top, pop discards it.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet::xform {

class MatrixStack {
 public:
  // GL's minimum depths are 32 for the model-view stack and 2 for projection and texture.
  explicit MatrixStack(int max_depth = 32);

  const glm::dmat4& top() const noexcept { return stack_.back(); }
  int depth() const noexcept { return static_cast<int>(stack_.size()); }
  int max_depth() const noexcept { return max_depth_; }

  void load(const glm::dmat4& m) noexcept { stack_.back() = m; }
  void load_identity() noexcept { stack_.back() = glm::dmat4(1.0); }
  void multiply(const glm::dmat4& m) noexcept { stack_.back() = stack_.back() * m; }
  void translate(glm::dvec3 d) noexcept;
  void rotate(double degrees, glm::dvec3 axis);  // glRotate: degrees about a direction
  void scale(glm::dvec3 s) noexcept;

  // Throw kInvalidArgument on overflow ("stack overflow, depth 32") and underflow.
  void push();
  void pop();

 private:
  std::vector<glm::dmat4> stack_;
  int max_depth_;
};

enum class MatrixMode { kModelView, kProjection, kTexture };

// The three stacks of GL's transformation state and the current matrix mode.
class TransformState {
 public:
  TransformState() : model_view_(32), projection_(2), texture_(2) {}

  void set_mode(MatrixMode mode) noexcept { mode_ = mode; }
  MatrixMode mode() const noexcept { return mode_; }
  MatrixStack& current() noexcept { return stack(mode_); }
  MatrixStack& stack(MatrixMode mode) noexcept;
  const MatrixStack& stack(MatrixMode mode) const noexcept;

 private:
  MatrixMode mode_ = MatrixMode::kModelView;
  MatrixStack model_view_, projection_, texture_;
};

}  // namespace facet::xform
