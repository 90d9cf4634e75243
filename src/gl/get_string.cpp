// glGetString (GL 1.5 §6.1.11): who made the implementation, which lanes it draws with, the
// version, and the extensions Facet's GL implements.
#include <GL/gl.h>

#include "entry.hpp"
#include "facet/core/lanes.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

const char* renderer_name() {
  if (facet::simd::avx512()) return "Facet (8 lanes, AVX-512)";
  if (facet::simd::avx2()) return "Facet (8 lanes, AVX2)";
  return "Facet (4 lanes, SSE)";
}

}  // namespace

extern "C" const GLubyte* glGetString(GLenum name) {
  return entry::query<const GLubyte*>("glGetString", nullptr, [=](Context& c) -> const GLubyte* {
    const char* s = nullptr;
    switch (name) {
      case GL_VENDOR:
        s = "Facet";
        break;
      case GL_RENDERER:
        s = renderer_name();
        break;
      case GL_VERSION:
        s = "1.5 Facet " FACET_VERSION;
        break;
      // The GLSL versions the compiler takes (glsl::compile), though GL_VERSION names 1.5
      // until the rest of GL 2.0 is in.
      case GL_SHADING_LANGUAGE_VERSION:
        s = "3.30";
        break;
      // Only those whose every enum and entry point is implemented.
      case GL_EXTENSIONS:
        s = "GL_ARB_depth_texture GL_ARB_imaging GL_ARB_multitexture GL_ARB_occlusion_query "
            "GL_ARB_point_parameters GL_ARB_shadow GL_ARB_texture_border_clamp "
            "GL_ARB_texture_compression GL_ARB_texture_cube_map GL_ARB_texture_env_add "
            "GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 "
            "GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two "
            "GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_window_pos GL_EXT_bgra "
            "GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate "
            "GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_copy_texture "
            "GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_multi_draw_arrays "
            "GL_EXT_packed_pixels GL_EXT_point_parameters GL_EXT_rescale_normal "
            "GL_EXT_secondary_color GL_EXT_separate_specular_color GL_EXT_shadow_funcs "
            "GL_EXT_stencil_wrap GL_EXT_subtexture GL_EXT_texture3D GL_EXT_texture_edge_clamp "
            "GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_lod_bias "
            "GL_EXT_texture_object GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp "
            "GL_SGIS_texture_lod";
        break;
      default:
        c.invalid_enum("name", name);
        return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
  });
}
