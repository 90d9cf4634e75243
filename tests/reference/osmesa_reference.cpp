// Driving OSMesa.
#include "reference/osmesa_reference.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "facet/core/error.hpp"

namespace facet::reference {

ImageRgba8 render_in_osmesa(int width, int height, const std::function<void()>& draw) {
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
  try {
    draw();
    glFinish();
  } catch (...) {
    OSMesaDestroyContext(ctx);
    throw;
  }
  ImageRgba8 out(width, height);
  std::memcpy(out.data(), buffer.data(), buffer.size());  // OSMesa's row 0 is the bottom row
  OSMesaDestroyContext(ctx);
  return out;
}

namespace {

void load(GLenum mode, const glm::mat4& m) {
  glMatrixMode(mode);
  glLoadMatrixf(&m[0][0]);
}

}  // namespace

ImageRgba8 osmesa_triangles(int width, int height, std::span<const OsmesaVertex> v,
                            glm::vec4 clear_color, const OsmesaOptions& options) {
  return render_in_osmesa(width, height, [&] {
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
  });
}

ImageRgba8 osmesa_lit(int width, int height, const OsmesaLitScene& scene, glm::vec4 clear_color) {
  if (scene.lights.size() > 8) throw Error(ErrorKind::kInvalidArgument, "osmesa: at most 8 lights");
  return render_in_osmesa(width, height, [&] {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glShadeModel(scene.flat ? GL_FLAT : GL_SMOOTH);
    const shading::LightingModel& model = scene.model;
    const glm::vec4 global{model.global_ambient, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &global[0]);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? 1 : 0);
    // The lights are in eye coordinates: set them under an identity model-view.
    load(GL_MODELVIEW, glm::mat4(1));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const shading::Light& l = scene.lights[i];
      const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
      glEnable(id);
      const glm::vec4 ambient{l.ambient, 1}, diffuse{l.diffuse, 1}, specular{l.specular, 1};
      glLightfv(id, GL_POSITION, &l.position[0]);
      glLightfv(id, GL_AMBIENT, &ambient[0]);
      glLightfv(id, GL_DIFFUSE, &diffuse[0]);
      glLightfv(id, GL_SPECULAR, &specular[0]);
      glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
      glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
      glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
      glLightfv(id, GL_SPOT_DIRECTION, &l.spot_direction[0]);
      glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
      glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
    }
    const shading::Material& m = scene.material;
    const glm::vec4 ambient{m.ambient, m.alpha}, diffuse{m.diffuse, m.alpha},
        specular{m.specular, m.alpha}, emission{m.emission, m.alpha};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &ambient[0]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &diffuse[0]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &specular[0]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &emission[0]);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
    if (scene.fog) {
      const shading::Fog& f = *scene.fog;
      glEnable(GL_FOG);
      glHint(GL_FOG_HINT, GL_NICEST);
      const GLint modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
      glFogi(GL_FOG_MODE, modes[static_cast<int>(f.mode)]);
      const glm::vec4 color{f.color, 1};
      glFogfv(GL_FOG_COLOR, &color[0]);
      glFogf(GL_FOG_DENSITY, f.density);
      glFogf(GL_FOG_START, f.start);
      glFogf(GL_FOG_END, f.end);
    }
    load(GL_PROJECTION, scene.projection);
    load(GL_MODELVIEW, scene.modelview);
    glClearColor(clear_color.r, clear_color.g, clear_color.b, clear_color.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (scene.indices.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, scene.positions.data());
    glNormalPointer(GL_FLOAT, 0, scene.normals.data());
    if (scene.texture != nullptr) {
      bind_osmesa_texture(*scene.texture);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(2, GL_FLOAT, 0, scene.texcoords.data());
    }
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(scene.indices.size()), GL_UNSIGNED_INT,
                   scene.indices.data());
  });
}

}  // namespace facet::reference
