// Compiles a shader and runs it on the interpreter over a few lanes, with inputs and uniforms
// set by name and outputs read back by name: the GLSL tests' harness. Every run runs the JIT's
// code too, from the same inputs, and fails where it keeps other lanes or writes other bits
// (a NaN for a NaN aside, jit_test.cpp says why).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "facet/glsl/interpreter.hpp"
#include "facet/glsl/jit.hpp"
#include "facet/glsl/shader.hpp"

namespace facet::glsl::testing {

class ShaderRun {
 public:
  ShaderRun(Stage stage, const std::string& source) {
    CompileResult r = compile(stage, {source});
    log_ = r.log;
    if (!r.shader) {
      ADD_FAILURE() << "does not compile:\n" << r.log << source;
      return;
    }
    shader_ = std::move(*r.shader);
    inputs_.assign(static_cast<std::size_t>(shader_.code.slot_count(Storage::kInput)) * kMaxLanes,
                   0);
    outputs_.assign(static_cast<std::size_t>(shader_.code.slot_count(Storage::kOutput)) * kMaxLanes,
                    0);
    uniforms_.assign(shader_.code.slot_count(Storage::kUniform), 0);
  }

  bool compiled() const { return !inputs_.empty() || !outputs_.empty() || shader_.code.values > 0; }
  const Shader& shader() const { return shader_; }

  // Input `name`, component k, in lane l.
  void input(const std::string& name, int lane, std::vector<float> components) {
    const Variable* v = shader_.input(name);
    ASSERT_NE(v, nullptr) << "no input " << name;
    for (std::size_t k = 0; k < components.size(); ++k)
      inputs_[(v->slot + k) * kMaxLanes + static_cast<std::size_t>(lane)] =
          std::bit_cast<std::uint32_t>(components[k]);
  }
  void input_int(const std::string& name, int lane, std::vector<std::int32_t> components) {
    const Variable* v = shader_.input(name);
    ASSERT_NE(v, nullptr) << "no input " << name;
    for (std::size_t k = 0; k < components.size(); ++k)
      inputs_[(v->slot + k) * kMaxLanes + static_cast<std::size_t>(lane)] =
          std::bit_cast<std::uint32_t>(components[k]);
  }
  // Uniform `name` (a leaf as GL names it), from slot `offset` of it on.
  void uniform(const std::string& name, std::vector<float> components, std::size_t offset = 0) {
    const Variable* v = shader_.uniform(name);
    ASSERT_NE(v, nullptr) << "no uniform " << name;
    for (std::size_t k = 0; k < components.size(); ++k)
      uniforms_[v->slot + offset + k] = std::bit_cast<std::uint32_t>(components[k]);
  }
  void uniform_int(const std::string& name, std::vector<std::int32_t> components) {
    const Variable* v = shader_.uniform(name);
    ASSERT_NE(v, nullptr) << "no uniform " << name;
    for (std::size_t k = 0; k < components.size(); ++k)
      uniforms_[v->slot + k] = std::bit_cast<std::uint32_t>(components[k]);
  }

  // Runs the lanes of `mask`; returns those that did not discard. With quad_row, the lanes
  // hold 2×2 quads (LaneData).
  unsigned run(unsigned mask = 1, int quad_row = 0, bool even_row_first = true,
               const Textures* textures = nullptr) {
    Interpreter interpreter(shader_.code);
    std::vector<std::uint32_t> jit_outputs = outputs_;
    LaneData data{inputs_.data(), outputs_.data(), uniforms_.data(), textures};
    data.quad_row = quad_row;
    data.even_row_first = even_row_first;
    const unsigned kept = interpreter.run(mask, data);
    std::string error;
    const std::unique_ptr<JitCode> jit = JitCode::compile(shader_.code, &error);
    if (jit == nullptr) {
      ADD_FAILURE() << "the JIT does not compile it: " << error;
      return kept;
    }
    data.outputs = jit_outputs.data();
    unsigned jit_kept = 0;
    EXPECT_TRUE(jit->run(mask, data, &jit_kept));
    EXPECT_EQ(jit_kept, kept) << "the JIT keeps other lanes";
    for (std::size_t k = 0; k < outputs_.size(); ++k)
      if ((mask >> (k % kMaxLanes) & 1) != 0 && jit_outputs[k] != outputs_[k] &&
          !(std::isnan(std::bit_cast<float>(jit_outputs[k])) &&
            std::isnan(std::bit_cast<float>(outputs_[k])))) {
        ADD_FAILURE() << "the JIT writes " << std::hex << jit_outputs[k]
                      << " where the interpreter " << outputs_[k] << " (slot " << std::dec
                      << k / kMaxLanes << ", lane " << k % kMaxLanes << ")";
        break;
      }
    return kept;
  }

  std::uint32_t output_bits(const std::string& name, int k, int lane = 0) const {
    const Variable* v = shader_.output(name);
    EXPECT_NE(v, nullptr) << "no output " << name;
    if (v == nullptr) return 0;
    return outputs_[(v->slot + static_cast<std::size_t>(k)) * kMaxLanes +
                    static_cast<std::size_t>(lane)];
  }
  float output(const std::string& name, int k = 0, int lane = 0) const {
    return std::bit_cast<float>(output_bits(name, k, lane));
  }
  std::int32_t output_int(const std::string& name, int k = 0, int lane = 0) const {
    return std::bit_cast<std::int32_t>(output_bits(name, k, lane));
  }

 private:
  std::string log_;
  Shader shader_;
  std::vector<std::uint32_t> inputs_, outputs_, uniforms_;
};

}  // namespace facet::glsl::testing
