// The front end's first half: glslang preprocesses, parses and checks a shader's source for its
// #version and profile (1.10 where the source names none), then lower() makes the IR of the
// checked tree. glslang keeps the tree in a pool of its own, alive while the TShader is.
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "facet/glsl/shader.hpp"
#include "lower.hpp"

namespace facet::glsl {

namespace {

// glslang's process-wide tables, built once and kept for the life of the process.
void initialize_glslang() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

const Variable* find(const std::vector<Variable>& list, std::string_view name) noexcept {
  for (const Variable& v : list)
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace

const Variable* Shader::input(std::string_view name) const noexcept {
  return find(inputs, name);
}
const Variable* Shader::output(std::string_view name) const noexcept {
  return find(outputs, name);
}
const Variable* Shader::uniform(std::string_view name) const noexcept {
  return find(uniforms, name);
}

CompileResult compile(Stage stage, const std::vector<std::string>& sources) {
  initialize_glslang();
  std::vector<const char*> strings;
  for (const std::string& s : sources) strings.push_back(s.c_str());
  glslang::TShader parsed(stage == Stage::kVertex ? EShLangVertex : EShLangFragment);
  parsed.setStrings(strings.data(), static_cast<int>(strings.size()));
  CompileResult result;
  const bool ok = parsed.parse(GetDefaultResources(), 110, ENoProfile, false, false, EShMsgDefault);
  result.log = parsed.getInfoLog();
  if (!ok) return result;
  const glslang::TIntermediate& tree = *parsed.getIntermediate();
  Shader shader;
  shader.stage = stage;
  shader.version = tree.getVersion();
  shader.compatibility = tree.getProfile() != ECoreProfile;
  if (const auto error = lower(tree, shader)) {
    result.log += *error;
    return result;
  }
  if (const char* dump = std::getenv("FACET_GLSL_DUMP"); dump != nullptr && dump[0] == '1')
    std::fprintf(stderr, "facet: GLSL %s shader:\n%s",
                 stage == Stage::kVertex ? "vertex" : "fragment", to_string(shader.code).c_str());
  result.shader = std::move(shader);
  return result;
}

}  // namespace facet::glsl
