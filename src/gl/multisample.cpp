// Multisampling's state (GL 1.5 §3.2.1): the enables (in enable.cpp) and glSampleCoverage.
// A GLUT window asked for with GLUT_MULTISAMPLE has 4 or 8 samples a pixel (GL_SAMPLE_BUFFERS
// 1), where GL_MULTISAMPLE turns multisampled rasterization on and off (the pipeline's
// RenderState::multisample); OSMesa's surfaces have one, where GL says the state changes no
// pixel. The alpha-to-coverage and sample-coverage state is kept, read back and saved with
// GL_MULTISAMPLE_BIT; it changes no sample yet.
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
