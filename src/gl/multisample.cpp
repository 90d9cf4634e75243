// Multisampling's state (GL 1.5 §3.2.1): the enables (in enable.cpp) and glSampleCoverage.
// Facet's GL surfaces have one sample (GL_SAMPLE_BUFFERS 0), where GL says the state changes
// no pixel; it is kept, read back and saved with GL_MULTISAMPLE_BIT.
#include <algorithm>

#include <GL/gl.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glSampleCoverage(GLclampf value, GLboolean invert) {
  entry::command("glSampleCoverage", [=](Context& c) {
    c.multisample.coverage_value = std::clamp(value, 0.0f, 1.0f);
    c.multisample.coverage_invert = invert != GL_FALSE;
  });
}

}  // extern "C"
