// The vertex side of a draw as the renderer calls it: shade vertices [first, last) of an
// instance into an array of ShadedVertex<N>. A VertexStage binds a vertex shader and the source
// of the draw's vertices (a typed array, or buffers through attributes) to the loop compiled for
// their types, which the renderer calls once per batch of vertices; the shader is inlined into
// that loop. So the renderer is compiled once per varying count, not once per shader.
#pragma once

#include <cstddef>
#include <type_traits>

#include "facet/pipeline/shader.hpp"

namespace facet::pipeline {

namespace detail {

// Runs vertex shader `vs` on `v`, with the instance index where the shader takes one.
template <typename VS, typename Vertex>
auto shade(VS& vs, const Vertex& v, int instance) {
  if constexpr (std::is_invocable_v<VS&, const Vertex&, int>)
    return vs(v, instance);
  else
    return vs(v);
}

}  // namespace detail

template <int N>
class VertexStage {
 public:
  // `source(i, instance)` gives vertex i of an instance; `shader` shades it. Both must outlive
  // the stage.
  template <typename Source, typename VS>
  static VertexStage of(const Source& source, const VS& shader) noexcept {
    return VertexStage(&source, &shader, &shade_with<Source, VS>);
  }

  // A stage whose shader shades whole batches itself, calling
  //
  //   shader.shade(first, last, instance, out)   (const, on several threads at once)
  //
  // for vertices [first, last) of an instance: a shader compiled at run time (a GLSL program),
  // which runs over a batch in SIMD lanes. The shader must outlive the stage.
  template <typename BatchShader>
  static VertexStage of_batches(const BatchShader& shader) noexcept {
    return VertexStage(nullptr, &shader, &shade_batches<BatchShader>);
  }

  // Shades vertices [first, last) of the instance into out[0, last − first), with a copy of
  // the shader (so a shader may keep state of its own while it runs).
  void shade(std::size_t first, std::size_t last, int instance, ShadedVertex<N>* out) const {
    shade_(source_, shader_, first, last, instance, out);
  }

 private:
  using Shade = void (*)(const void* source, const void* shader, std::size_t first,
                         std::size_t last, int instance, ShadedVertex<N>* out);

  VertexStage(const void* source, const void* shader, Shade fn) noexcept
      : source_(source), shader_(shader), shade_(fn) {}

  // (flatten: everything the shader calls is inlined into the loop, glm's matrix product
  // included, which GCC otherwise leaves a call.)
  template <typename Source, typename VS>
  [[gnu::flatten]] static void shade_with(const void* source, const void* shader, std::size_t first,
                                          std::size_t last, int instance, ShadedVertex<N>* out) {
    const Source& vertices = *static_cast<const Source*>(source);
    VS vs = *static_cast<const VS*>(shader);
    for (std::size_t i = first; i < last; ++i)
      out[i - first] = detail::shade(vs, vertices(i, instance), instance);
  }

  template <typename BatchShader>
  static void shade_batches(const void*, const void* shader, std::size_t first, std::size_t last,
                            int instance, ShadedVertex<N>* out) {
    static_cast<const BatchShader*>(shader)->shade(first, last, instance, out);
  }

  const void* source_;
  const void* shader_;
  Shade shade_;
};

}  // namespace facet::pipeline
