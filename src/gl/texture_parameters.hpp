// The texture parameters' checks and values (texture_parameters.cpp), which glTexParameter and
// the sampler objects' glSamplerParameter share: a sampler object has the sampling state alone
// (filters, wraps, border colour, levels of detail and their bias, the depth comparison).
#pragma once

#include <array>
#include <vector>

#include <GL/gl.h>

#include "facet/gl/context.hpp"

namespace facet::gl {

// Sets parameter `pname` of `p` from `v` (the values as floats, enums by their values), or
// after the error changes nothing and returns false. `sampler`: only the sampling state.
bool set_parameter(Context& c, TextureParameters& p, GLenum pname, const std::array<float, 4>& v,
                   bool sampler);
// The values of parameter `pname` of `p`, or none after the error.
std::vector<float> get_parameter(Context& c, const TextureParameters& p, GLenum pname,
                                 bool sampler);
// Whether a parameter takes one value (the scalar entry points refuse the border colour).
bool scalar_parameter(GLenum pname);
// The integer forms' values: an integer border colour maps the integer range to [−1, 1] (GL 1.5
// table 2.9); other integer values are as they are.
std::array<float, 4> parameter_from_ints(GLenum pname, const GLint* params);

}  // namespace facet::gl
