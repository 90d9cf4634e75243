// A GLSL shader compiled to Facet's IR: its code, and its interface (inputs, outputs and uniforms,
// each a run of slots). compile() is the front end: glslang preprocesses, parses and checks the
// source for its #version and profile, and lower.cpp turns the checked tree into the IR.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "facet/glsl/ir.hpp"

namespace facet::glsl {

enum class Stage : std::uint8_t { kVertex, kFragment };

// How an output of the vertex stage is interpolated for the fragment stage.
enum class Interpolation : std::uint8_t { kSmooth, kFlat, kNoPerspective };

// One variable of the interface: an input, an output, or a uniform (struct uniforms appear as
// one variable per member, named as GL names them: "light.position", "lights[2].color").
struct Variable {
  std::string name;
  Scalar scalar = Scalar::kFloat;
  int rows = 1;                              // components of a vector, rows of a matrix
  int columns = 1;                           // columns of a matrix, 1 otherwise
  int array_size = 0;                        // 0: not an array
  SamplerKind sampler = SamplerKind::kNone;  // a sampler uniform holds its texture unit (an int)
  std::uint32_t slot = 0;                    // its first slot in its storage
  int location = -1;                         // layout(location = …), −1 where not given
  Interpolation interpolation = Interpolation::kSmooth;
  bool used = false;  // read or written by the code (GL's "active")

  int element_slots() const noexcept { return rows * columns; }
  int slots() const noexcept { return element_slots() * (array_size > 0 ? array_size : 1); }
  bool builtin() const noexcept { return name.starts_with("gl_"); }
};

struct Shader {
  Stage stage = Stage::kVertex;
  int version = 110;
  bool compatibility = true;  // the compatibility profile (and every version before 1.40)
  Function code;
  std::vector<Variable> inputs, outputs, uniforms;
  bool discards = false;     // has a reachable discard
  bool derivatives = false;  // takes derivatives (dFdx, dFdy, fwidth, implicit texture levels)

  const Variable* input(std::string_view name) const noexcept;
  const Variable* output(std::string_view name) const noexcept;
  const Variable* uniform(std::string_view name) const noexcept;
};

// What compiling gives: the shader where it compiled, and the info log (errors and warnings,
// each with its source string and line: "ERROR: 0:12: 'foo' : undeclared identifier").
struct CompileResult {
  std::optional<Shader> shader;
  std::string log;
};

// Compiles the concatenated `sources` (glShaderSource's strings) as a shader of `stage`.
// Source without a #version line is GLSL 1.10. Never throws for bad source: the log says why.
CompileResult compile(Stage stage, const std::vector<std::string>& sources);

}  // namespace facet::glsl
