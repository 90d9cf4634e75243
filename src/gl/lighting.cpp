// Lighting state (GL 1.5 §2.14): the shade model, the lights (glLight: a position and a spot
// direction are fixed in eye coordinates by the modelview matrix current at the call), the
// light model, materials (glMaterial, also between glBegin and glEnd) and colour material, with
// their queries. The lighting itself is done per vertex by fixed_function.cpp.
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>

#include "entry.hpp"

using facet::gl::Context;
using facet::gl::LightState;
using facet::gl::MaterialState;
namespace entry = facet::gl::entry;

namespace {

// How many values each parameter takes; 0 for a name the call does not know.
int light_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

int material_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

bool is_color(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE;
}

// The values of an integer call as floats: colours map [−2³¹ + 1, 2³¹ − 1] onto [−1, 1]
// (GL 1.5 table 2.9), the rest are taken as they are.
std::array<float, 4> values_of(const GLint* p, int n, bool color) {
  std::array<float, 4> v{};
  for (int i = 0; i < n; ++i)
    v[i] = color ? static_cast<float>(p[i] / 2147483647.0) : static_cast<float>(p[i]);
  return v;
}
std::array<float, 4> values_of(const GLfloat* p, int n, bool) {
  std::array<float, 4> v{};
  for (int i = 0; i < n; ++i) v[i] = p[i];
  return v;
}

void light(const char* name, GLenum which, GLenum pname, std::array<float, 4> v, bool vector) {
  entry::command(name, [=](Context& c) {
    if (which < GL_LIGHT0 || which >= GL_LIGHT0 + facet::gl::kMaxLights)
      return c.invalid_enum("light", which);
    const int n = light_values(pname);
    if (n == 0 || (!vector && n > 1)) return c.invalid_enum("pname", pname);
    LightState& l = c.lighting.lights[which - GL_LIGHT0];
    const glm::vec4 value(v[0], v[1], v[2], v[3]);
    switch (pname) {
      case GL_AMBIENT:
        l.ambient = value;
        break;
      case GL_DIFFUSE:
        l.diffuse = value;
        break;
      case GL_SPECULAR:
        l.specular = value;
        break;
      case GL_POSITION:
        l.position = c.modelview() * value;
        break;
      case GL_SPOT_DIRECTION:
        l.spot_direction = glm::mat3(c.modelview()) * glm::vec3(value);
        break;
      case GL_SPOT_EXPONENT:
        if (v[0] < 0 || v[0] > 128)
          return c.error(GL_INVALID_VALUE, "the exponent is outside [0, 128]");
        l.spot_exponent = v[0];
        break;
      case GL_SPOT_CUTOFF:
        if ((v[0] < 0 || v[0] > 90) && v[0] != 180)
          return c.error(GL_INVALID_VALUE, "the cutoff is outside [0, 90] and not 180");
        l.spot_cutoff = v[0];
        break;
      default:
        if (v[0] < 0) return c.error(GL_INVALID_VALUE, "an attenuation is negative");
        if (pname == GL_CONSTANT_ATTENUATION) l.constant_attenuation = v[0];
        if (pname == GL_LINEAR_ATTENUATION) l.linear_attenuation = v[0];
        if (pname == GL_QUADRATIC_ATTENUATION) l.quadratic_attenuation = v[0];
        break;
    }
  });
}

void light_model(const char* name, GLenum pname, std::array<float, 4> v, bool vector) {
  entry::command(name, [=](Context& c) {
    switch (pname) {
      case GL_LIGHT_MODEL_AMBIENT:
        if (!vector) return c.invalid_enum("pname", pname);
        c.lighting.model_ambient = {v[0], v[1], v[2], v[3]};
        return;
      case GL_LIGHT_MODEL_LOCAL_VIEWER:
        c.lighting.local_viewer = v[0] != 0;
        return;
      case GL_LIGHT_MODEL_TWO_SIDE:
        c.lighting.two_side = v[0] != 0;
        return;
      case GL_LIGHT_MODEL_COLOR_CONTROL: {
        const auto mode = static_cast<GLenum>(v[0]);
        if (mode != GL_SINGLE_COLOR && mode != GL_SEPARATE_SPECULAR_COLOR)
          return c.invalid_enum("colour control", mode);
        c.lighting.color_control = mode;
        return;
      }
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

void material(const char* name, GLenum face, GLenum pname, std::array<float, 4> v, bool vector) {
  entry::command(
      name,
      [=](Context& c) {
        if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
          return c.invalid_enum("face", face);
        const int n = material_values(pname);
        if (n == 0 || (!vector && n > 1)) return c.invalid_enum("pname", pname);
        if (pname == GL_SHININESS && (v[0] < 0 || v[0] > 128))
          return c.error(GL_INVALID_VALUE, "the shininess is outside [0, 128]");
        if (pname == GL_COLOR_INDEXES) return;  // colour-index lighting: out of scope
        const glm::vec4 value(v[0], v[1], v[2], v[3]);
        c.change_material(face, [&](MaterialState& m) {
          switch (pname) {
            case GL_AMBIENT:
              m.ambient = value;
              break;
            case GL_DIFFUSE:
              m.diffuse = value;
              break;
            case GL_SPECULAR:
              m.specular = value;
              break;
            case GL_EMISSION:
              m.emission = value;
              break;
            case GL_AMBIENT_AND_DIFFUSE:
              m.ambient = m.diffuse = value;
              break;
            default:
              m.shininess = v[0];
              break;
          }
        });
      },
      entry::kInside);
}

template <typename T>
void get_light(const char* name, GLenum which, GLenum pname, T* out) {
  entry::immediate(name, [=](Context& c) {
    if (which < GL_LIGHT0 || which >= GL_LIGHT0 + facet::gl::kMaxLights)
      return c.invalid_enum("light", which);
    const LightState& l = c.lighting.lights[which - GL_LIGHT0];
    const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
    glm::vec4 v(0);
    switch (pname) {
      case GL_AMBIENT:
        v = l.ambient;
        break;
      case GL_DIFFUSE:
        v = l.diffuse;
        break;
      case GL_SPECULAR:
        v = l.specular;
        break;
      case GL_POSITION:
        v = l.position;
        break;
      case GL_SPOT_DIRECTION:
        v = glm::vec4(l.spot_direction, 0);
        break;
      case GL_SPOT_EXPONENT:
        v.x = l.spot_exponent;
        break;
      case GL_SPOT_CUTOFF:
        v.x = l.spot_cutoff;
        break;
      case GL_CONSTANT_ATTENUATION:
        v.x = l.constant_attenuation;
        break;
      case GL_LINEAR_ATTENUATION:
        v.x = l.linear_attenuation;
        break;
      case GL_QUADRATIC_ATTENUATION:
        v.x = l.quadratic_attenuation;
        break;
      default:
        return c.invalid_enum("pname", pname);
    }
    for (int i = 0; i < light_values(pname); ++i) {
      if constexpr (std::is_same_v<T, GLint>)
        out[i] = color ? static_cast<GLint>(v[i] * 2147483647.0) : static_cast<GLint>(v[i]);
      else
        out[i] = v[i];
    }
  });
}

template <typename T>
void get_material(const char* name, GLenum face, GLenum pname, T* out) {
  entry::immediate(name, [=](Context& c) {
    if (face != GL_FRONT && face != GL_BACK) return c.invalid_enum("face", face);
    const MaterialState& m = c.lighting.materials[face == GL_BACK ? 1 : 0];
    glm::vec4 v(0);
    switch (pname) {
      case GL_AMBIENT:
        v = m.ambient;
        break;
      case GL_DIFFUSE:
        v = m.diffuse;
        break;
      case GL_SPECULAR:
        v = m.specular;
        break;
      case GL_EMISSION:
        v = m.emission;
        break;
      case GL_SHININESS:
        v.x = m.shininess;
        break;
      case GL_COLOR_INDEXES:
        v = {0, 1, 1, 0};
        break;
      default:
        return c.invalid_enum("pname", pname);
    }
    const bool color = is_color(pname);
    for (int i = 0; i < material_values(pname); ++i) {
      if constexpr (std::is_same_v<T, GLint>)
        out[i] = color ? static_cast<GLint>(v[i] * 2147483647.0) : static_cast<GLint>(v[i]);
      else
        out[i] = v[i];
    }
  });
}

}  // namespace

extern "C" {

void glShadeModel(GLenum mode) {
  entry::command("glShadeModel", [=](Context& c) {
    if (mode != GL_FLAT && mode != GL_SMOOTH) return c.invalid_enum("mode", mode);
    c.lighting.shade_model = mode;
  });
}

void glLightf(GLenum l, GLenum pname, GLfloat p) {
  light("glLightf", l, pname, {p}, false);
}
void glLighti(GLenum l, GLenum pname, GLint p) {
  light("glLighti", l, pname, {static_cast<float>(p)}, false);
}
void glLightfv(GLenum l, GLenum pname, const GLfloat* p) {
  light("glLightfv", l, pname, values_of(p, light_values(pname), false), true);
}
void glLightiv(GLenum l, GLenum pname, const GLint* p) {
  light("glLightiv", l, pname, values_of(p, light_values(pname), is_color(pname)), true);
}

void glLightModelf(GLenum pname, GLfloat p) {
  light_model("glLightModelf", pname, {p}, false);
}
void glLightModeli(GLenum pname, GLint p) {
  light_model("glLightModeli", pname, {static_cast<float>(p)}, false);
}
void glLightModelfv(GLenum pname, const GLfloat* p) {
  light_model("glLightModelfv", pname, values_of(p, pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1, false),
              true);
}
void glLightModeliv(GLenum pname, const GLint* p) {
  const bool ambient = pname == GL_LIGHT_MODEL_AMBIENT;
  light_model("glLightModeliv", pname, values_of(p, ambient ? 4 : 1, ambient), true);
}

void glMaterialf(GLenum face, GLenum pname, GLfloat p) {
  material("glMaterialf", face, pname, {p}, false);
}
void glMateriali(GLenum face, GLenum pname, GLint p) {
  material("glMateriali", face, pname, {static_cast<float>(p)}, false);
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* p) {
  material("glMaterialfv", face, pname, values_of(p, material_values(pname), false), true);
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* p) {
  material("glMaterialiv", face, pname, values_of(p, material_values(pname), is_color(pname)),
           true);
}

void glColorMaterial(GLenum face, GLenum mode) {
  entry::command("glColorMaterial", [=](Context& c) {
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
      return c.invalid_enum("face", face);
    if (!is_color(mode)) return c.invalid_enum("mode", mode);
    c.lighting.color_material_face = face;
    c.lighting.color_material_mode = mode;
    c.track_color_material();
  });
}

void glGetLightfv(GLenum l, GLenum pname, GLfloat* p) {
  get_light("glGetLightfv", l, pname, p);
}
void glGetLightiv(GLenum l, GLenum pname, GLint* p) {
  get_light("glGetLightiv", l, pname, p);
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* p) {
  get_material("glGetMaterialfv", face, pname, p);
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* p) {
  get_material("glGetMaterialiv", face, pname, p);
}

}  // extern "C"
