// glGetString and glGetStringi (GL 1.5 §6.1.11, GL 3.0 §6.1.11): who made the implementation,
// which lanes it draws with, the version, and the extensions Facet's GL implements.
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "extensions.hpp"
#include "facet/core/lanes.hpp"

namespace facet::gl {

// Only those whose every enum and entry point is implemented.
std::span<const char* const> extensions() noexcept {
  static constexpr const char* kNames[] = {
      "GL_ARB_depth_texture",
      "GL_ARB_draw_buffers",
      "GL_ARB_imaging",
      "GL_ARB_multitexture",
      "GL_ARB_occlusion_query",
      "GL_ARB_point_parameters",
      "GL_ARB_sampler_objects",
      "GL_ARB_shadow",
      "GL_ARB_texture_border_clamp",
      "GL_ARB_texture_compression",
      "GL_ARB_texture_cube_map",
      "GL_ARB_texture_env_add",
      "GL_ARB_texture_env_combine",
      "GL_ARB_texture_env_crossbar",
      "GL_ARB_texture_env_dot3",
      "GL_ARB_texture_mirrored_repeat",
      "GL_ARB_texture_non_power_of_two",
      "GL_ARB_transpose_matrix",
      "GL_ARB_vertex_array_object",
      "GL_ARB_vertex_buffer_object",
      "GL_ARB_window_pos",
      "GL_EXT_bgra",
      "GL_EXT_blend_color",
      "GL_EXT_blend_equation_separate",
      "GL_EXT_blend_func_separate",
      "GL_EXT_blend_minmax",
      "GL_EXT_blend_subtract",
      "GL_EXT_copy_texture",
      "GL_EXT_draw_range_elements",
      "GL_EXT_fog_coord",
      "GL_EXT_framebuffer_blit",
      "GL_EXT_framebuffer_multisample",
      "GL_EXT_framebuffer_object",
      "GL_EXT_multi_draw_arrays",
      "GL_EXT_packed_pixels",
      "GL_EXT_point_parameters",
      "GL_EXT_rescale_normal",
      "GL_EXT_secondary_color",
      "GL_EXT_separate_specular_color",
      "GL_EXT_shadow_funcs",
      "GL_EXT_stencil_wrap",
      "GL_EXT_subtexture",
      "GL_EXT_texture3D",
      "GL_EXT_texture_edge_clamp",
      "GL_EXT_texture_env_add",
      "GL_EXT_texture_env_combine",
      "GL_EXT_texture_lod_bias",
      "GL_EXT_texture_object",
      "GL_SGIS_generate_mipmap",
      "GL_SGIS_texture_edge_clamp",
      "GL_SGIS_texture_lod",
  };
  return kNames;
}

namespace {

const std::string& extension_string() {
  static const std::string joined = [] {
    std::string s;
    for (const char* name : extensions()) {
      if (!s.empty()) s += ' ';
      s += name;
    }
    return s;
  }();
  return joined;
}

const char* renderer_name() {
  if (facet::simd::avx512()) return "Facet (8 lanes, AVX-512)";
  if (facet::simd::avx2()) return "Facet (8 lanes, AVX2)";
  return "Facet (4 lanes, SSE)";
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" const GLubyte* glGetString(GLenum name) {
  return entry::query<const GLubyte*>("glGetString", nullptr, [=](Context& c) -> const GLubyte* {
    const char* s = nullptr;
    switch (name) {
      case GL_VENDOR:
        s = "Facet";
        break;
      case GL_RENDERER:
        s = facet::gl::renderer_name();
        break;
      case GL_VERSION:
        s = "2.0 Facet " FACET_VERSION;
        break;
      // The GLSL versions the compiler takes (glsl::compile), though GL_VERSION names 2.0
      // until the rest of GL 2.1–3.3 is in.
      case GL_SHADING_LANGUAGE_VERSION:
        s = "3.30";
        break;
      case GL_EXTENSIONS:
        s = facet::gl::extension_string().c_str();
        break;
      default:
        c.invalid_enum("name", name);
        return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
  });
}

extern "C" const GLubyte* glGetStringi(GLenum name, GLuint index) {
  return entry::query<const GLubyte*>("glGetStringi", nullptr, [=](Context& c) -> const GLubyte* {
    if (name != GL_EXTENSIONS) {
      c.invalid_enum("name", name);
      return nullptr;
    }
    const auto names = facet::gl::extensions();
    if (index >= names.size()) {
      c.error(GL_INVALID_VALUE, "index is past GL_NUM_EXTENSIONS");
      return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(names[index]);
  });
}
