// A linked program as the pipeline's shaders, for N varyings: the vertex shader a batch shader
// of VertexStage (program_draw.cpp), the fragment shader per fragment (where it may discard)
// or over the rasterizer's lanes (where it does not). The program's executables (the JIT's code,
// or the interpreter) run them; the lanes of the rasterizer become the executable's lanes.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "facet/core/lanes.hpp"
#include "facet/glsl/program_draw.hpp"
#include "facet/pipeline/fragment_stage.hpp"
#include "facet/pipeline/shader.hpp"
#include "facet/pipeline/triangle_setup.hpp"

namespace facet::glsl {

// Where the fragment stage's inputs come from besides the varyings: the built-ins' slots (−1
// where it reads none), and the input slots nothing gives (fixed-function varyings the vertex
// shader does not write), which read 0.
struct FragmentInputs {
  int frag_coord = -1, front_facing = -1, point_coord = -1;
  std::vector<std::uint32_t> unwritten;

  static FragmentInputs of(const Program& p) {
    const Shader& fs = p.fragment();
    FragmentInputs b;
    if (const Variable* v = fs.input("gl_FragCoord")) b.frag_coord = static_cast<int>(v->slot);
    if (const Variable* v = fs.input("gl_FrontFacing")) b.front_facing = static_cast<int>(v->slot);
    if (const Variable* v = fs.input("gl_PointCoord")) b.point_coord = static_cast<int>(v->slot);
    std::vector<bool> written(fs.code.slot_count(Storage::kInput), false);
    const auto mark = [&](int slot, int n) {
      for (int k = 0; k < n && slot >= 0; ++k) written[static_cast<std::size_t>(slot + k)] = true;
    };
    for (const Varying& v : p.varyings()) mark(static_cast<int>(v.fragment_slot), v.components);
    mark(b.frag_coord, 4);
    mark(b.front_facing, 1);
    mark(b.point_coord, 2);
    for (std::uint32_t s = 0; s < written.size(); ++s)
      if (!written[s]) b.unwritten.push_back(s);
    return b;
  }
};

// A fragment shader run's inputs and outputs, slot s of lane l at [s · kMaxLanes + l]: this
// thread's, reused from run to run. of() zeroes the inputs nothing gives, which the run would
// otherwise find left over (each run starts its outputs at 0 itself).
struct FragmentRun {
  std::vector<std::uint32_t> in, out;

  static FragmentRun& of(const Program& p, const FragmentInputs& inputs) {
    thread_local FragmentRun lanes;
    const Function& code = p.fragment().code;
    const std::size_t n_in = code.slot_count(Storage::kInput) * std::size_t{kMaxLanes};
    const std::size_t n_out = code.slot_count(Storage::kOutput) * std::size_t{kMaxLanes};
    if (lanes.in.size() < n_in) lanes.in.resize(n_in);
    if (lanes.out.size() < n_out) lanes.out.resize(n_out);
    for (std::uint32_t s : inputs.unwritten)
      std::fill_n(lanes.in.begin() + s * std::size_t{kMaxLanes}, kMaxLanes, 0u);
    return lanes;
  }
};

template <int N>
struct ProgramFragmentShader {
  const ProgramDraw* draw;
  FragmentInputs inputs;
  int frag_depth = -1;  // gl_FragDepth's output slot, where the shader writes it

  // Each varying component's input slot and the varyings it reads, on front faces and on back
  // ones (its back colour with two-sided colours).
  struct Source {
    int slot, front, back;
  };
  std::vector<Source> sources;

  ProgramFragmentShader(const ProgramDraw* d, FragmentInputs in) : draw(d), inputs(std::move(in)) {
    const Variable* depth = d->program->fragment().output("gl_FragDepth");
    if (depth != nullptr && depth->used) frag_depth = static_cast<int>(depth->slot);
    for (const Varying& v : d->program->varyings())
      for (int k = 0; k < v.components; ++k)
        sources.push_back({static_cast<int>(v.fragment_slot) + k, v.varying + k,
                           (d->two_side && v.back_varying >= 0 ? v.back_varying : v.varying) + k});
  }

  // (The pipeline then runs the shader before the depth test: writes_depth in shader.hpp.)
  bool writes_depth() const noexcept { return frag_depth >= 0; }

  // The varying a fragment input reads.
  static std::size_t varying(const Source& s, bool front_facing) noexcept {
    return static_cast<std::size_t>(front_facing ? s.front : s.back);
  }

  static void put(std::uint32_t* in, int slot, int lane, float x) {
    in[static_cast<std::size_t>(slot) * kMaxLanes + static_cast<std::size_t>(lane)] =
        std::bit_cast<std::uint32_t>(x);
  }
  // The colour of draw buffer k in lane l: (0, 0, 0, 1) where the shader writes none.
  static glm::vec4 color(const Program& p, const std::uint32_t* out, int l, int k = 0) {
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
  int shade(pipeline::Fragment<N>& f, FragmentRun& lanes) const {
    const Program& p = *draw->program;
    std::uint32_t* in = lanes.in.data();
    const bool quad = p.fragment().derivatives;
    const int x = static_cast<int>(std::floor(f.frag_coord.x)),
              y = static_cast<int>(std::floor(f.frag_coord.y));
    const int own = quad ? (y & 1) * 2 + (x & 1) : 0;
    for (int l = 0; l < (quad ? 4 : 1); ++l) {
      const float dx = quad ? static_cast<float>((l & 1) - (x & 1)) : 0.0f;
      const float dy = quad ? static_cast<float>((l >> 1) - (y & 1)) : 0.0f;
      for (const Source& s : sources) {
        const std::size_t i = varying(s, f.front_facing);
        put(in, s.slot, l,
            l == own ? f.varyings[i] : f.varyings[i] + dx * f.ddx[i] + dy * f.ddy[i]);
      }
      if (inputs.frag_coord >= 0) {
        put(in, inputs.frag_coord, l, f.frag_coord.x + dx);
        put(in, inputs.frag_coord + 1, l, f.frag_coord.y + dy);
        put(in, inputs.frag_coord + 2, l, f.frag_coord.z);
        put(in, inputs.frag_coord + 3, l, f.frag_coord.w);
      }
      if (inputs.front_facing >= 0)
        in[static_cast<std::size_t>(inputs.front_facing) * kMaxLanes +
           static_cast<std::size_t>(l)] = f.front_facing ? 1 : 0;
      if (inputs.point_coord >= 0) {
        put(in, inputs.point_coord, l, f.point_coord.x);
        put(in, inputs.point_coord + 1, l,
            draw->point_coord_lower_left ? 1 - f.point_coord.y : f.point_coord.y);
      }
    }
    LaneData data{in, lanes.out.data(), draw->fragment_uniforms, draw->textures};
    if (quad) data.quad_row = 2;
    const unsigned kept = p.fragment_code().run(quad ? 0xfu : 1u, data);
    if ((kept >> own & 1) == 0) return -1;
    if (frag_depth >= 0)
      f.frag_coord.z =
          std::bit_cast<float>(lanes.out[static_cast<std::size_t>(frag_depth) * kMaxLanes +
                                         static_cast<std::size_t>(own)]);
    return own;
  }

  bool operator()(pipeline::Fragment<N>& f, glm::vec4& c) const {
    const Program& p = *draw->program;
    FragmentRun& lanes = FragmentRun::of(p, inputs);
    const int lane = shade(f, lanes);
    if (lane < 0) return false;
    c = color(p, lanes.out.data(), lane);
    return true;
  }
};

// The same shader for a program that writes several draw buffers, each its own colour.
template <int N>
struct ProgramColorsShader : ProgramFragmentShader<N> {
  bool operator()(pipeline::Fragment<N>& f,
                  pipeline::FragmentColors<kMaxDrawBuffers>& colors) const {
    const Program& p = *this->draw->program;
    FragmentRun& lanes = FragmentRun::of(p, this->inputs);
    const int lane = this->shade(f, lanes);
    if (lane < 0) return false;
    for (int k = 0; k < kMaxDrawBuffers; ++k)
      colors[static_cast<std::size_t>(k)] = this->color(p, lanes.out.data(), lane, k);
    return true;
  }
};

// The same shader for a program that never discards, over the lanes of the rasterizer.
template <int N>
struct ProgramLaneShader : ProgramFragmentShader<N> {
  template <typename V>
  FACET_LANE_INLINE static void store(std::uint32_t* in, int slot, int first, V x) {
    std::memcpy(in + static_cast<std::size_t>(slot) * kMaxLanes + first, &x, sizeof x);
  }

  // The lanes of one row; where the shader takes derivatives, with the quads' other row in as
  // many lanes again (the varyings moved by their derivative down the quad).
  template <typename V>
  FACET_LANE_INLINE void shade_lanes(const pipeline::FragmentLanes<N, V>& f,
                                     pipeline::ColorLanes<V>& c) const {
    constexpr int kW = simd::kWidth<V>;
    const Program& p = *this->draw->program;
    FragmentRun& lanes = FragmentRun::of(p, this->inputs);
    std::uint32_t* in = lanes.in.data();
    const bool quad = p.fragment().derivatives;
    const bool even = (static_cast<int>(std::floor(f.y[0])) & 1) == 0;
    const V down = V{} + (even ? 1.0f : -1.0f);  // from this row to the quads' other row
    for (const auto& s : this->sources) {
      const std::size_t i = this->varying(s, f.front_facing);
      store(in, s.slot, 0, f.varyings[i]);
      if (quad) store(in, s.slot, kW, f.varyings[i] + down * f.ddy[i]);
    }
    const FragmentInputs& b = this->inputs;
    if (b.frag_coord >= 0) {
      for (int row = 0; row < (quad ? 2 : 1); ++row) {
        store(in, b.frag_coord, row * kW, f.x);
        store(in, b.frag_coord + 1, row * kW, row == 0 ? f.y : f.y + down);
        store(in, b.frag_coord + 2, row * kW, f.z);
        store(in, b.frag_coord + 3, row * kW, f.inv_w);
      }
    }
    if (b.front_facing >= 0)
      std::fill_n(in + static_cast<std::size_t>(b.front_facing) * kMaxLanes, 2 * kW,
                  f.front_facing ? 1u : 0u);
    const std::uint32_t* out = lanes.out.data();
    LaneData data{in, lanes.out.data(), this->draw->fragment_uniforms, this->draw->textures};
    if (quad) {
      data.quad_row = kW;
      data.even_row_first = even;
    }
    p.fragment_code().run(quad ? (1u << (2 * kW)) - 1 : (1u << kW) - 1, data);
    colors_of(p, out, c);
  }

  // Draw buffer 0's colours from the run's outputs: (0, 0, 0, 1) where the shader writes none.
  template <typename V>
  FACET_LANE_INLINE static void colors_of(const Program& p, const std::uint32_t* out,
                                          pipeline::ColorLanes<V>& c) {
    V* channels[4] = {&c.r, &c.g, &c.b, &c.a};
    const auto& o = p.colors()[0];
    for (int i = 0; i < 4; ++i) {
      if (o && i < o->components)
        std::memcpy(channels[i], out + (o->slot + static_cast<std::size_t>(i)) * kMaxLanes,
                    sizeof(V));
      else
        *channels[i] = V{} + (i == 3 ? 1.0f : 0.0f);
    }
  }

  // A small triangle's chunks (pipeline::ChunkFragmentShader): the run's buffers found and its
  // uniforms given once, each chunk's inputs laid out and run in turn. (Not two chunks to a run
  // of sixteen lanes: tried on AVX-512, 10-pixel triangles took 91 ms a frame against 62, best
  // of six runs; likely the core clocking down for the 512-bit instructions.)
  template <typename V>
  FACET_LANE_INLINE void shade_chunks(const pipeline::TriangleSetup<N>& t,
                                      const pipeline::ChunkLanes<V>* chunks, int count,
                                      pipeline::ColorLanes<V>* colors) const {
    constexpr int kW = simd::kWidth<V>;
    const Program& p = *this->draw->program;
    FragmentRun& lanes = FragmentRun::of(p, this->inputs);
    std::uint32_t* in = lanes.in.data();
    std::uint32_t* out = lanes.out.data();
    const LaneData data{in, out, this->draw->fragment_uniforms, this->draw->textures};
    const FragmentInputs& b = this->inputs;
    if (b.front_facing >= 0)
      std::fill_n(in + static_cast<std::size_t>(b.front_facing) * kMaxLanes, kW,
                  t.front_facing ? 1u : 0u);
    const simd::Mask<V> lane = simd::lane_index<simd::Mask<V>>();
    constexpr unsigned kLanes = (1u << kW) - 1;
    const Executable::Runs run = p.fragment_code().runs(kLanes, data);
    for (int c = 0; c < count; ++c) {
      const pipeline::ChunkLanes<V>& k = chunks[c];
      const V q = t.inv_w.at(k.l1, k.l2);
      const V w = 1.0f / q;
      for (const auto& s : this->sources)
        this->store(in, s.slot, 0,
                    pipeline::varying_at(t, this->varying(s, t.front_facing), k.l1, k.l2, w));
      if (b.frag_coord >= 0) {
        this->store(in, b.frag_coord, 0, simd::detail::to_float(lane + k.x) + 0.5f);
        this->store(in, b.frag_coord + 1, 0, V{} + (static_cast<float>(k.y) + 0.5f));
        this->store(in, b.frag_coord + 2, 0, k.z);
        this->store(in, b.frag_coord + 3, 0, q);
      }
      run(kLanes, data);
      colors_of(p, out, colors[c]);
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
