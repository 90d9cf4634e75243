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

unsigned differing_attributes(const FixedVertex& v, const CurrentGroup& current) noexcept {
  unsigned bits = 0;
  const auto differs = [&](int a, bool differ) { bits |= differ ? 1u << a : 0u; };
  differs(kColor, v.color != current.color);
  differs(kSecondaryColor, v.secondary_color != current.secondary_color);
  differs(kNormal, v.normal != current.normal);
  differs(kFogCoord, v.fog_coord != current.fog_coord);
  differs(kEdgeFlag, v.edge_flag != current.edge_flag);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const auto i = static_cast<std::size_t>(u);
    differs(kTexCoord + u, v.tex_coords[i] != current.tex_coords[i]);
  }
  return bits;
}

void ImmediateVertices::add(const FixedVertex& v, const glm::vec4& position,
                            const CurrentGroup& current, std::uint16_t material) {
  // Each attribute that differs from the current value the vertices so far were given varies,
  // this first vertex's too: the current values stay what they are.
  const unsigned differ = differing_attributes(v, current) & ~varying_;
  for (int a = 0; differ >> a != 0; ++a)
    if ((differ >> a & 1) != 0) vary(a, current, material);
  positions_.push_back(position);
  if (varying_ != 0) add_varying(v, material);
}

}  // namespace facet::gl
