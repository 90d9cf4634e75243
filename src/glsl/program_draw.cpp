// A draw with a GLSL program (program_draw.hpp): the program's vertex shader as a batch shader
// of the pipeline's vertex stage, its fragment shader as one of program_stages.hpp's, and the
// renderer's draw for the fewest varyings that hold the program's.
#include "facet/glsl/program_draw.hpp"

#include <algorithm>
#include <bit>
#include <vector>

#include "facet/pipeline/renderer.hpp"
#include "program_stages.hpp"

namespace facet::glsl {

namespace {

template <int N>
struct ProgramVertexShader {
  const ProgramDraw* draw;
  int position = -1, vertex_id = -1, instance_id = -1;  // slots, −1 where unused
  int point_size = -1, size_varying = -1;  // gl_PointSize's slot, and where the size goes
  // The user clip planes' distances, varyings from clip_varying on (clip::UserPlanes::varying):
  // of plane planes[j], from gl_ClipDistance's slots or as the plane's eye-space equation
  // against gl_ClipVertex.
  int clip_distance = -1, clip_distances = 0, clip_vertex = -1;  // slots, and the array's size
  int clip_varying = -1, clip_count = 0;
  std::array<int, clip::UserPlanes::kMax> planes{};

  // The distance of plane planes[j] of vertex lane `lane`.
  float clip_distance_of(int j, const std::uint32_t* outputs, int lane) const {
    const auto at = [&](int slot) {
      return std::bit_cast<float>(
          outputs[static_cast<std::size_t>(slot) * kMaxLanes + static_cast<std::size_t>(lane)]);
    };
    const int i = planes[static_cast<std::size_t>(j)];
    if (clip_distance >= 0) return i < clip_distances ? at(clip_distance + i) : 0.0f;
    const glm::vec4& e = draw->eye_planes[static_cast<std::size_t>(i)];
    return e.x * at(clip_vertex) + e.y * at(clip_vertex + 1) + e.z * at(clip_vertex + 2) +
           e.w * at(clip_vertex + 3);
  }

  void shade(std::size_t first, std::size_t last, int instance,
             pipeline::ShadedVertex<N>* out) const {
    const Program& p = *draw->program;
    const Function& code = p.vertex().code;
    thread_local std::vector<std::uint32_t> inputs, outputs;
    inputs.assign(static_cast<std::size_t>(code.slot_count(Storage::kInput)) * kMaxLanes, 0);
    outputs.resize(static_cast<std::size_t>(code.slot_count(Storage::kOutput)) * kMaxLanes);
    const auto at = [](std::uint32_t slot, int lane) {
      return static_cast<std::size_t>(slot) * kMaxLanes + static_cast<std::size_t>(lane);
    };
    for (std::size_t base = first; base < last; base += kMaxLanes) {
      const int n = static_cast<int>(std::min<std::size_t>(kMaxLanes, last - base));
      draw->fetch(draw->fetch_context, base, n, instance, inputs.data());
      for (int l = 0; l < n; ++l) {
        if (vertex_id >= 0)
          inputs[at(static_cast<std::uint32_t>(vertex_id), l)] =
              static_cast<std::uint32_t>(draw->first_vertex + base + static_cast<std::size_t>(l));
        if (instance_id >= 0)
          inputs[at(static_cast<std::uint32_t>(instance_id), l)] =
              static_cast<std::uint32_t>(instance);
      }
      p.vertex_code().run((1u << n) - 1,
                          {inputs.data(), outputs.data(), draw->vertex_uniforms, draw->textures});
      for (int l = 0; l < n; ++l) {
        pipeline::ShadedVertex<N>& v = out[base - first + static_cast<std::size_t>(l)];
        v.position = {0, 0, 0, 1};
        if (position >= 0)
          for (int k = 0; k < 4; ++k)
            v.position[k] =
                std::bit_cast<float>(outputs[at(static_cast<std::uint32_t>(position + k), l)]);
        v.varyings.fill(0);
        for (const Varying& x : p.varyings())
          for (int k = 0; k < x.components; ++k) {
            const auto u = static_cast<std::uint32_t>(k);
            v.varyings[static_cast<std::size_t>(x.varying + k)] =
                std::bit_cast<float>(outputs[at(x.vertex_slot + u, l)]);
            if (x.back_varying >= 0)
              v.varyings[static_cast<std::size_t>(x.back_varying + k)] =
                  std::bit_cast<float>(outputs[at(x.back_vertex_slot + u, l)]);
          }
        for (int j = 0; j < clip_count; ++j)
          v.varyings[static_cast<std::size_t>(clip_varying + j)] =
              clip_distance_of(j, outputs.data(), l);
        if (size_varying >= 0) {
          const float size =
              std::bit_cast<float>(outputs[at(static_cast<std::uint32_t>(point_size), l)]);
          // (NaN to the smallest.)
          v.varyings[static_cast<std::size_t>(size_varying)] =
              size >= 1 ? std::min(size, draw->max_point_size) : 1.0f;
        }
      }
    }
  }
};

pipeline::Interpolation interpolation(Interpolation i) {
  switch (i) {
    case Interpolation::kFlat:
      return pipeline::Interpolation::kFlat;
    case Interpolation::kNoPerspective:
      return pipeline::Interpolation::kNoPerspective;
    default:
      return pipeline::Interpolation::kSmooth;
  }
}

// Whether the vertex shader's gl_PointSize sizes the draw's points (one more varying holds it).
bool sizes_points(const ProgramDraw& d) {
  return d.program_point_size && d.program->vertex().output("gl_PointSize") != nullptr;
}

// The user clip planes that clip the vertex shader's own distances (gl_ClipDistance or
// gl_ClipVertex), each one more varying; none where it writes neither (the renderer state's
// clip-space planes then clip gl_Position).
int clip_varyings(const ProgramDraw& d) {
  const Shader& vs = d.program->vertex();
  const auto written = [&](const char* name) {
    const Variable* v = vs.output(name);
    return v != nullptr && v->used;
  };
  if (!written("gl_ClipDistance") && !written("gl_ClipVertex")) return 0;
  return std::popcount(d.clip_planes);
}

// Whether the program gives draw buffers colours of their own (gl_FragData, or outputs at several
// locations), rather than one colour to all (gl_FragColor) or to draw buffer 0 alone.
bool writes_draw_buffers_apart(const Program& p) {
  const auto& c = p.colors();
  for (std::size_t k = 1; k < c.size(); ++k)
    if (c[k] && (!c[0] || c[k]->slot != c[0]->slot)) return true;
  return false;
}

template <int N>
void draw_with(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const ProgramDraw& d) {
  const Program& p = *d.program;
  ProgramVertexShader<N> vs{&d};
  if (const Variable* v = p.vertex().output("gl_Position")) vs.position = static_cast<int>(v->slot);
  if (const Variable* v = p.vertex().input("gl_VertexID")) vs.vertex_id = static_cast<int>(v->slot);
  if (const Variable* v = p.vertex().input("gl_InstanceID"))
    vs.instance_id = static_cast<int>(v->slot);
  pipeline::VaryingLayout<N> layout;
  layout.derivatives = p.fragment().derivatives;
  for (const Varying& v : p.varyings())
    for (int k = 0; k < v.components; ++k) {
      layout.modes[static_cast<std::size_t>(v.varying + k)] = interpolation(v.interpolation);
      if (v.back_varying >= 0)
        layout.modes[static_cast<std::size_t>(v.back_varying + k)] = interpolation(v.interpolation);
    }
  if (sizes_points(d)) {
    vs.point_size = static_cast<int>(p.vertex().output("gl_PointSize")->slot);
    vs.size_varying = p.varying_floats();
    layout.modes[static_cast<std::size_t>(vs.size_varying)] = pipeline::Interpolation::kFlat;
    renderer.state().point_size_varying = vs.size_varying;
  }
  if (const int count = clip_varyings(d); count > 0) {
    if (const Variable* v = p.vertex().output("gl_ClipDistance"); v != nullptr && v->used) {
      vs.clip_distance = static_cast<int>(v->slot);
      vs.clip_distances = std::max(v->array_size, 1);
    } else {
      vs.clip_vertex = static_cast<int>(p.vertex().output("gl_ClipVertex")->slot);
    }
    vs.clip_varying = p.varying_floats() + (sizes_points(d) ? 1 : 0);
    vs.clip_count = count;
    clip::UserPlanes& user = renderer.state().clip_planes;
    user = {};
    for (int i = 0; i < clip::UserPlanes::kMax; ++i) {
      if ((d.clip_planes >> i & 1) == 0) continue;
      vs.planes[static_cast<std::size_t>(user.count)] = i;
      user.varying[static_cast<std::size_t>(user.count)] = vs.clip_varying + user.count;
      ++user.count;
    }
  }
  const ProgramFragmentShader<N> fs{&d, FragmentInputs::of(p)};
  const auto vertices = pipeline::VertexStage<N>::of_batches(vs);
  if (writes_draw_buffers_apart(p) && fb.color_attachments() > 1) {
    const ProgramColorsShader<N> colors{fs};
    return renderer.draw_stages<N>(fb, vertices, d.vertex_count, d.indices, d.primitive,
                                   d.restart_index, d.instances,
                                   pipeline::FragmentStage<N>::of(colors), layout);
  }
  if (p.fragment().discards || fs.writes_depth())
    return renderer.draw_stages<N>(fb, vertices, d.vertex_count, d.indices, d.primitive,
                                   d.restart_index, d.instances, pipeline::FragmentStage<N>::of(fs),
                                   layout);
  const ProgramLaneShader<N> lanes{fs};
  renderer.draw_stages<N>(fb, vertices, d.vertex_count, d.indices, d.primitive, d.restart_index,
                          d.instances, pipeline::FragmentStage<N>::of(lanes), layout);
}

}  // namespace

void draw(pipeline::Renderer& renderer, pipeline::Framebuffer& fb, const ProgramDraw& d) {
  const int floats = d.program->varying_floats() + (sizes_points(d) ? 1 : 0) + clip_varyings(d);
#define FACET_GLSL_DRAW(N) \
  if (floats <= N) return draw_with<N>(renderer, fb, d);
  FACET_GLSL_VARYING_COUNTS(FACET_GLSL_DRAW)
#undef FACET_GLSL_DRAW
}

}  // namespace facet::glsl
