// A GLUT callback: a function the program set, either GLUT's classic kind (glutDisplayFunc) or
// freeglut's with a pointer of the program's passed back to it (glutDisplayFuncUcall), called
// the same way.
#pragma once

namespace facet::glut {

template <typename... Args>
class Callback {
 public:
  using Plain = void (*)(Args...);
  using WithData = void (*)(Args..., void*);

  Callback() = default;
  Callback(Plain f) noexcept : plain_(f) {}  // NOLINT: a function pointer is a callback
  Callback(WithData f, void* data) noexcept : with_data_(f), data_(data) {}

  explicit operator bool() const noexcept { return plain_ != nullptr || with_data_ != nullptr; }
  void operator()(Args... args) const {
    if (with_data_ != nullptr)
      with_data_(args..., data_);
    else if (plain_ != nullptr)
      plain_(args...);
  }

 private:
  Plain plain_ = nullptr;
  WithData with_data_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace facet::glut
