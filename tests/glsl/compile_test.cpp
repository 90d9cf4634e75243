// The front end: what compiles, what does not and what the info log says, the interface it
// records, and the IR's constant folding and dead-code removal.
#include <gtest/gtest.h>

#include "facet/glsl/shader.hpp"

namespace facet::glsl {
namespace {

TEST(GlslCompile, AnErrorNamesItsLineInTheLog) {
  const CompileResult r = compile(Stage::kVertex, {"#version 330 core\n"
                                                   "in vec3 p;\n"
                                                   "void main() {\n"
                                                   "  gl_Position = vec4(p, 1.0) + undefined;\n"
                                                   "}\n"});
  EXPECT_FALSE(r.shader);
  EXPECT_NE(r.log.find("0:4: 'undefined' : undeclared identifier"), std::string::npos) << r.log;
}

TEST(GlslCompile, SourceWithoutAVersionIsGlsl110) {
  const CompileResult r =
      compile(Stage::kVertex, {"void main() { gl_Position = ftransform(); }\n"});
  ASSERT_TRUE(r.shader) << r.log;
  EXPECT_EQ(r.shader->version, 110);
  EXPECT_TRUE(r.shader->compatibility);
  EXPECT_NE(r.shader->uniform("gl_ModelViewProjectionMatrix"), nullptr);
  EXPECT_NE(r.shader->input("gl_Vertex"), nullptr);
  EXPECT_NE(r.shader->output("gl_Position"), nullptr);
}

TEST(GlslCompile, TheSourceStringsAreOneSource) {
  const CompileResult r = compile(Stage::kFragment, {"#version 120\n", "uniform vec4 color;\n",
                                                     "void main() { gl_FragColor = color; }\n"});
  ASSERT_TRUE(r.shader) << r.log;
  EXPECT_EQ(r.shader->version, 120);
  EXPECT_NE(r.shader->uniform("color"), nullptr);
}

TEST(GlslCompile, CoreProfileRejectsTheFixedFunctionNames) {
  const CompileResult r =
      compile(Stage::kVertex, {"#version 330 core\nvoid main() { gl_Position = gl_Vertex; }\n"});
  EXPECT_FALSE(r.shader);
  EXPECT_NE(r.log.find("gl_Vertex"), std::string::npos) << r.log;
}

TEST(GlslCompile, RecordsTheInterfaceWithLocationsAndInterpolation) {
  const CompileResult r = compile(Stage::kVertex, {R"(#version 330 core
layout(location = 2) in vec4 position;
in vec3 normal;
flat out int id;
noperspective out vec2 uv;
out vec3 n;
uniform mat4 mvp;
uniform float weights[3];
struct Light { vec3 position; vec4 color; };
uniform Light lights[2];
void main() {
  gl_Position = mvp * position;
  n = normal * weights[1] + lights[1].color.rgb;
  uv = position.xy;
  id = 3;
})"});
  ASSERT_TRUE(r.shader) << r.log;
  const Shader& s = *r.shader;
  ASSERT_NE(s.input("position"), nullptr);
  EXPECT_EQ(s.input("position")->location, 2);
  EXPECT_EQ(s.input("normal")->rows, 3);
  EXPECT_EQ(s.output("id")->interpolation, Interpolation::kFlat);
  EXPECT_EQ(s.output("id")->scalar, Scalar::kInt);
  EXPECT_EQ(s.output("uv")->interpolation, Interpolation::kNoPerspective);
  EXPECT_EQ(s.output("n")->interpolation, Interpolation::kSmooth);
  ASSERT_NE(s.uniform("mvp"), nullptr);
  EXPECT_EQ(s.uniform("mvp")->columns, 4);
  EXPECT_EQ(s.uniform("weights")->array_size, 3);
  ASSERT_NE(s.uniform("lights[1].color"), nullptr);
  ASSERT_NE(s.uniform("lights[0].position"), nullptr);
  // Members of a struct lie one after another, elements of an array too.
  EXPECT_EQ(s.uniform("lights[0].color")->slot, s.uniform("lights[0].position")->slot + 3);
  EXPECT_EQ(s.uniform("lights[1].position")->slot, s.uniform("lights[0].position")->slot + 7);
}

TEST(GlslCompile, FoldsConstantsAndRemovesWhatNothingUses) {
  const CompileResult r = compile(Stage::kFragment, {R"(#version 120
uniform float unused_input;
void main() {
  float wasted = unused_input * 3.0;
  vec4 c = vec4(1.0, 2.0, 3.0, 4.0) * 0.5 + vec4(sin(0.0));
  gl_FragColor = c;
})"});
  ASSERT_TRUE(r.shader) << r.log;
  for (const Instruction& in : r.shader->code.code) {
    EXPECT_NE(in.op, Op::kFMul) << to_string(r.shader->code);
    EXPECT_NE(in.op, Op::kFSin) << to_string(r.shader->code);
    EXPECT_FALSE(in.op == Op::kLoad && in.storage == Storage::kUniform)
        << to_string(r.shader->code);
  }
}

TEST(GlslCompile, BadSourceNeverCrashes) {
  for (const char* source :
       {"", "#version 999\n", "void main() {", "#version 330\nvoid main() { int a[2]; a[5] = 1; }",
        "void f(); void main() { f(); }", "void main() { main(); }",
        "#define X X X\nvoid main() { X; }", "\xff\xfe\x00"}) {
    const CompileResult r = compile(Stage::kFragment, {source});
    EXPECT_FALSE(r.shader) << source;
    EXPECT_FALSE(r.log.empty()) << source;
  }
}

}  // namespace
}  // namespace facet::glsl
