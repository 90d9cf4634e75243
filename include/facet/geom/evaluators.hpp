// OpenGL's evaluators (glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh) as a
// state object the GL layer drives. A map is a Bezier curve or patch of control values of one to
// four components over the domain [u1, u2] (× [v1, v2]):
//
//   p(u) = Σi B(n,i)(u′)·R_i,   u′ = (u − u1)/(u2 − u1),   n = order − 1,
//   p(u, v) = Σi Σj B(n,i)(u′)·B(m,j)(v′)·R_ij,   R_ij = points[i·ustride + j·vstride],
//
// evaluated by de Casteljau. The grids step u1′ + i·(u2′ − u1′)/n with i = n giving u2′ exactly;
// EvalMesh issues what the GL specification's loops issue: points, line strips along each grid
// row then each column, or quad strips of (i, j), (i, j + 1) pairs for j from j1 to j2 − 1. With
// auto-normal, a 2D vertex map also gives the unit normal ∂p/∂u × ∂p/∂v (of the projected point
// for a four-component map). When both a 3- and 4-component vertex map (or several texture-
// coordinate maps) are enabled, the one with more components is used, as GL does. (The texts'
// glMap2 listing loops with i + 1 where j + 1 is meant, and enables GL_MAP_VERTEX_3 for
// GL_MAP1_VERTEX_3; neither is copied.)
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/geom/mesh.hpp"

namespace facet::geom {

enum class MapTarget {
  kVertex3,
  kVertex4,
  kIndex,
  kColor4,
  kNormal,
  kTexCoord1,
  kTexCoord2,
  kTexCoord3,
  kTexCoord4
};
inline constexpr int kMapTargets = 9;
inline constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER (at least 8 in GL; Mesa's 30)

// Components of the target's values: 3, 4, 1, 4, 3, 1, 2, 3, 4.
int map_dimension(MapTarget target);

struct Map1 {
  double u1 = 0, u2 = 1;
  int order = 0, dimension = 0;
  std::vector<double> points;  // order × dimension, packed

  // glMap1: `stride` doubles between consecutive control values. Throws kInvalidArgument where
  // GL reports GL_INVALID_VALUE (u1 = u2, stride < dimension, order outside [1, kMaxEvalOrder])
  // or when `data` is too short.
  static Map1 make(MapTarget target, double u1, double u2, int stride, int order,
                   std::span<const double> data);
  glm::dvec4 evaluate(double u) const;  // unused components 0
};

struct Map2 {
  double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  int uorder = 0, vorder = 0, dimension = 0;
  std::vector<double> points;  // R_ij at (i·vorder + j)·dimension

  static Map2 make(MapTarget target, double u1, double u2, int ustride, int uorder, double v1,
                   double v2, int vstride, int vorder, std::span<const double> data);
  struct Value {
    glm::dvec4 p{0}, du{0}, dv{0};  // the value and its partial derivatives in u and v
  };
  Value evaluate(double u, double v) const;
};

// What one EvalCoord produces. Attributes no enabled map gives are empty; without an enabled
// vertex map no vertex is issued (position empty), though the other attributes are evaluated.
struct EvalVertex {
  std::optional<glm::dvec4> position, color, texcoord;
  std::optional<glm::dvec3> normal;
  std::optional<double> index;
};

enum class EvalMeshMode { kPoint, kLine, kFill };
enum class EvalPrimitive { kPoints, kLineStrip, kQuadStrip };

struct EvalBatch {
  EvalPrimitive primitive = EvalPrimitive::kPoints;
  std::vector<EvalVertex> vertices;  // those with a position, in issue order
};

class Evaluators {
 public:
  void map1(MapTarget target, Map1 map);
  void map2(MapTarget target, Map2 map);
  void enable1(MapTarget target, bool on) { enabled1_[index(target)] = on; }
  void enable2(MapTarget target, bool on) { enabled2_[index(target)] = on; }
  void set_auto_normal(bool on) { auto_normal_ = on; }
  // glMapGrid1 / glMapGrid2; n ≥ 1 (kInvalidArgument otherwise).
  void map_grid1(int n, double u1, double u2);
  void map_grid2(int nu, double u1, double u2, int nv, double v1, double v2);

  // What glGetMap and glGet read.
  const std::optional<Map1>& map1_of(MapTarget t) const { return maps1_[index(t)]; }
  const std::optional<Map2>& map2_of(MapTarget t) const { return maps2_[index(t)]; }
  bool enabled1(MapTarget t) const { return enabled1_[index(t)]; }
  bool enabled2(MapTarget t) const { return enabled2_[index(t)]; }
  bool auto_normal() const noexcept { return auto_normal_; }
  struct Grid {
    int n1 = 1, nu = 1, nv = 1;
    double u1 = 0, u2 = 1, grid2_u1 = 0, grid2_u2 = 1, v1 = 0, v2 = 1;
  };
  Grid grid() const noexcept {
    return {grid1_n_,  grid2_nu_, grid2_nv_, grid1_u1_, grid1_u2_,
            grid2_u1_, grid2_u2_, grid2_v1_, grid2_v2_};
  }
  // GL_EVAL_BIT's state: the enables, auto-normal and the grids (not the maps).
  struct Settings {
    std::array<bool, kMapTargets> enabled1{}, enabled2{};
    bool auto_normal = false;
    Grid grid;
  };
  Settings settings() const { return {enabled1_, enabled2_, auto_normal_, grid()}; }
  void set_settings(const Settings& s) {
    enabled1_ = s.enabled1;
    enabled2_ = s.enabled2;
    auto_normal_ = s.auto_normal;
    grid1_n_ = s.grid.n1;
    grid2_nu_ = s.grid.nu;
    grid2_nv_ = s.grid.nv;
    grid1_u1_ = s.grid.u1;
    grid1_u2_ = s.grid.u2;
    grid2_u1_ = s.grid.grid2_u1;
    grid2_u2_ = s.grid.grid2_u2;
    grid2_v1_ = s.grid.v1;
    grid2_v2_ = s.grid.v2;
  }

  EvalVertex eval_coord1(double u) const;
  EvalVertex eval_coord2(double u, double v) const;
  EvalVertex eval_point1(int i) const { return eval_coord1(grid_u(i)); }
  EvalVertex eval_point2(int i, int j) const { return eval_coord2(grid_u2(i), grid_v2(j)); }
  // kFill is not a 1D mode (GL_INVALID_ENUM): kInvalidArgument.
  std::vector<EvalBatch> eval_mesh1(EvalMeshMode mode, int i1, int i2) const;
  std::vector<EvalBatch> eval_mesh2(EvalMeshMode mode, int i1, int i2, int j1, int j2) const;

 private:
  static std::size_t index(MapTarget t) { return static_cast<std::size_t>(t); }
  double grid_u(int i) const;
  double grid_u2(int i) const;
  double grid_v2(int j) const;
  // The highest enabled map among the targets, first-listed winning ties.
  template <typename MapT>
  const MapT* pick(const std::array<std::optional<MapT>, kMapTargets>& maps,
                   const std::array<bool, kMapTargets>& enabled,
                   std::initializer_list<MapTarget> targets) const;

  std::array<std::optional<Map1>, kMapTargets> maps1_;
  std::array<std::optional<Map2>, kMapTargets> maps2_;
  std::array<bool, kMapTargets> enabled1_{}, enabled2_{};
  bool auto_normal_ = false;
  int grid1_n_ = 1, grid2_nu_ = 1, grid2_nv_ = 1;
  double grid1_u1_ = 0, grid1_u2_ = 1, grid2_u1_ = 0, grid2_u2_ = 1, grid2_v1_ = 0, grid2_v2_ = 1;
};

// The quad strips of an EvalMesh2 fill as triangles, two per quad in GL's order: for the quad of
// strip vertices a = 2k, b = 2k + 1, c = 2k + 2, d = 2k + 3, the triangles (a, b, d) and
// (a, d, c); positions projected by w, with normals, colours and texture coordinates where given.
Mesh eval_triangles(std::span<const EvalBatch> batches);

}  // namespace facet::geom
