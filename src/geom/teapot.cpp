// The teapot's patches (teapot.hpp).
#include "facet/geom/teapot.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "facet/core/error.hpp"
#include "facet/geom/adaptive_tessellation.hpp"

namespace facet::geom {
namespace detail {
extern const char kTeapotBpt[];
}  // namespace detail

namespace {

// Numbers separated by commas and white space, with the line each starts on.
class Numbers {
 public:
  Numbers(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  [[noreturn]] void fail(const std::string& why) const { fail_at(line_, why); }
  [[noreturn]] void fail_at(int line, const std::string& why) const {
    throw Error(ErrorKind::kInput, str_cat(name_, ":", line, ": ", why));
  }
  int line() const noexcept { return line_; }

  double next(const char* what) {
    while (pos_ < text_.size() &&
           (std::isspace(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == ',')) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == text_.size()) fail(str_cat("ends where ", what, " was expected"));
    double v = 0;
    const auto [end, ec] = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) fail(str_cat("expected ", what));
    pos_ = static_cast<std::size_t>(end - text_.data());
    return v;
  }

  int count(const char* what, int lo, int hi) {
    const double v = next(what);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(str_cat(what, " must be a whole number in [", lo, ", ", hi, "]"));
    return static_cast<int>(v);
  }

 private:
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<BezierPatch> read_bpt(std::string_view text, const std::string& name) {
  Numbers in(text, name);
  const int patches = in.count("the patch count", 1, 100000);
  std::vector<std::array<int, 16>> indices(static_cast<std::size_t>(patches));
  std::vector<int> lines;  // each patch's line
  for (std::array<int, 16>& patch : indices) {
    for (int& i : patch) i = in.count("a vertex index", 1, 1000000);
    lines.push_back(in.line());
  }
  const int vertices = in.count("the vertex count", 1, 1000000);
  std::vector<glm::dvec3> v(static_cast<std::size_t>(vertices));
  for (glm::dvec3& p : v) {
    p.x = in.next("x");
    p.y = in.next("y");
    p.z = in.next("z");
  }
  std::vector<BezierPatch> out;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    BezierPatch p;
    for (int i : indices[k]) {
      if (i > vertices)
        in.fail_at(lines[k], str_cat("vertex index ", i, " is past the ", vertices, " vertices"));
      p.points.push_back(v[static_cast<std::size_t>(i - 1)]);
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<BezierPatch> newell_patches() {
  return read_bpt(detail::kTeapotBpt, "teapot.bpt");
}

std::vector<BezierPatch> teapot_patches() {
  std::vector<BezierPatch> patches = newell_patches();
  // Newell's patches run so that ∂p/∂u × ∂p/∂v points into the pot; swapping u and v turns
  // every normal outwards (and the tessellation's triangles counter-clockwise from outside).
  for (BezierPatch& p : patches) {
    BezierPatch t = p;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) t.points[static_cast<std::size_t>(i * 4 + j)] = p.at(j, i);
    }
    p = std::move(t);
  }
  return patches;
}

namespace {

// z up to y up: (x, y, z) → (x, z, −y), a rotation, so normals and winding are kept.
std::vector<BezierPatch> teapot_patches_y_up() {
  std::vector<BezierPatch> patches = teapot_patches();
  for (BezierPatch& p : patches) {
    for (glm::dvec3& q : p.points) q = {q.x, q.z, -q.y};
  }
  return patches;
}

}  // namespace

Mesh teapot_mesh(int divisions) {
  if (divisions < 1 || divisions > 64)
    throw_invalid_argument("divisions", divisions, "must be in [1, 64]");
  return tessellate(teapot_patches_y_up(), divisions);
}

Mesh teapot_mesh_adaptive(double tolerance) {
  if (!(tolerance > 0 && tolerance <= 1))
    throw_invalid_argument("tolerance", tolerance, "must be in (0, 1]");
  return tessellate_adaptive(teapot_patches_y_up(), tolerance);
}

}  // namespace facet::geom
