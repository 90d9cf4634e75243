// The extensions Facet's GL implements (get_string.cpp): what glGetString(GL_EXTENSIONS) and
// glGetStringi list, and GL_NUM_EXTENSIONS counts.
#pragma once

#include <span>

namespace facet::gl {

std::span<const char* const> extensions() noexcept;

}  // namespace facet::gl
