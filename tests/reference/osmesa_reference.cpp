// Driving OSMesa.
#include "reference/osmesa_reference.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "facet/core/error.hpp"

namespace facet::reference {

ImageRgba8 osmesa_triangles(int width, int height, std::span<const OsmesaVertex> v,
                            glm::vec4 clear_color, const OsmesaOptions& options) {
  // llvmpipe rasterizes on the calling thread: the images do not depend on its threads, and the
  // sanitizers do not see Mesa's own synchronization.
  setenv("LP_NUM_THREADS", "0", 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw Error(ErrorKind::kIo, "osmesa: cannot create a context");
  std::vector<unsigned char> buffer(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw Error(ErrorKind::kIo, "osmesa: cannot make the context current");
  }
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (options.depth_test) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(options.depth_func);
  }
  if (options.logic_op != 0) {
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(options.logic_op);
  }
  glClearDepth(options.clear_depth);
  glShadeModel(options.flat ? GL_FLAT : GL_SMOOTH);
  glClearColor(clear_color.r, clear_color.g, clear_color.b, clear_color.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!v.empty()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(OsmesaVertex), &v[0].position);
    glColorPointer(4, GL_FLOAT, sizeof(OsmesaVertex), &v[0].color);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  }
  glFinish();
  ImageRgba8 out(width, height);
  std::memcpy(out.data(), buffer.data(), buffer.size());  // OSMesa's row 0 is the bottom row
  OSMesaDestroyContext(ctx);
  return out;
}

}  // namespace facet::reference
