// The JIT held to the interpreter, its oracle: every operation on lanes of awkward values
// (signed zeros, infinities, NaN, the integers' ends, values on rounding's halfway points), and
// control flow that diverges lane by lane, at each compiled width; the results must be the same
// bits, not merely close. One freedom: a NaN is a NaN, whatever its sign and payload (IEEE leaves
// them to the machine, which takes them from the first operand, and LLVM may swap the operands
// of a commutative operation).
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "facet/glsl/executable.hpp"
#include "facet/glsl/interpreter.hpp"
#include "facet/glsl/jit.hpp"
#include "facet/glsl/shader.hpp"

namespace facet::glsl {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Values each lane draws from, with random ones besides.
const float kFloats[] = {0.0f,  -0.0f, 1.0f,  -1.0f,  0.5f,   -0.5f, 1.5f,    2.5f,
                         -2.5f, 3.0f,  kInf,  -kInf,  kNaN,   1e30f, -1e-30f, 1e-40f,
                         3e9f,  -3e9f, 0.75f, 100.0f, -7.25f, 0.1f,  2.0f,    1e-7f};
const std::int32_t kInts[] = {0,
                              1,
                              -1,
                              2,
                              -2,
                              3,
                              7,
                              -7,
                              31,
                              32,
                              33,
                              -32,
                              std::numeric_limits<std::int32_t>::min(),
                              std::numeric_limits<std::int32_t>::max(),
                              1000,
                              -999};

// Fills every lane of every input and every uniform with values of its type.
void fill(const Shader& s, std::vector<std::uint32_t>& inputs, std::vector<std::uint32_t>& uniforms,
          std::mt19937& random) {
  const auto value = [&](Scalar t) -> std::uint32_t {
    const bool pool = random() % 2 == 0;
    switch (t) {
      case Scalar::kFloat: {
        if (pool) return std::bit_cast<std::uint32_t>(kFloats[random() % std::size(kFloats)]);
        std::uniform_real_distribution<float> d(-10.0f, 10.0f);
        return std::bit_cast<std::uint32_t>(d(random));
      }
      case Scalar::kBool:
        return random() % 2;
      default:
        if (pool) return std::bit_cast<std::uint32_t>(kInts[random() % std::size(kInts)]);
        return static_cast<std::uint32_t>(static_cast<std::int32_t>(random() % 41) - 20);
    }
  };
  for (const Variable& v : s.inputs)
    for (int k = 0; k < v.slots(); ++k)
      for (int l = 0; l < kMaxLanes; ++l)
        inputs[(v.slot + static_cast<std::uint32_t>(k)) * kMaxLanes +
               static_cast<std::uint32_t>(l)] = value(v.scalar);
  for (const Variable& v : s.uniforms)
    for (int k = 0; k < v.slots(); ++k)
      uniforms[v.slot + static_cast<std::uint32_t>(k)] =
          v.sampler != SamplerKind::kNone ? 0 : value(v.scalar);
}

// Runs `source` on the interpreter and on the JIT over 4, 8 and 16 lanes of several draws of
// inputs; fails where any word of output or any lane kept differs.
// Whether two words of output are the same: the same bits, or, in a float output, both NaN.
bool same(std::uint32_t a, std::uint32_t b, bool real) {
  return a == b ||
         (real && std::isnan(std::bit_cast<float>(a)) && std::isnan(std::bit_cast<float>(b)));
}

void expect_same(Stage stage, const std::string& source, int rounds = 4) {
  CompileResult r = compile(stage, {source});
  ASSERT_TRUE(r.shader) << r.log << source;
  const Shader& s = *r.shader;
  const Interpreter interpreter(s.code);
  std::string error;
  const std::unique_ptr<JitCode> jit = JitCode::compile(s.code, &error);
  ASSERT_NE(jit, nullptr) << error;
  std::mt19937 random(7);
  std::vector<std::uint32_t> inputs(s.code.slot_count(Storage::kInput) * kMaxLanes);
  std::vector<std::uint32_t> uniforms(s.code.slot_count(Storage::kUniform));
  const std::size_t outputs = s.code.slot_count(Storage::kOutput) * kMaxLanes;
  std::vector<bool> real(s.code.slot_count(Storage::kOutput), false);  // by slot
  for (const Variable& v : s.outputs)
    for (int k = 0; k < v.slots(); ++k)
      real[v.slot + static_cast<std::uint32_t>(k)] = v.scalar == Scalar::kFloat;
  for (int round = 0; round < rounds; ++round) {
    fill(s, inputs, uniforms, random);
    for (const unsigned mask : {0x5u, 0xffu, 0xffffu, 0xbeefu}) {
      std::vector<std::uint32_t> want(outputs, 0xdeadbeef), got(outputs, 0xdeadbeef);
      LaneData d{inputs.data(), want.data(), uniforms.data()};
      const unsigned kept = interpreter.run(mask, d);
      d.outputs = got.data();
      unsigned jit_kept = 0;
      ASSERT_TRUE(jit->run(mask, d, &jit_kept));
      EXPECT_EQ(jit_kept, kept) << source;
      // (The lanes outside the mask are neither's to keep.)
      for (std::size_t k = 0; k < outputs; ++k) {
        if ((mask >> (k % kMaxLanes) & 1) == 0) continue;
        ASSERT_TRUE(same(got[k], want[k], real[k / kMaxLanes]))
            << std::hex << got[k] << " for " << want[k] << std::dec << " in slot " << k / kMaxLanes
            << ", lane " << k % kMaxLanes << ", mask " << std::hex << mask << ": " << source;
      }
    }
  }
}

// One expression of the vertex shader's inputs a, b, c (vec4), i, j (ivec4), u, v (uvec4),
// p, q (bvec4), written to an output of its type.
void expect_same_expression(const std::string& type, const std::string& e) {
  expect_same(
      Stage::kVertex,
      "#version 330 core\n"
      "in vec4 a, b, c; in ivec4 i, j; in uvec4 u, v; in vec4 pf, qf;\n"
      "out " +
          type +
          " r;\n"
          "void main() { bvec4 p = greaterThan(pf, vec4(0.0)), q = lessThan(qf, vec4(0.0));\n"
          "  r = " +
          e + "; }\n");
}

TEST(GlslJit, FloatArithmeticIsTheInterpretersToTheBit) {
  for (const char* e : {"a + b",
                        "a - b",
                        "a * b",
                        "a / b",
                        "-a",
                        "abs(a)",
                        "sign(a)",
                        "min(a, b)",
                        "max(a, b)",
                        "floor(a)",
                        "ceil(a)",
                        "trunc(a)",
                        "round(a)",
                        "roundEven(a)",
                        "fract(a)",
                        "mod(a, b)",
                        "sqrt(a)",
                        "inversesqrt(a)",
                        "clamp(a, b, c)",
                        "mix(a, b, c)",
                        "step(a, b)",
                        "smoothstep(a, b, c)",
                        "a * 0.1 + b / 3.0 - c",
                        "modf(a, r)"})
    expect_same_expression("vec4", e);
}

TEST(GlslJit, TranscendentalsAreTheInterpretersToTheBit) {
  for (const char* e :
       {"sin(a)",  "cos(a)",  "tan(a)",  "asin(a)",  "acos(a)",    "atan(a)",   "atan(a, b)",
        "sinh(a)", "cosh(a)", "tanh(a)", "asinh(a)", "acosh(a)",   "atanh(a)",  "pow(a, b)",
        "exp(a)",  "log(a)",  "exp2(a)", "log2(a)",  "radians(a)", "degrees(a)"})
    expect_same_expression("vec4", e);
}

TEST(GlslJit, GeometryAndMatricesAreTheInterpretersToTheBit) {
  expect_same_expression("float", "length(a) + distance(a, b) + dot(a, c)");
  expect_same_expression("vec3", "cross(a.xyz, b.zyx)");
  expect_same_expression("vec4", "normalize(a) + faceforward(a, b, c) + reflect(a, b)");
  expect_same_expression("vec4", "refract(normalize(a), normalize(b), c.x)");
  expect_same_expression("vec4", "mat4(a, b, c, a.wzyx) * b");
  expect_same_expression("vec4", "b * mat4(a, b, c, a.wzyx)");
  expect_same_expression("vec4", "inverse(mat4(a, b, c, vec4(0, 0, 0, 1)))[2]");
  expect_same_expression("vec4", "vec4(determinant(mat3(a.xyz, b.xyz, c.xyz)))");
  expect_same_expression("vec4", "transpose(outerProduct(a, b))[1]");
}

TEST(GlslJit, IntegersAndConversionsAreTheInterpretersToTheBit) {
  for (const char* e : {"i + j",
                        "i - j",
                        "i * j",
                        "i / j",
                        "i % j",
                        "-i",
                        "abs(i)",
                        "sign(i)",
                        "min(i, j)",
                        "max(i, j)",
                        "clamp(i, j, ivec4(5))",
                        "i << j",
                        "i >> j",
                        "i & j",
                        "i | j",
                        "i ^ j",
                        "~i",
                        "ivec4(a)",
                        "ivec4(u)",
                        "floatBitsToInt(a)",
                        "ivec4(p) + ivec4(q)"})
    expect_same_expression("ivec4", e);
  for (const char* e : {"u + v", "u * v", "u / v", "u % v", "min(u, v)", "max(u, v)", "u >> v",
                        "uvec4(a)", "uvec4(i)", "floatBitsToUint(a)"})
    expect_same_expression("uvec4", e);
  for (const char* e :
       {"vec4(i)", "vec4(u)", "intBitsToFloat(i)", "uintBitsToFloat(u)", "vec4(p)", "mix(a, b, p)"})
    expect_same_expression("vec4", e);
}

TEST(GlslJit, ComparisonsAreTheInterpretersToTheBit) {
  for (const char* e :
       {"lessThan(a, b)", "lessThanEqual(a, b)", "greaterThan(a, b)", "greaterThanEqual(a, b)",
        "equal(a, b)", "notEqual(a, b)", "lessThan(i, j)", "greaterThanEqual(u, v)", "equal(p, q)",
        "not(p)", "isnan(a)", "isinf(a)", "bvec4(any(p), all(q), p.x && q.y, p.z ^^ q.w)",
        "bvec4(a.x < b.x ? p.xy : q.zw, a == b, i != j)"})
    expect_same_expression("ivec4", std::string("ivec4(") + e + ")");
}

TEST(GlslJit, DivergentControlFlowIsTheInterpreters) {
  // Loops whose trip counts differ lane by lane, with break and continue.
  expect_same(Stage::kVertex, R"(#version 330 core
in ivec4 i; in vec4 a;
out vec4 r; out int n;
void main() {
  r = vec4(0.0); n = 0;
  for (int k = 0; k < (i.x & 15); ++k) {
    if (k == (i.y & 7)) continue;
    if (r.x > a.y * 10.0) break;
    r += a * float(k);
    for (int m = k; m < 4; m++) { n += m; if (n > 20) break; }
  }
  int w = abs(i.z) % 9;
  while (w > 0) { w -= 2; r.w += 1.0; }
  do { n++; } while (n < (i.w & 3));
})");
  // Functions that return early, out parameters, switch with fall-through and default.
  expect_same(Stage::kVertex, R"(#version 330 core
in ivec4 i; in vec4 a;
out vec4 r;
float f(float x, out float y) {
  y = -x;
  if (x > 1.0) return x * 2.0;
  if (x < -1.0) { y = 5.0; return 0.0; }
  return x;
}
void main() {
  float y;
  r.x = f(a.x, y);
  r.y = y;
  switch (i.x & 3) {
    case 0: r.z = 1.0;
    case 1: r.z += 2.0; break;
    case 2: r.z = 3.0; break;
    default: r.z = 4.0;
  }
  r.w = i.y > 0 ? (a.z > 0.0 ? 1.0 : 2.0) : 3.0;
})");
  // Arrays indexed by values lane by lane, in locals, outputs and uniforms (clamped inside them),
  // and by a loop's counter, the same in all lanes.
  expect_same(Stage::kVertex, R"(#version 330 core
in ivec4 i; in vec4 a;
uniform vec4 table[5];
out vec4 r[3];
void main() {
  float t[6];
  for (int k = 0; k < 6; ++k) t[k] = a.x * float(k);
  t[i.x] = a.y;
  r[0] = vec4(t[i.y], t[i.z], t[2], table[i.w].y);
  r[i.z] = table[i.x];
  r[2].y = t[i.x & 3];
  for (int k = 0; k < 5; ++k) r[1] += table[k] * t[k];  // the same index in every lane
})");
  // Discard, in lanes that diverge, and derivatives of no quads (0).
  expect_same(Stage::kFragment, R"(#version 330 core
in vec4 a; flat in ivec4 i;
out vec4 color;
void main() {
  if (a.x < 0.0) discard;
  for (int k = 0; k < (i.x & 7); ++k) if (k == 3 && a.y > 0.0) discard;
  color = vec4(a.yzw, dFdx(a.x) + fwidth(a.y));
})");
  // A loop that never ends stops after Interpreter::kMaxIterations, lanes apart.
  expect_same(Stage::kVertex, R"(#version 330 core
in vec4 a; out int n;
void main() { n = 0; while (a.x > 0.0 || n < 3) { n++; } })",
              1);
}

TEST(GlslJit, DerivativesAreTheInterpretersOnEachQuadLayout) {
  CompileResult r = compile(Stage::kFragment, {R"(#version 330 core
in vec4 a;
out vec4 color;
void main() { color = vec4(dFdx(a.x * a.y), dFdy(a.z), fwidth(a.w), dFdx(dFdy(a.x))); })"});
  ASSERT_TRUE(r.shader) << r.log;
  const Shader& s = *r.shader;
  const Interpreter interpreter(s.code);
  std::string error;
  const std::unique_ptr<JitCode> jit = JitCode::compile(s.code, &error);
  ASSERT_NE(jit, nullptr) << error;
  std::mt19937 random(3);
  std::vector<std::uint32_t> inputs(s.code.slot_count(Storage::kInput) * kMaxLanes), uniforms;
  fill(s, inputs, uniforms, random);
  for (const int quad_row : {2, 4, 8})
    for (const bool even : {true, false}) {
      const std::size_t n = s.code.slot_count(Storage::kOutput) * kMaxLanes;
      std::vector<std::uint32_t> want(n), got(n);
      LaneData d{inputs.data(), want.data(), uniforms.data()};
      d.quad_row = quad_row;
      d.even_row_first = even;
      const unsigned mask = (1u << (2 * quad_row)) - 1;
      interpreter.run(mask, d);
      d.outputs = got.data();
      unsigned kept = 0;
      ASSERT_TRUE(jit->run(mask, d, &kept)) << quad_row;
      EXPECT_EQ(got, want) << "quad row " << quad_row << (even ? ", even first" : ", odd first");
    }
}

TEST(GlslJit, ProgramsRunOnTheJitUnlessItIsTurnedOff) {
  CompileResult r = compile(Stage::kVertex, {"void main() { gl_Position = ftransform(); }"});
  ASSERT_TRUE(r.shader) << r.log;
  const Executable jitted(*r.shader, true), interpreted(*r.shader, false);
  EXPECT_NE(jitted.jit(), nullptr) << jitted.jit_error();
  EXPECT_EQ(interpreted.jit(), nullptr);
}

}  // namespace
}  // namespace facet::glsl
