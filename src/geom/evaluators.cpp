// OpenGL's evaluators (evaluators.hpp).
#include "facet/geom/evaluators.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "facet/core/error.hpp"

namespace facet::geom {
namespace {

void check_map(double u1, double u2, int stride, int order, int dimension, const char* what) {
  if (!std::isfinite(u1) || !std::isfinite(u2) || u1 == u2)
    throw_invalid_argument(what, "", "needs a domain with u1 ≠ u2, both finite");
  if (stride < dimension)
    throw_invalid_argument(what, stride, str_cat("stride must be at least ", dimension));
  if (order < 1 || order > kMaxEvalOrder)
    throw_invalid_argument(what, order, str_cat("order must be in [1, ", kMaxEvalOrder, "]"));
}

// de Casteljau over `n` values of dvec4 at t, and the first derivative (in t).
void casteljau(std::vector<glm::dvec4>& row, double t, glm::dvec4* value, glm::dvec4* derivative) {
  const std::size_t n = row.size();
  // Reduce to two points: their difference is the derivative over (n − 1).
  for (std::size_t r = 1; r + 1 < n; ++r)
    for (std::size_t k = 0; k + r < n; ++k) row[k] = (1 - t) * row[k] + t * row[k + 1];
  if (n == 1) {
    *value = row[0];
    if (derivative) *derivative = glm::dvec4(0);
    return;
  }
  *value = (1 - t) * row[0] + t * row[1];
  if (derivative) *derivative = static_cast<double>(n - 1) * (row[1] - row[0]);
}

glm::dvec4 load(const std::vector<double>& points, std::size_t at, int dimension) {
  glm::dvec4 v(0);
  for (int c = 0; c < dimension; ++c) v[c] = points[at + static_cast<std::size_t>(c)];
  return v;
}

}  // namespace

int map_dimension(MapTarget target) {
  static constexpr int kDimension[kMapTargets] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
  return kDimension[static_cast<std::size_t>(target)];
}

Map1 Map1::make(MapTarget target, double u1, double u2, int stride, int order,
                std::span<const double> data) {
  const int k = map_dimension(target);
  check_map(u1, u2, stride, order, k, "glMap1");
  const std::size_t need = static_cast<std::size_t>((order - 1) * stride + k);
  if (data.size() < need)
    throw_invalid_argument("glMap1", data.size(), str_cat("needs ", need, " values"));
  Map1 m{u1, u2, order, k, {}};
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) m.points.push_back(data[static_cast<std::size_t>(i * stride + c)]);
  return m;
}

glm::dvec4 Map1::evaluate(double u) const {
  std::vector<glm::dvec4> row;
  for (int i = 0; i < order; ++i)
    row.push_back(load(points, static_cast<std::size_t>(i * dimension), dimension));
  glm::dvec4 value;
  casteljau(row, (u - u1) / (u2 - u1), &value, nullptr);
  return value;
}

Map2 Map2::make(MapTarget target, double u1, double u2, int ustride, int uorder, double v1,
                double v2, int vstride, int vorder, std::span<const double> data) {
  const int k = map_dimension(target);
  check_map(u1, u2, ustride, uorder, k, "glMap2 (u)");
  check_map(v1, v2, vstride, vorder, k, "glMap2 (v)");
  const std::size_t need =
      static_cast<std::size_t>((uorder - 1) * ustride + (vorder - 1) * vstride + k);
  if (data.size() < need)
    throw_invalid_argument("glMap2", data.size(), str_cat("needs ", need, " values"));
  Map2 m{u1, u2, v1, v2, uorder, vorder, k, {}};
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        m.points.push_back(data[static_cast<std::size_t>(i * ustride + j * vstride + c)]);
  return m;
}

Map2::Value Map2::evaluate(double u, double v) const {
  const double s = (u - u1) / (u2 - u1), t = (v - v1) / (v2 - v1);
  // Each row i along v at t (value and v-derivative), then along u.
  std::vector<glm::dvec4> values, dvs;
  for (int i = 0; i < uorder; ++i) {
    std::vector<glm::dvec4> row;
    for (int j = 0; j < vorder; ++j)
      row.push_back(
          load(points, static_cast<std::size_t>((i * vorder + j) * dimension), dimension));
    glm::dvec4 p, dp;
    casteljau(row, t, &p, &dp);
    values.push_back(p);
    dvs.push_back(dp);
  }
  Value out;
  casteljau(values, s, &out.p, &out.du);
  glm::dvec4 unused;
  casteljau(dvs, s, &out.dv, &unused);
  out.du /= (u2 - u1);
  out.dv /= (v2 - v1);
  return out;
}

void Evaluators::map1(MapTarget target, Map1 map) {
  maps1_[index(target)] = std::move(map);
}
void Evaluators::map2(MapTarget target, Map2 map) {
  maps2_[index(target)] = std::move(map);
}

void Evaluators::map_grid1(int n, double u1, double u2) {
  if (n < 1) throw_invalid_argument("glMapGrid1", n, "needs n ≥ 1");
  grid1_n_ = n;
  grid1_u1_ = u1;
  grid1_u2_ = u2;
}

void Evaluators::map_grid2(int nu, double u1, double u2, int nv, double v1, double v2) {
  if (nu < 1 || nv < 1) throw_invalid_argument("glMapGrid2", std::min(nu, nv), "needs n ≥ 1");
  grid2_nu_ = nu;
  grid2_nv_ = nv;
  grid2_u1_ = u1;
  grid2_u2_ = u2;
  grid2_v1_ = v1;
  grid2_v2_ = v2;
}

double Evaluators::grid_u(int i) const {
  return i == grid1_n_ ? grid1_u2_ : grid1_u1_ + i * (grid1_u2_ - grid1_u1_) / grid1_n_;
}
double Evaluators::grid_u2(int i) const {
  return i == grid2_nu_ ? grid2_u2_ : grid2_u1_ + i * (grid2_u2_ - grid2_u1_) / grid2_nu_;
}
double Evaluators::grid_v2(int j) const {
  return j == grid2_nv_ ? grid2_v2_ : grid2_v1_ + j * (grid2_v2_ - grid2_v1_) / grid2_nv_;
}

template <typename MapT>
const MapT* Evaluators::pick(const std::array<std::optional<MapT>, kMapTargets>& maps,
                             const std::array<bool, kMapTargets>& enabled,
                             std::initializer_list<MapTarget> targets) const {
  const MapT* best = nullptr;
  for (MapTarget t : targets) {
    const std::optional<MapT>& m = maps[index(t)];
    if (enabled[index(t)] && m && (!best || m->dimension > best->dimension)) best = &*m;
  }
  return best;
}

namespace {

constexpr std::initializer_list<MapTarget> kVertexTargets = {MapTarget::kVertex3,
                                                             MapTarget::kVertex4};
constexpr std::initializer_list<MapTarget> kTexTargets = {
    MapTarget::kTexCoord1, MapTarget::kTexCoord2, MapTarget::kTexCoord3, MapTarget::kTexCoord4};

// A map's value as the attribute GL makes of it: missing components from (0, 0, 0, 1).
glm::dvec4 as_attribute(glm::dvec4 v, int dimension) {
  if (dimension < 4) v.w = 1;
  return v;
}

}  // namespace

EvalVertex Evaluators::eval_coord1(double u) const {
  EvalVertex out;
  if (const Map1* m = pick(maps1_, enabled1_, kVertexTargets))
    out.position = as_attribute(m->evaluate(u), m->dimension);
  if (const Map1* m = pick(maps1_, enabled1_, {MapTarget::kColor4})) out.color = m->evaluate(u);
  if (const Map1* m = pick(maps1_, enabled1_, {MapTarget::kNormal}))
    out.normal = glm::dvec3(m->evaluate(u));
  if (const Map1* m = pick(maps1_, enabled1_, kTexTargets))
    out.texcoord = as_attribute(m->evaluate(u), m->dimension);
  if (const Map1* m = pick(maps1_, enabled1_, {MapTarget::kIndex})) out.index = m->evaluate(u).x;
  return out;
}

EvalVertex Evaluators::eval_coord2(double u, double v) const {
  EvalVertex out;
  if (const Map2* m = pick(maps2_, enabled2_, kVertexTargets)) {
    const Map2::Value p = m->evaluate(u, v);
    out.position = as_attribute(p.p, m->dimension);
    if (auto_normal_) {
      // Of the projected point for a four-component map: (x/w)′ = (x′ − (x/w)·w′)/w.
      glm::dvec3 du(p.du), dv(p.dv);
      if (m->dimension == 4) {
        const glm::dvec3 x = glm::dvec3(p.p) / p.p.w;
        du = (du - p.du.w * x) / p.p.w;
        dv = (dv - p.dv.w * x) / p.p.w;
      }
      const glm::dvec3 n = glm::cross(du, dv);
      const double len = glm::length(n);
      out.normal = len > 0 ? n / len : n;
    }
  }
  if (const Map2* m = pick(maps2_, enabled2_, {MapTarget::kColor4}))
    out.color = m->evaluate(u, v).p;
  // An enabled normal map gives the normal when auto-normal does not.
  if (const Map2* m = pick(maps2_, enabled2_, {MapTarget::kNormal}); m && !out.normal)
    out.normal = glm::dvec3(m->evaluate(u, v).p);
  if (const Map2* m = pick(maps2_, enabled2_, kTexTargets))
    out.texcoord = as_attribute(m->evaluate(u, v).p, m->dimension);
  if (const Map2* m = pick(maps2_, enabled2_, {MapTarget::kIndex}))
    out.index = m->evaluate(u, v).p.x;
  return out;
}

std::vector<EvalBatch> Evaluators::eval_mesh1(EvalMeshMode mode, int i1, int i2) const {
  if (mode == EvalMeshMode::kFill)
    throw_invalid_argument("glEvalMesh1", "GL_FILL", "is not a 1D mode");
  EvalBatch b{mode == EvalMeshMode::kPoint ? EvalPrimitive::kPoints : EvalPrimitive::kLineStrip,
              {}};
  for (int i = i1; i <= i2; ++i) {
    EvalVertex v = eval_point1(i);
    if (v.position) b.vertices.push_back(std::move(v));
  }
  return {std::move(b)};
}

std::vector<EvalBatch> Evaluators::eval_mesh2(EvalMeshMode mode, int i1, int i2, int j1,
                                              int j2) const {
  std::vector<EvalBatch> out;
  const auto add = [](EvalBatch& b, EvalVertex v) {
    if (v.position) b.vertices.push_back(std::move(v));
  };
  if (mode == EvalMeshMode::kPoint) {
    EvalBatch& b = out.emplace_back(EvalBatch{EvalPrimitive::kPoints, {}});
    for (int j = j1; j <= j2; ++j)
      for (int i = i1; i <= i2; ++i) add(b, eval_point2(i, j));
  } else if (mode == EvalMeshMode::kLine) {
    for (int j = j1; j <= j2; ++j) {
      EvalBatch& b = out.emplace_back(EvalBatch{EvalPrimitive::kLineStrip, {}});
      for (int i = i1; i <= i2; ++i) add(b, eval_point2(i, j));
    }
    for (int i = i1; i <= i2; ++i) {
      EvalBatch& b = out.emplace_back(EvalBatch{EvalPrimitive::kLineStrip, {}});
      for (int j = j1; j <= j2; ++j) add(b, eval_point2(i, j));
    }
  } else {
    for (int j = j1; j < j2; ++j) {
      EvalBatch& b = out.emplace_back(EvalBatch{EvalPrimitive::kQuadStrip, {}});
      for (int i = i1; i <= i2; ++i) {
        add(b, eval_point2(i, j));
        add(b, eval_point2(i, j + 1));
      }
    }
  }
  return out;
}

Mesh eval_triangles(std::span<const EvalBatch> batches) {
  Mesh m;
  bool normals = false, colors = false, texcoords = false;
  for (const EvalBatch& b : batches) {
    for (const EvalVertex& v : b.vertices) {
      normals = normals || v.normal;
      colors = colors || v.color;
      texcoords = texcoords || v.texcoord;
    }
  }
  for (const EvalBatch& b : batches) {
    if (b.primitive != EvalPrimitive::kQuadStrip) continue;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const EvalVertex& v : b.vertices) {
      m.positions.emplace_back(glm::dvec3(*v.position) / v.position->w);
      if (normals) m.normals.emplace_back(v.normal.value_or(glm::dvec3(0, 0, 1)));
      if (colors) m.colors.emplace_back(v.color.value_or(glm::dvec4(1)));
      if (texcoords) m.texcoords.emplace_back(v.texcoord.value_or(glm::dvec4(0)));
    }
    for (std::uint32_t k = 0; k + 3 < b.vertices.size(); k += 2) {
      m.indices.insert(m.indices.end(), {base + k, base + k + 1, base + k + 3, base + k,
                                         base + k + 3, base + k + 2});
    }
  }
  return m;
}

}  // namespace facet::geom
