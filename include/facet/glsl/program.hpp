// A linked program: a vertex and a fragment shader whose interfaces are matched (each fragment
// input to the vertex output of its name, as one run of float varyings the pipeline
// interpolates), with the attributes' and uniforms' locations as GL gives them out.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "facet/glsl/executable.hpp"
#include "facet/glsl/shader.hpp"

namespace facet::glsl {

// A uniform as GL sees it: one per variable of basic type (struct members apart, arrays
// whole), each array element one location, in each stage where the stage uses it.
struct Uniform {
  Variable variable;  // its name, type and array size (slot: of the vertex stage's, if any)
  int location = 0;   // of element 0
  int vertex_slot = -1, fragment_slot = -1;  // where each stage keeps it, −1 where it does not
};

// A vertex shader input that reads a generic attribute (built-in ones aside).
struct Attribute {
  Variable variable;
  int location = 0;
};

// One vertex output the fragment shader reads: `components` floats from the vertex stage's
// output slot to the fragment stage's input slot, at varying `varying` onwards.
struct Varying {
  std::string name;
  std::uint32_t vertex_slot = 0, fragment_slot = 0;
  int components = 0;
  int varying = 0;
  Interpolation interpolation = Interpolation::kSmooth;
  // gl_Color and gl_SecondaryColor where the vertex shader also writes gl_BackColor or
  // gl_BackSecondaryColor: that output's slot and its varying, which back faces take with
  // GL_VERTEX_PROGRAM_TWO_SIDE (−1: none).
  std::uint32_t back_vertex_slot = 0;
  int back_varying = -1;
};

// What the fragment stage writes to draw buffer k (GL_DRAW_BUFFERk): an output's slot, four
// components from there (fewer for a vec3 or float output, the rest (0, 0, 1)).
struct ColorOutput {
  std::uint32_t slot = 0;
  int components = 4;
};

// Limits of the program interface, GL 3.3's.
inline constexpr int kMaxVertexAttribs = 16;
inline constexpr int kMaxVaryingFloats = 64;
inline constexpr int kMaxDrawBuffers = 8;

struct LinkOptions {
  std::map<std::string, int> attribute_locations;      // glBindAttribLocation
  std::map<std::string, int> fragment_data_locations;  // glBindFragDataLocation
};

class Program {
 public:
  const Shader& vertex() const noexcept { return *vertex_; }
  const Shader& fragment() const noexcept { return *fragment_; }
  const Executable& vertex_code() const noexcept { return vertex_code_; }
  const Executable& fragment_code() const noexcept { return fragment_code_; }

  const std::vector<Uniform>& uniforms() const noexcept { return uniforms_; }
  const std::vector<Attribute>& attributes() const noexcept { return attributes_; }
  const std::vector<Varying>& varyings() const noexcept { return varyings_; }
  int varying_floats() const noexcept { return varying_floats_; }
  // The colour each draw buffer takes, none where the shader writes none to it.
  const std::array<std::optional<ColorOutput>, kMaxDrawBuffers>& colors() const noexcept {
    return colors_;
  }

  // The uniform and the element of it a location names (glUniform*), or null.
  const Uniform* uniform_at(int location, int* element) const noexcept;
  // GL's glGetUniformLocation: "name", "name[k]", "s.member", "a[2].member"; −1 where none.
  int uniform_location(std::string_view name) const;
  int attribute_location(std::string_view name) const;

  // The fixed-function state's uniforms the shaders read (gl_ModelViewMatrix …), by stage.
  const std::vector<const Variable*>& builtin_uniforms(Stage s) const noexcept {
    return s == Stage::kVertex ? vertex_builtins_ : fragment_builtins_;
  }

 private:
  friend struct Linker;
  Program(std::shared_ptr<const Shader> vertex, std::shared_ptr<const Shader> fragment);

  std::shared_ptr<const Shader> vertex_, fragment_;
  Executable vertex_code_, fragment_code_;
  std::vector<Uniform> uniforms_;
  std::vector<Attribute> attributes_;
  std::vector<Varying> varyings_;
  int varying_floats_ = 0;
  std::array<std::optional<ColorOutput>, kMaxDrawBuffers> colors_{};
  std::vector<const Variable*> vertex_builtins_, fragment_builtins_;
};

struct LinkResult {
  std::shared_ptr<const Program> program;
  std::string log;
};

// Links a vertex and a fragment shader: the log says why where it fails (a fragment input no
// vertex output writes, types that differ, too many varyings or attributes).
LinkResult link(std::shared_ptr<const Shader> vertex, std::shared_ptr<const Shader> fragment,
                const LinkOptions& options = {});

}  // namespace facet::glsl
