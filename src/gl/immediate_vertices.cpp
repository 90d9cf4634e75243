// Immediate mode's compact vertex arrays (immediate_vertices.hpp).
#include "facet/gl/immediate_vertices.hpp"

namespace facet::gl {

void ImmediateVertices::clear() noexcept {
  varying_ = 0;
  positions_.clear();
  colors_.clear();
  secondary_colors_.clear();
  normals_.clear();
  fog_coords_.clear();
  edge_flags_.clear();
  materials_.clear();
  for (auto& t : tex_coords_) t.clear();
}

void ImmediateVertices::vary(int a, const CurrentGroup& current, std::uint16_t material) {
  varying_ |= 1u << a;
  const std::size_t n = size();
  switch (a) {
    case kColor:
      return colors_.assign(n, current.color);
    case kSecondaryColor:
      return secondary_colors_.assign(n, current.secondary_color);
    case kNormal:
      return normals_.assign(n, current.normal);
    case kFogCoord:
      return fog_coords_.assign(n, current.fog_coord);
    case kEdgeFlag:
      return edge_flags_.assign(n, current.edge_flag);
    case kMaterial:
      return materials_.assign(n, material);
    default: {
      const auto u = static_cast<std::size_t>(a - kTexCoord);
      return tex_coords_[u].assign(n, current.tex_coords[u]);
    }
  }
}

void ImmediateVertices::add(const FixedVertex& v, const glm::vec4& position,
                            const CurrentGroup& current, std::uint16_t material) {
  // (Each attribute that differs from the current value the vertices so far were given.)
  const auto differs = [&](int a, bool differ) {
    if (differ && (varying_ >> a & 1) == 0) vary(a, current, material);
  };
  differs(kColor, v.color != current.color);
  differs(kSecondaryColor, v.secondary_color != current.secondary_color);
  differs(kNormal, v.normal != current.normal);
  differs(kFogCoord, v.fog_coord != current.fog_coord);
  differs(kEdgeFlag, v.edge_flag != current.edge_flag);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const auto i = static_cast<std::size_t>(u);
    differs(kTexCoord + u, v.tex_coords[i] != current.tex_coords[i]);
  }
  positions_.push_back(position);
  if (varying_ != 0) add_varying(v, material);
}

}  // namespace facet::gl
