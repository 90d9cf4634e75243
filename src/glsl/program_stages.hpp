// A linked program as the pipeline's shaders, for N varyings: the vertex shader a batch shader
// of VertexStage (program_draw.cpp), the fragment shader per fragment (where it may discard)
// or over the rasterizer's lanes (where it does not). The interpreter runs them; the lanes of
// the rasterizer become the interpreter's lanes.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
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

  // This thread's inputs, cleared: an input no one gives (a fixed-function varying the vertex
  // shader does not write) reads 0, whatever ran on the thread before.
  static std::vector<std::uint32_t>& inputs(const Program& p) {
    thread_local std::vector<std::uint32_t> in;
    in.assign(static_cast<std::size_t>(p.fragment().code.slot_count(Storage::kInput)) * kMaxLanes,
              0);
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
  // The colour of draw buffer k in lane l: (0, 0, 0, 1) where the shader writes none.
  static glm::vec4 color(const Program& p, const std::vector<std::uint32_t>& out, int l,
                         int k = 0) {
    glm::vec4 c{0, 0, 0, 1};
    if (const auto& o = p.colors()[static_cast<std::size_t>(k)]) {
      for (int i = 0; i < o->components; ++i)
        c[i] = std::bit_cast<float>(
            out[(o->slot + static_cast<std::size_t>(i)) * kMaxLanes + static_cast<std::size_t>(l)]);
    }
    return c;
  }

  // Runs the shader for one fragment; where it takes derivatives, with the rest of its 2×2
  // quad in three more lanes (its varyings moved along the fragment's derivatives), lanes 0
  // and 1 the quad's even row. The fragment's lane, or −1 where it was discarded.
  int shade(pipeline::Fragment<N>& f, std::vector<std::uint32_t>& out) const {
    const Program& p = *draw->program;
    std::vector<std::uint32_t>& in = inputs(p);
    const bool quad = p.fragment().derivatives;
    const int x = static_cast<int>(std::floor(f.frag_coord.x)),
              y = static_cast<int>(std::floor(f.frag_coord.y));
    const int own = quad ? (y & 1) * 2 + (x & 1) : 0;
    for (int l = 0; l < (quad ? 4 : 1); ++l) {
      const float dx = quad ? static_cast<float>((l & 1) - (x & 1)) : 0.0f;
      const float dy = quad ? static_cast<float>((l >> 1) - (y & 1)) : 0.0f;
      for (const Varying& v : p.varyings())
        for (int k = 0; k < v.components; ++k) {
          const auto i = static_cast<std::size_t>(v.varying + k);
          put(in, static_cast<int>(v.fragment_slot) + k, l,
              l == own ? f.varyings[i] : f.varyings[i] + dx * f.ddx[i] + dy * f.ddy[i]);
        }
      if (builtins.frag_coord >= 0) {
        put(in, builtins.frag_coord, l, f.frag_coord.x + dx);
        put(in, builtins.frag_coord + 1, l, f.frag_coord.y + dy);
        put(in, builtins.frag_coord + 2, l, f.frag_coord.z);
        put(in, builtins.frag_coord + 3, l, f.frag_coord.w);
      }
      if (builtins.front_facing >= 0)
        in[static_cast<std::size_t>(builtins.front_facing) * kMaxLanes +
           static_cast<std::size_t>(l)] = f.front_facing ? 1 : 0;
      if (builtins.point_coord >= 0) {
        put(in, builtins.point_coord, l, f.point_coord.x);
        put(in, builtins.point_coord + 1, l,
            draw->point_coord_lower_left ? 1 - f.point_coord.y : f.point_coord.y);
      }
    }
    LaneData data{in.data(), out.data(), draw->fragment_uniforms, draw->textures};
    if (quad) data.quad_row = 2;
    const unsigned kept = p.fragment_code().run(quad ? 0xfu : 1u, data);
    return (kept >> own & 1) != 0 ? own : -1;
  }

  bool operator()(pipeline::Fragment<N>& f, glm::vec4& c) const {
    const Program& p = *draw->program;
    std::vector<std::uint32_t>& out = outputs(p);
    const int lane = shade(f, out);
    if (lane < 0) return false;
    c = color(p, out, lane);
    return true;
  }
};

// The same shader for a program that writes several draw buffers, each its own colour.
template <int N>
struct ProgramColorsShader : ProgramFragmentShader<N> {
  bool operator()(pipeline::Fragment<N>& f,
                  pipeline::FragmentColors<kMaxDrawBuffers>& colors) const {
    const Program& p = *this->draw->program;
    std::vector<std::uint32_t>& out = this->outputs(p);
    const int lane = this->shade(f, out);
    if (lane < 0) return false;
    for (int k = 0; k < kMaxDrawBuffers; ++k)
      colors[static_cast<std::size_t>(k)] = this->color(p, out, lane, k);
    return true;
  }
};

// The same shader for a program that never discards, over the lanes of the rasterizer.
template <int N>
struct ProgramLaneShader : ProgramFragmentShader<N> {
  // The lanes of one row; where the shader takes derivatives, with the quads' other row in as
  // many lanes again (the varyings moved by their derivative down the quad).
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const pipeline::FragmentLanes<N, V>& f,
                                     pipeline::ColorLanes<V>& c) const {
    constexpr int kW = simd::kWidth<V>;
    const Program& p = *this->draw->program;
    std::vector<std::uint32_t>& in = this->inputs(p);
    std::vector<std::uint32_t>& out = this->outputs(p);
    const bool quad = p.fragment().derivatives;
    const bool even = (static_cast<int>(std::floor(f.y[0])) & 1) == 0;
    const float down = even ? 1.0f : -1.0f;  // from this row to the quads' other row
    for (int row = 0; row < (quad ? 2 : 1); ++row) {
      const float step = row == 0 ? 0.0f : down;
      for (const Varying& v : p.varyings())
        for (int k = 0; k < v.components; ++k) {
          const auto i = static_cast<std::size_t>(v.varying + k);
          for (int l = 0; l < kW; ++l)
            this->put(in, static_cast<int>(v.fragment_slot) + k, row * kW + l,
                      row == 0 ? f.varyings[i][l] : f.varyings[i][l] + step * f.ddy[i][l]);
        }
      const FragmentBuiltins& b = this->builtins;
      for (int l = 0; l < kW; ++l) {
        const int lane = row * kW + l;
        if (b.frag_coord >= 0) {
          this->put(in, b.frag_coord, lane, f.x[l]);
          this->put(in, b.frag_coord + 1, lane, f.y[l] + step);
          this->put(in, b.frag_coord + 2, lane, f.z[l]);
          this->put(in, b.frag_coord + 3, lane, f.inv_w[l]);
        }
        if (b.front_facing >= 0)
          in[static_cast<std::size_t>(b.front_facing) * kMaxLanes +
             static_cast<std::size_t>(lane)] = f.front_facing ? 1 : 0;
      }
    }
    LaneData data{in.data(), out.data(), this->draw->fragment_uniforms, this->draw->textures};
    if (quad) {
      data.quad_row = kW;
      data.even_row_first = even;
    }
    p.fragment_code().run(quad ? (1u << (2 * kW)) - 1 : (1u << kW) - 1, data);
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
  FACET_EXTERN_FRAGMENT_STAGE(N, ::facet::glsl::ProgramColorsShader<N>);   \
  FACET_EXTERN_FRAGMENT_STAGE(N, ::facet::glsl::ProgramLaneShader<N>);
FACET_GLSL_VARYING_COUNTS(FACET_GLSL_EXTERN_STAGES)
#undef FACET_GLSL_EXTERN_STAGES
