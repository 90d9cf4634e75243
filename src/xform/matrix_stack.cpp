// The GL-style matrix stacks.
#include "facet/xform/matrix_stack.hpp"

#include <numbers>

#include "facet/core/error.hpp"
#include "facet/xform/axis_rotation.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::xform {

MatrixStack::MatrixStack(int max_depth) : max_depth_(max_depth) {
  if (max_depth < 1) throw_invalid_argument("max_depth", max_depth, "must be at least 1");
  stack_.reserve(static_cast<std::size_t>(max_depth));
  stack_.emplace_back(1.0);
}

void MatrixStack::translate(glm::dvec3 d) noexcept {
  multiply(xform::translate(d));
}

void MatrixStack::rotate(double degrees, glm::dvec3 axis) {
  multiply(rotate_axis(degrees * std::numbers::pi / 180.0, axis));
}

void MatrixStack::scale(glm::dvec3 s) noexcept {
  multiply(xform::scale(s));
}

void MatrixStack::push() {
  if (depth() >= max_depth_) {
    throw Error(ErrorKind::kInvalidArgument,
                str_cat("matrix stack overflow: depth is already ", max_depth_));
  }
  stack_.push_back(stack_.back());
}

void MatrixStack::pop() {
  if (depth() <= 1)
    throw Error(ErrorKind::kInvalidArgument, "matrix stack underflow: nothing to pop");
  stack_.pop_back();
}

MatrixStack& TransformState::stack(MatrixMode mode) noexcept {
  switch (mode) {
    case MatrixMode::kProjection:
      return projection_;
    case MatrixMode::kTexture:
      return texture_;
    case MatrixMode::kModelView:
      break;
  }
  return model_view_;
}

const MatrixStack& TransformState::stack(MatrixMode mode) const noexcept {
  return const_cast<TransformState*>(this)->stack(mode);
}

}  // namespace facet::xform
