// A linked program as the pipeline's shaders, for N varyings: the vertex shader a batch shader
// of VertexStage (program_draw.cpp), the fragment shader per fragment (where it may discard)
// or over the rasterizer's lanes (where it does not). The interpreter runs them; the lanes of
// the rasterizer become the interpreter's lanes.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"
#include "facet/glsl/program_draw.hpp"
#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/shader.hpp"

namespace facet::glsl {

// Where the fragment stage's built-in inputs lie, −1 where it reads none.
struct FragmentBuiltins {
  int frag_coord = -1, front_facing = -1, point_coord = -1;

  static FragmentBuiltins of(const Shader& fs) {
    FragmentBuiltins b;
    if (const Variable* v = fs.input("gl_FragCoord")) b.frag_coord = static_cast<int>(v->slot);
    if (const Variable* v = fs.input("gl_FrontFacing")) b.front_facing = static_cast<int>(v->slot);
    if (const Variable* v = fs.input("gl_PointCoord")) b.point_coord = static_cast<int>(v->slot);
    return b;
  }
};

template <int N>
struct ProgramFragmentShader {
  const ProgramDraw* draw;
  FragmentBuiltins builtins;

  static std::vector<std::uint32_t>& inputs(const Program& p) {
    thread_local std::vector<std::uint32_t> in;
    in.resize(static_cast<std::size_t>(p.fragment().code.slot_count(Storage::kInput)) * kMaxLanes);
    return in;
  }
  static std::vector<std::uint32_t>& outputs(const Program& p) {
    thread_local std::vector<std::uint32_t> out;
    out.assign(static_cast<std::size_t>(p.fragment().code.slot_count(Storage::kOutput)) * kMaxLanes,
               0);
    return out;
  }
  static void put(std::vector<std::uint32_t>& in, int slot, int lane, float x) {
    in[static_cast<std::size_t>(slot) * kMaxLanes + static_cast<std::size_t>(lane)] =
        std::bit_cast<std::uint32_t>(x);
  }
  // The colour of draw buffer 0 in lane l: (0, 0, 0, 1) where the shader writes none.
  static glm::vec4 color(const Program& p, const std::vector<std::uint32_t>& out, int l) {
    glm::vec4 c{0, 0, 0, 1};
    if (const auto& o = p.colors()[0]) {
      for (int k = 0; k < o->components; ++k)
        c[k] = std::bit_cast<float>(
            out[(o->slot + static_cast<std::size_t>(k)) * kMaxLanes + static_cast<std::size_t>(l)]);
    }
    return c;
  }

  bool operator()(pipeline::Fragment<N>& f, glm::vec4& c) const {
    const Program& p = *draw->program;
    std::vector<std::uint32_t>& in = inputs(p);
    std::vector<std::uint32_t>& out = outputs(p);
    for (const Varying& v : p.varyings())
      for (int k = 0; k < v.components; ++k)
        put(in, static_cast<int>(v.fragment_slot) + k, 0,
            f.varyings[static_cast<std::size_t>(v.varying + k)]);
    if (builtins.frag_coord >= 0)
      for (int k = 0; k < 4; ++k) put(in, builtins.frag_coord + k, 0, f.frag_coord[k]);
    if (builtins.front_facing >= 0)
      in[static_cast<std::size_t>(builtins.front_facing) * kMaxLanes] = f.front_facing ? 1 : 0;
    if (builtins.point_coord >= 0)
      for (int k = 0; k < 2; ++k) put(in, builtins.point_coord + k, 0, f.point_coord[k]);
    const unsigned kept =
        p.fragment_code().run(1, {in.data(), out.data(), draw->fragment_uniforms});
    c = color(p, out, 0);
    return (kept & 1) != 0;
  }
};

// The same shader for a program that never discards, over the lanes of the rasterizer.
template <int N>
struct ProgramLaneShader : ProgramFragmentShader<N> {
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const pipeline::FragmentLanes<N, V>& f,
                                     pipeline::ColorLanes<V>& c) const {
    constexpr int kW = simd::kWidth<V>;
    const Program& p = *this->draw->program;
    std::vector<std::uint32_t>& in = this->inputs(p);
    std::vector<std::uint32_t>& out = this->outputs(p);
    for (const Varying& v : p.varyings())
      for (int k = 0; k < v.components; ++k)
        for (int l = 0; l < kW; ++l)
          this->put(in, static_cast<int>(v.fragment_slot) + k, l,
                    f.varyings[static_cast<std::size_t>(v.varying + k)][l]);
    const FragmentBuiltins& b = this->builtins;
    for (int l = 0; l < kW; ++l) {
      if (b.frag_coord >= 0) {
        this->put(in, b.frag_coord, l, f.x[l]);
        this->put(in, b.frag_coord + 1, l, f.y[l]);
        this->put(in, b.frag_coord + 2, l, f.z[l]);
        this->put(in, b.frag_coord + 3, l, f.inv_w[l]);
      }
      if (b.front_facing >= 0)
        in[static_cast<std::size_t>(b.front_facing) * kMaxLanes + static_cast<std::size_t>(l)] =
            f.front_facing ? 1 : 0;
    }
    p.fragment_code().run((1u << kW) - 1, {in.data(), out.data(), this->draw->fragment_uniforms});
    for (int l = 0; l < kW; ++l) {
      const glm::vec4 col = this->color(p, out, l);
      c.r[l] = col.r;
      c.g[l] = col.g;
      c.b[l] = col.b;
      c.a[l] = col.a;
    }
  }
};

}  // namespace facet::glsl

// The varying counts a program's draw is compiled for (program_draw.cpp): the fewest of them
// that holds its varyings.
#define FACET_GLSL_VARYING_COUNTS(X) X(4) X(16) X(64)

#define FACET_GLSL_EXTERN_STAGES(N)                                        \
  FACET_EXTERN_FRAGMENT_STAGE(N, ::facet::glsl::ProgramFragmentShader<N>); \
  FACET_EXTERN_FRAGMENT_STAGE(N, ::facet::glsl::ProgramLaneShader<N>);
FACET_GLSL_VARYING_COUNTS(FACET_GLSL_EXTERN_STAGES)
#undef FACET_GLSL_EXTERN_STAGES
