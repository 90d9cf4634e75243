// glslang's checked tree to Facet's IR (lower.cpp), for compile().
#pragma once

#include <optional>
#include <string>

#include "facet/glsl/shader.hpp"

namespace glslang {
class TIntermediate;
}

namespace facet::glsl {

// Fills in shader's code and interface from the tree, or returns the info log's error for what
// Facet does not implement.
std::optional<std::string> lower(const glslang::TIntermediate& tree, Shader& shader);

}  // namespace facet::glsl
