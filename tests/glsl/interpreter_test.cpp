// The interpreter on shaders whose results are known: arithmetic and built-ins against their
// definitions, matrices against glm, and control flow that diverges lane by lane.
#include <bit>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "shader_run.hpp"

namespace facet::glsl {
namespace {

using testing::ShaderRun;

TEST(GlslInterpreter, ComputesEachLaneFromItsOwnInputs) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in vec2 p;
out float r;
void main() { r = dot(p, p) - 1.0; })");
  for (int l = 0; l < kMaxLanes; ++l) s.input("p", l, {static_cast<float>(l), 2});
  s.run((1u << kMaxLanes) - 1);
  for (int l = 0; l < kMaxLanes; ++l) EXPECT_EQ(s.output("r", 0, l), static_cast<float>(l * l + 3));
}

TEST(GlslInterpreter, BuiltinsFollowTheirDefinitions) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in float x;
out vec4 a;
out vec4 b;
out vec3 c;
void main() {
  a = vec4(clamp(x, 0.25, 0.5), mix(2.0, 4.0, x), step(0.5, x), smoothstep(0.0, 2.0, x));
  b = vec4(mod(-x, 1.5), fract(-x), sign(-x), inversesqrt(x));
  c = reflect(vec3(1.0, -1.0, 0.0), vec3(0.0, 1.0, 0.0)) * x;
})");
  s.input("x", 0, {0.75f});
  s.run();
  EXPECT_EQ(s.output("a", 0), 0.5f);
  EXPECT_EQ(s.output("a", 1), 2.0f * (1 - 0.75f) + 4.0f * 0.75f);
  EXPECT_EQ(s.output("a", 2), 1.0f);
  const float t = 0.75f / 2.0f;
  EXPECT_EQ(s.output("a", 3), t * t * (3.0f - 2.0f * t));
  EXPECT_EQ(s.output("b", 0), -0.75f - 1.5f * std::floor(-0.75f / 1.5f));
  EXPECT_EQ(s.output("b", 1), 0.25f);
  EXPECT_EQ(s.output("b", 2), -1.0f);
  EXPECT_EQ(s.output("b", 3), 1.0f / std::sqrt(0.75f));
  EXPECT_EQ(s.output("c", 0), 0.75f);
  EXPECT_EQ(s.output("c", 1), 0.75f);
  EXPECT_EQ(s.output("c", 2), 0.0f);
}

TEST(GlslInterpreter, PowersOfConstantWholeExponentsAreProducts) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in float x;
uniform float n;
out vec4 r;
void main() { r = vec4(pow(x, 5.0), pow(x, 32.0), pow(x, 1.0), pow(x, n)); })");
  s.uniform("n", {32.0f});
  for (const float x : {0.0f, 0.5f, 0.8125f, 0.999f, 1.0f, 3.0f}) {
    s.input("x", 0, {x});
    s.run();
    const float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
    EXPECT_EQ(s.output("r", 0), x4 * x);
    EXPECT_EQ(s.output("r", 1), x16 * x16);
    EXPECT_EQ(s.output("r", 2), x);
    // (Within the (n − 1)/2 ulp the products promise of the exact power, and near the
    // uniform exponent's exp2 form, which its own bound keeps within 3 + 2·|32 log2 x| + 96 ulp.)
    const double exact = std::pow(static_cast<double>(x), 32.0);
    EXPECT_NEAR(s.output("r", 1), exact, 15.5 * std::numeric_limits<float>::epsilon() * exact);
    EXPECT_NEAR(s.output("r", 3), exact, 1e-5 * exact + 1e-30);
  }
}

TEST(GlslInterpreter, MatricesAgreeWithGlm) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
uniform mat4 m;
uniform mat3 n;
in vec4 v;
out vec4 mv;
out vec4 vm;
out vec4 mm_column;
out float det;
out mat3 inv;
out mat3 tr;
void main() {
  mv = m * v;
  vm = v * m;
  mm_column = (m * m)[2];
  det = determinant(n);
  inv = inverse(n);
  tr = transpose(n);
})");
  const glm::mat4 m(1, 2, 0, 1, 0, 3, 1, 0, 2, 0, 1, 4, 1, 1, 0, 2);
  const glm::mat3 n(2, 0, 1, 1, 3, 0, 0, 1, 4);
  const glm::vec4 v(1, -2, 0.5f, 3);
  s.uniform("m", std::vector<float>(glm::value_ptr(m), glm::value_ptr(m) + 16));
  s.uniform("n", std::vector<float>(glm::value_ptr(n), glm::value_ptr(n) + 9));
  s.input("v", 0, {v.x, v.y, v.z, v.w});
  s.run();
  // Small integers: every product and sum exact, whatever the order.
  const glm::vec4 mv = m * v, vm = v * m, mm = (m * m)[2];
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s.output("mv", k), mv[k]) << k;
    EXPECT_EQ(s.output("vm", k), vm[k]) << k;
    EXPECT_EQ(s.output("mm_column", k), mm[k]) << k;
  }
  EXPECT_EQ(s.output("det"), glm::determinant(n));
  const glm::mat3 inv = glm::inverse(n), tr = glm::transpose(n);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(s.output("inv", c * 3 + r), inv[c][r], 1e-6f) << c << r;
      EXPECT_EQ(s.output("tr", c * 3 + r), tr[c][r]) << c << r;
    }
}

TEST(GlslInterpreter, BranchesDivergeLaneByLane) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in float x;
out float r;
void main() {
  if (x < 2.0) r = 10.0;
  else if (x < 4.0) r = 20.0;
  else r = 30.0;
})");
  for (int l = 0; l < 6; ++l) s.input("x", l, {static_cast<float>(l)});
  s.run(0x3f);
  const float expected[] = {10, 10, 20, 20, 30, 30};
  for (int l = 0; l < 6; ++l) EXPECT_EQ(s.output("r", 0, l), expected[l]) << l;
}

TEST(GlslInterpreter, LoopsBreakAndContinueLaneByLane) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in int n;
out int sum;
out int steps;
void main() {
  sum = 0;
  steps = 0;
  for (int i = 0; i < 100; ++i) {
    steps++;
    if (i == n) break;
    if (i % 2 == 1) continue;
    sum += i;
  }
  int k = n;
  do { k -= 3; } while (k > 0);
  steps += k * 1000;
})");
  for (int l = 0; l < 8; ++l) s.input_int("n", l, {l});
  s.run(0xff);
  for (int n = 0; n < 8; ++n) {
    int sum = 0, k = n;
    for (int i = 0; i < n; i += 2) sum += i;
    do k -= 3;
    while (k > 0);
    EXPECT_EQ(s.output_int("sum", 0, n), sum) << n;
    EXPECT_EQ(s.output_int("steps", 0, n), n + 1 + k * 1000) << n;
  }
}

TEST(GlslInterpreter, FunctionsReturnEarlyAndWriteTheirOutParameters) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in float x;
out float r;
out float twice;
float f(float a, out float doubled, inout float counter) {
  doubled = 2.0 * a;
  counter += 1.0;
  if (a > 1.0) return -a;
  for (int i = 0; i < 4; ++i)
    if (float(i) > a) return float(i);
  return 100.0;
}
void main() {
  float calls = 0.0;
  r = f(x, twice, calls);
  r += f(x, twice, calls) * 0.0;
  r += calls * 1000.0;
})");
  s.input("x", 0, {3.0f});
  s.input("x", 1, {0.5f});
  s.input("x", 2, {1.0f});
  s.run(0x7);
  EXPECT_EQ(s.output("r", 0, 0), -3.0f + 2000.0f);
  EXPECT_EQ(s.output("r", 0, 1), 1.0f + 2000.0f);
  EXPECT_EQ(s.output("r", 0, 2), 2.0f + 2000.0f);
  EXPECT_EQ(s.output("twice", 0, 1), 1.0f);
}

TEST(GlslInterpreter, SwitchFallsThroughAndDefaultsLaneByLane) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in int k;
out int r;
void main() {
  r = 0;
  for (int pass = 0; pass < 2; ++pass) {
    switch (k) {
      case 0: r += 1;
      case 1: r += 10; break;
      case 2: continue;
      default: r += 100;
    }
    r += 1000;
  }
})");
  for (int l = 0; l < 4; ++l) s.input_int("k", l, {l});
  s.run(0xf);
  EXPECT_EQ(s.output_int("r", 0, 0), 2 * 1011);
  EXPECT_EQ(s.output_int("r", 0, 1), 2 * 1010);
  EXPECT_EQ(s.output_int("r", 0, 2), 0);
  EXPECT_EQ(s.output_int("r", 0, 3), 2 * 1100);
}

TEST(GlslInterpreter, DiscardEndsTheLanesThatTakeIt) {
  ShaderRun s(Stage::kFragment, R"(#version 120
uniform float limit;
varying float x;
void main() {
  if (x > limit) discard;
  gl_FragColor = vec4(x);
})");
  s.uniform("limit", {1.5f});
  for (int l = 0; l < 4; ++l) s.input("x", l, {static_cast<float>(l)});
  EXPECT_EQ(s.run(0xf), 0x3u);
  EXPECT_TRUE(s.shader().discards);
  EXPECT_EQ(s.output("gl_FragColor", 0, 1), 1.0f);
}

TEST(GlslInterpreter, IndexesArraysWithValuesAndStaysInsideThem) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
uniform vec2 table[3];
in int i;
out vec2 r;
out float local;
void main() {
  r = table[i];
  float a[4] = float[4](1.0, 2.0, 3.0, 4.0);
  a[i] = 10.0;
  local = a[0] + a[1] + a[2] + a[3];
})");
  s.uniform("table", {1, 2, 3, 4, 5, 6});
  for (int l = 0; l < 4; ++l) s.input_int("i", l, {l == 3 ? 99 : l});
  s.run(0xf);
  EXPECT_EQ(s.output("r", 0, 0), 1.0f);
  EXPECT_EQ(s.output("r", 1, 1), 4.0f);
  EXPECT_EQ(s.output("r", 0, 2), 5.0f);
  // An index past the end reads and writes the last element.
  EXPECT_EQ(s.output("r", 1, 3), 6.0f);
  EXPECT_EQ(s.output("local", 0, 0), 19.0f);
  EXPECT_EQ(s.output("local", 0, 3), 16.0f);
}

TEST(GlslInterpreter, IntegersDivideAndShiftWithoutTrapping) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
in int a;
in int b;
out ivec4 r;
out uvec2 u;
void main() {
  r = ivec4(a / b, a % b, a << 3, a >> 1);
  u = uvec2(uint(a) >> 28, ~uint(b));
})");
  s.input_int("a", 0, {-7});
  s.input_int("b", 0, {2});
  s.input_int("a", 1, {5});
  s.input_int("b", 1, {0});
  s.run(0x3);
  EXPECT_EQ(s.output_int("r", 0, 0), -3);
  EXPECT_EQ(s.output_int("r", 1, 0), -1);
  EXPECT_EQ(s.output_int("r", 2, 0), -56);
  EXPECT_EQ(s.output_int("r", 3, 0), -4);
  EXPECT_EQ(s.output_bits("u", 0, 0), 0xfu);
  EXPECT_EQ(s.output_bits("u", 1, 0), ~2u);
  EXPECT_EQ(s.output_int("r", 0, 1), 0);  // a division by zero gives 0
}

TEST(GlslInterpreter, FtransformIsTheFixedFunctionTransform) {
  ShaderRun s(Stage::kVertex,
              "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color.bgra; }");
  glm::mat4 m(2);
  m[3] = {1, 2, 3, 1};
  s.uniform("gl_ModelViewProjectionMatrix",
            std::vector<float>(glm::value_ptr(m), glm::value_ptr(m) + 16));
  s.input("gl_Vertex", 0, {1, 1, 1, 1});
  s.input("gl_Color", 0, {0.1f, 0.2f, 0.3f, 0.4f});
  s.run();
  EXPECT_EQ(s.output("gl_Position", 0), 3.0f);
  EXPECT_EQ(s.output("gl_Position", 2), 5.0f);
  EXPECT_EQ(s.output("gl_Position", 3), 1.0f);
  EXPECT_EQ(s.output("gl_FrontColor", 0), 0.3f);
}

TEST(GlslInterpreter, DerivativesAreTheQuadsCoarseDifferences) {
  ShaderRun s(Stage::kFragment, R"(#version 120
varying float x;
void main() { gl_FragColor = vec4(dFdx(x * x), dFdy(x * x), fwidth(x), 0.0); })");
  const float x[] = {1, 2, 4, 7};  // lanes 0, 1: one row of the quad; 2, 3: the other
  for (int l = 0; l < 4; ++l) s.input("x", l, {x[l]});
  s.run(0xf, 2, true);
  for (int l = 0; l < 4; ++l) {
    EXPECT_EQ(s.output("gl_FragColor", 0, l), 4.0f - 1.0f) << l;   // along the even row
    EXPECT_EQ(s.output("gl_FragColor", 1, l), 16.0f - 1.0f) << l;  // down the even column
    EXPECT_EQ(s.output("gl_FragColor", 2, l), 1.0f + 3.0f) << l;
  }
  s.run(0xf, 2, false);  // the first row is the odd one
  EXPECT_EQ(s.output("gl_FragColor", 0, 0), 49.0f - 16.0f);
  EXPECT_EQ(s.output("gl_FragColor", 1, 3), 1.0f - 16.0f);
  // Without quads (a vertex shader's lanes) derivatives are 0.
  s.run(0xf);
  EXPECT_EQ(s.output("gl_FragColor", 0, 1), 0.0f);
}

// Gives each lookup's coordinates, bias and unit back as its colour.
struct EchoTextures final : Textures {
  void sample(const SampleLanes& s) const override {
    for (int l = 0; l < kMaxLanes; ++l) {
      if (!(s.lanes >> l & 1)) continue;
      s.out[0][l] = s.coords[0][l];
      s.out[1][l] = s.coords[1][l];
      s.out[2][l] = s.lod[l];
      s.out[3][l] =
          std::bit_cast<std::uint32_t>(static_cast<float>(static_cast<std::int32_t>(s.unit[l])));
    }
  }
};

TEST(GlslInterpreter, TextureLookupsTakeTheirUnitsCoordinatesAndBias) {
  ShaderRun s(Stage::kFragment, R"(#version 120
uniform sampler2D t;
varying vec3 p;
void main() { gl_FragColor = texture2DProj(t, p, 0.5); })");
  s.uniform_int("t", {3});
  s.input("p", 0, {1, 3, 2});
  const EchoTextures echo;
  s.run(1, 0, true, &echo);
  EXPECT_EQ(s.output("gl_FragColor", 0), 0.5f);
  EXPECT_EQ(s.output("gl_FragColor", 1), 1.5f);
  EXPECT_EQ(s.output("gl_FragColor", 2), 0.5f);
  EXPECT_EQ(s.output("gl_FragColor", 3), 3.0f);
  EXPECT_TRUE(s.shader().derivatives);  // an implicit level of detail
}

TEST(GlslInterpreter, AnEndlessLoopEnds) {
  ShaderRun s(Stage::kVertex, R"(#version 330 core
out int r;
void main() { r = 0; while (true) { r++; } })");
  s.run();
  EXPECT_EQ(s.output_int("r"), Interpreter::kMaxIterations);
}

}  // namespace
}  // namespace facet::glsl
