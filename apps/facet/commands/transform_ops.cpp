// Parsing of the textual transformation operations into xform matrices.
#include "commands/transform_ops.hpp"

#include <sstream>
#include <vector>

#include "commands/options.hpp"
#include "degrees.hpp"
#include "facet/core/error.hpp"
#include "facet/xform/axis_rotation.hpp"
#include "facet/xform/transform2d.hpp"
#include "facet/xform/transform3d.hpp"

namespace facet::cli {
namespace {

class Tokens {
 public:
  Tokens(const std::string& text) : text_(text) {
    std::istringstream in(text);
    for (std::string w; in >> w;) words_.push_back(w);
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw_invalid_argument("--op", "'" + text_ + "'", why);
  }
  bool done() const noexcept { return next_ >= words_.size(); }
  std::size_t left() const noexcept { return words_.size() - next_; }
  std::string word(const char* what) {
    if (done()) fail(str_cat("missing ", what));
    return words_[next_++];
  }
  bool take(const char* keyword) {
    if (!done() && words_[next_] == keyword) {
      ++next_;
      return true;
    }
    return false;
  }
  double number(const char* what) {
    const std::string w = word(what);
    const std::vector<double> v = parse_numbers({w}, what);
    if (v.size() != 1) fail(str_cat(what, " must be one number, got '", w, "'"));
    return v[0];
  }
  std::vector<double> tuple(const char* what, std::size_t n) {
    const std::string w = word(what);
    std::vector<double> v = parse_numbers({w}, what);
    if (v.size() != n) fail(str_cat(what, " needs ", n, " comma-separated numbers, got '", w, "'"));
    return v;
  }
  std::vector<double> rest(const char* what) {
    std::vector<std::string> ws(words_.begin() + static_cast<std::ptrdiff_t>(next_), words_.end());
    next_ = words_.size();
    return parse_numbers(ws, what);
  }
  void finish() const {
    if (!done()) fail(str_cat("unexpected '", words_[next_], "'"));
  }

 private:
  std::string text_;
  std::vector<std::string> words_;
  std::size_t next_ = 0;
};

glm::dmat3 parse2(Tokens& t, const std::string& op, bool row_convention) {
  using namespace xform;
  if (op == "translate") {
    const double tx = t.number("TX"), ty = t.number("TY");
    return translate(glm::dvec2(tx, ty));
  }
  if (op == "scale") {
    const double sx = t.number("SX"), sy = t.number("SY");
    if (t.take("about")) {
      const auto p = t.tuple("fixed point X,Y", 2);
      return scale(glm::dvec2(sx, sy), glm::dvec2(p[0], p[1]));
    }
    return scale(glm::dvec2(sx, sy));
  }
  if (op == "rotate") {
    const double deg = t.number("angle in degrees");
    if (t.take("about")) {
      const auto p = t.tuple("pivot X,Y", 2);
      return rotate(deg * kDegree, glm::dvec2(p[0], p[1]));
    }
    return rotate(deg * kDegree);
  }
  if (op == "shear") {
    const std::string axis = t.word("shear direction x or y");
    const double a = t.number("shear factor");
    const double ref = t.done() ? 0.0 : t.number("reference line");
    if (axis == "x") return shear_x(a, ref);
    if (axis == "y") return shear_y(a, ref);
    t.fail("a 2D shear is along x or y");
  }
  if (op == "reflect") {
    const std::string about = t.word("what to reflect about");
    if (about == "x") return reflect_x_axis();
    if (about == "y") return reflect_y_axis();
    if (about == "origin") return reflect_origin();
    if (about == "y=x") return reflect_y_equals_x();
    if (about == "y=-x") return reflect_y_equals_minus_x();
    if (about == "line") {
      const double m = t.number("slope M"), b = t.number("intercept B");
      return reflect_line(m, b);
    }
    t.fail("reflect about x, y, origin, y=x, y=-x or line M B");
  }
  if (op == "matrix") {
    const std::vector<double> v = t.rest("matrix element");
    if (v.size() != 9) t.fail(str_cat("a 2D matrix has 9 elements, got ", v.size()));
    glm::dmat3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[c][r] = v[r * 3 + c];
    return row_convention ? glm::transpose(m) : m;
  }
  t.fail("unknown operation (translate, scale, rotate, shear, reflect, matrix)");
}

glm::dmat4 parse3(Tokens& t, const std::string& op, bool row_convention, Trace* trace) {
  using namespace xform;
  if (op == "translate") {
    const double tx = t.number("TX"), ty = t.number("TY"), tz = t.number("TZ");
    return translate(glm::dvec3(tx, ty, tz));
  }
  if (op == "scale") {
    const double sx = t.number("SX"), sy = t.number("SY"), sz = t.number("SZ");
    if (t.take("about")) {
      const auto p = t.tuple("fixed point X,Y,Z", 3);
      return scale(glm::dvec3(sx, sy, sz), glm::dvec3(p[0], p[1], p[2]));
    }
    return scale(glm::dvec3(sx, sy, sz));
  }
  if (op == "rotate") {
    const double rad = t.number("angle in degrees") * kDegree;
    if (!t.take("axis")) t.fail("a 3D rotation needs 'axis x|y|z' or 'axis X1,Y1,Z1 X2,Y2,Z2'");
    if (t.take("x")) return rotate_x(rad);
    if (t.take("y")) return rotate_y(rad);
    if (t.take("z")) return rotate_z(rad);
    const auto p1 = t.tuple("axis point X1,Y1,Z1", 3);
    const auto p2 = t.tuple("axis point X2,Y2,Z2", 3);
    return rotate_axis_composed(rad, {p1[0], p1[1], p1[2]}, {p2[0], p2[1], p2[2]}, trace);
  }
  if (op == "shear") {
    const std::string axis = t.word("shear axis x, y or z");
    const double a = t.number("first shear factor"), b = t.number("second shear factor");
    if (axis == "x") return shear_x3(a, b);
    if (axis == "y") return shear_y3(a, b);
    if (axis == "z") return shear_z3(a, b);
    t.fail("a 3D shear is along x, y or z");
  }
  if (op == "reflect") {
    const std::string about = t.word("what to reflect about");
    if (about == "xy") return reflect_plane({0, 0, 1}, 0);
    if (about == "yz") return reflect_plane({1, 0, 0}, 0);
    if (about == "zx" || about == "xz") return reflect_plane({0, 1, 0}, 0);
    if (about == "origin") return reflect_origin3();
    if (about == "plane") {
      const auto n = t.tuple("plane normal NX,NY,NZ", 3);
      const double d = t.number("plane offset D");
      return reflect_plane({n[0], n[1], n[2]}, d);
    }
    t.fail("reflect about xy, yz, zx, origin or plane NX,NY,NZ D");
  }
  if (op == "matrix") {
    const std::vector<double> v = t.rest("matrix element");
    if (v.size() != 16) t.fail(str_cat("a 3D matrix has 16 elements, got ", v.size()));
    glm::dmat4 m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = v[r * 4 + c];
    return row_convention ? glm::transpose(m) : m;
  }
  t.fail("unknown operation (translate, scale, rotate, shear, reflect, matrix)");
}

}  // namespace

TransformOp parse_transform_op(const std::string& text, int dim, bool row_convention) {
  Tokens t(text);
  const std::string op = t.word("operation");
  TransformOp result;
  result.text = text;
  if (dim == 2) {
    result.m2 = parse2(t, op, row_convention);
  } else {
    result.m3 = parse3(t, op, row_convention, &result.derivation);
  }
  t.finish();
  return result;
}

}  // namespace facet::cli
