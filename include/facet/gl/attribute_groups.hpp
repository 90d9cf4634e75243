// The state of a GL context, one struct per glPushAttrib group (GL 1.5 §6.1.14, table 6.5 on):
// what glPushAttrib saves, glGet* reads and a draw turns into pipeline state. Values are kept
// as GL gives them (enums as GLenum, colours as floats), defaults are the spec's initial values.
// The enables live in the groups they belong to; GL_ENABLE_BIT saves them from there.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <GL/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "facet/gl/imaging.hpp"
#include "facet/gl/limits.hpp"

namespace facet::gl {

// The current raster position (GL 1.5 §2.13): window coordinates (x, y, z and the clip w),
// whether it is valid, and the colours, texture coordinates and distance the vertex
// processing gave it, which glBitmap's and glDrawPixels' fragments take.
struct RasterPosition {
  glm::vec4 window{0, 0, 0, 1};
  bool valid = true;
  glm::vec4 color{1, 1, 1, 1};
  glm::vec4 secondary_color{0, 0, 0, 1};
  std::array<glm::vec4, kMaxTextureUnits> tex_coords = unit_coords();
  float distance = 0;

  static std::array<glm::vec4, kMaxTextureUnits> unit_coords() {
    std::array<glm::vec4, kMaxTextureUnits> a{};
    a.fill(glm::vec4{0, 0, 0, 1});
    return a;
  }
};

// GL_CURRENT_BIT: the attributes the next vertex takes, and the raster position.
struct CurrentGroup {
  RasterPosition raster;
  glm::vec4 color{1, 1, 1, 1};
  glm::vec4 secondary_color{0, 0, 0, 1};
  glm::vec3 normal{0, 0, 1};
  std::array<glm::vec4, kMaxTextureUnits> tex_coords = filled(glm::vec4{0, 0, 0, 1});
  float fog_coord = 0;
  bool edge_flag = true;
  float index = 1;  // colour-index mode's current index: kept, unused in RGBA mode

  template <typename T>
  static constexpr std::array<T, kMaxTextureUnits> filled(T value) {
    std::array<T, kMaxTextureUnits> a{};
    a.fill(value);
    return a;
  }
};

// GL_POINT_BIT, with GL 1.4's point parameters (glPointParameter).
struct PointGroup {
  float size = 1;
  bool smooth = false;
  float size_min = 0, size_max = kMaxPointSize;
  float fade_threshold = 1;
  glm::vec3 distance_attenuation{1, 0, 0};
  // GL 2.0's point sprites: points textured across their square (GL_COORD_REPLACE per unit),
  // gl_PointCoord's origin, and whether a program's gl_PointSize sizes its points.
  bool sprite = false;
  GLenum sprite_origin = GL_UPPER_LEFT;
  bool program_size = false;  // GL_VERTEX_PROGRAM_POINT_SIZE
};

// GL_LINE_BIT.
struct LineGroup {
  float width = 1;
  bool smooth = false;
  bool stipple = false;
  GLint stipple_factor = 1;
  GLushort stipple_pattern = 0xFFFF;
};

// GL_POLYGON_BIT.
struct PolygonGroup {
  bool cull = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum front_mode = GL_FILL, back_mode = GL_FILL;
  float offset_factor = 0, offset_units = 0;
  bool offset_fill = false, offset_line = false, offset_point = false;
  bool smooth = false;
  bool stipple = false;
};

// GL_POLYGON_STIPPLE_BIT: the 32 × 32 pattern, row y's bit x (1 << x) for window pixel
// (x mod 32, y mod 32).
struct PolygonStippleGroup {
  std::array<std::uint32_t, 32> rows = all_ones();

  static std::array<std::uint32_t, 32> all_ones() {
    std::array<std::uint32_t, 32> r{};
    r.fill(0xFFFFFFFFu);
    return r;
  }
  bool passes(int x, int y) const noexcept {
    return ((rows[static_cast<std::size_t>(y & 31)] >> (x & 31)) & 1u) != 0;
  }
};

// A material's parameters (GL 1.5 table 2.11); its alpha is the diffuse colour's.
struct MaterialState {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  glm::vec4 specular{0, 0, 0, 1};
  glm::vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

// A light (GL 1.5 table 2.10), its position and spot direction in eye coordinates as glLight
// fixed them.
struct LightState {
  bool enabled = false;
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{0, 0, 0, 1};   // light 0's is white
  glm::vec4 specular{0, 0, 0, 1};  // light 0's is white
  glm::vec4 position{0, 0, 1, 0};
  glm::vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0, spot_cutoff = 180;
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
};

// GL_LIGHTING_BIT: the shade model, lights, the light model, materials, colour material.
struct LightingGroup {
  GLenum shade_model = GL_SMOOTH;
  bool lighting = false;
  std::array<LightState, kMaxLights> lights = first_light_white();
  glm::vec4 model_ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false;
  bool two_side = false;
  GLenum color_control = GL_SINGLE_COLOR;
  std::array<MaterialState, 2> materials{};  // front, back
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;

  static std::array<LightState, kMaxLights> first_light_white() {
    std::array<LightState, kMaxLights> l{};
    l[0].diffuse = l[0].specular = {1, 1, 1, 1};
    return l;
  }
};

// GL_DEPTH_BUFFER_BIT.
struct DepthGroup {
  bool test = false;
  GLenum func = GL_LESS;
  bool write_mask = true;
  double clear = 1;
};

// GL_STENCIL_BUFFER_BIT, both faces as GL 2.0's separate stencil has them.
struct StencilFaceState {
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  GLuint value_mask = ~0u;
  GLuint write_mask = ~0u;
  GLenum fail = GL_KEEP, depth_fail = GL_KEEP, depth_pass = GL_KEEP;
};
struct StencilGroup {
  bool test = false;
  StencilFaceState front, back;
  GLint clear = 0;
};

// GL_VIEWPORT_BIT.
struct ViewportGroup {
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
  double near = 0, far = 1;
};

// GL_TRANSFORM_BIT.
struct TransformGroup {
  GLenum matrix_mode = GL_MODELVIEW;
  bool normalize = false;
  bool rescale_normal = false;
  std::array<glm::dvec4, kMaxClipPlanes> clip_planes{};  // in eye space
  std::array<bool, kMaxClipPlanes> clip_enabled{};
};

// GL_COLOR_BUFFER_BIT.
struct ColorBufferGroup {
  bool alpha_test = false;
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0;
  bool blend = false;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_equation_rgb = GL_FUNC_ADD, blend_equation_alpha = GL_FUNC_ADD;
  glm::vec4 blend_color{0, 0, 0, 0};
  bool dither = true;
  bool logic_op = false;
  GLenum logic_op_mode = GL_COPY;
  std::array<bool, 4> color_mask{true, true, true, true};
  glm::vec4 clear_color{0, 0, 0, 0};
  GLenum draw_buffer = GL_BACK;
  float clear_index = 0;    // colour-index mode's: kept, unused in RGBA mode
  GLuint index_mask = ~0u;  // likewise
};

// GL_ACCUM_BUFFER_BIT.
struct AccumGroup {
  glm::vec4 clear{0, 0, 0, 0};
};

// GL_MULTISAMPLE_BIT: the multisample enables and glSampleCoverage (multisample.cpp: on a
// multisampled surface GL_MULTISAMPLE turns multisampled rasterization on and off).
struct MultisampleGroup {
  bool multisample = true;
  bool sample_alpha_to_coverage = false, sample_alpha_to_one = false, sample_coverage = false;
  float coverage_value = 1;
  bool coverage_invert = false;
};

// GL_SCISSOR_BIT.
struct ScissorGroup {
  bool test = false;
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
};

// GL_FOG_BIT.
struct FogGroup {
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1, start = 0, end = 1;
  glm::vec4 color{0, 0, 0, 0};
  GLenum coord_src = GL_FRAGMENT_DEPTH;
  bool color_sum = false;  // GL_COLOR_SUM: the secondary colour added before fog (§3.9)
};

// One texture coordinate's generation (glTexGen, GL 1.5 §2.11.4): the eye plane as glTexGen
// fixed it, multiplied by the inverse modelview matrix of the call.
struct TexGenState {
  bool enabled = false;
  GLenum mode = GL_EYE_LINEAR;
  glm::vec4 object_plane{0, 0, 0, 0};
  glm::vec4 eye_plane{0, 0, 0, 0};
};

// One texture unit's state: its enables and bindings per target (1D, 2D, 3D, cube map: the
// order of TextureTargetIndex), its environment (glTexEnv, with GL_COMBINE's state of
// GL 1.5 §3.8.13) and its coordinates' generation (s, t, r, q).
struct TextureUnitState {
  std::array<bool, 4> enabled{};
  std::array<GLuint, 4> bound{};
  GLenum env_mode = GL_MODULATE;
  glm::vec4 env_color{0, 0, 0, 0};
  float lod_bias = 0;          // GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS
  bool coord_replace = false;  // GL_POINT_SPRITE's GL_COORD_REPLACE
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> source_alpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operand_rgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operand_alpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1, alpha_scale = 1;
  std::array<TexGenState, 4> gen = default_gen();

  static std::array<TexGenState, 4> default_gen() {
    std::array<TexGenState, 4> g{};
    g[0].object_plane = g[0].eye_plane = {1, 0, 0, 0};
    g[1].object_plane = g[1].eye_plane = {0, 1, 0, 0};
    return g;
  }
};

// GL_TEXTURE_BIT (less the bound objects' parameters, which glPushAttrib saves beside it).
struct TextureGroup {
  std::array<TextureUnitState, kMaxTextureUnits> units{};
  GLenum active = GL_TEXTURE0;

  TextureUnitState& active_unit() { return units[static_cast<std::size_t>(active - GL_TEXTURE0)]; }
  const TextureUnitState& active_unit() const {
    return units[static_cast<std::size_t>(active - GL_TEXTURE0)];
  }
};

// GL_HINT_BIT.
struct HintGroup {
  GLenum perspective_correction = GL_DONT_CARE;
  GLenum point_smooth = GL_DONT_CARE;
  GLenum line_smooth = GL_DONT_CARE;
  GLenum polygon_smooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
  GLenum generate_mipmap = GL_DONT_CARE;
};

// Pixel transfer (glPixelTransfer, glPixelMap, glPixelZoom: GL 1.5 §3.6.3, §3.6.5), which with
// the read buffer is GL_PIXEL_MODE_BIT's state. The colour maps are R_TO_R, G_TO_G, B_TO_B and
// A_TO_A, GL_PIXEL_MAP_R_TO_R's order; the index maps are kept for glGetPixelMap.
struct PixelTransferGroup {
  glm::vec4 scale{1, 1, 1, 1}, bias{0, 0, 0, 0};
  float depth_scale = 1, depth_bias = 0;
  bool map_color = false, map_stencil = false;
  GLint index_shift = 0, index_offset = 0;
  float zoom_x = 1, zoom_y = 1;
  // GL_PIXEL_MAP_I_TO_I … GL_PIXEL_MAP_A_TO_A, in the enums' order; each starts as one entry 0.
  std::array<std::vector<float>, 10> maps = one_zero();

  static std::array<std::vector<float>, 10> one_zero() {
    std::array<std::vector<float>, 10> m;
    for (auto& v : m) v.assign(1, 0.0f);
    return m;
  }
  // The imaging subset's modes (imaging.hpp).
  ImagingModes imaging;

  // Scale and bias, then the colour maps when on (GL 1.5 §3.6.5), not clamped (the maps clamp
  // what they look up).
  glm::vec4 transfer(glm::vec4 c) const;
  // Whether transfer() changes no colour in [0, 1] (the imaging stages aside).
  bool identity() const { return scale == glm::vec4(1) && bias == glm::vec4(0) && !map_color; }
};

// GL_LIST_BIT.
struct ListGroup {
  GLuint base = 0;
};

// glPixelStore's pack and unpack state (client state: glPushClientAttrib's
// GL_CLIENT_PIXEL_STORE_BIT).
struct PixelStoreModes {
  bool swap_bytes = false;
  bool lsb_first = false;
  GLint row_length = 0;
  GLint image_height = 0;
  GLint skip_rows = 0;
  GLint skip_pixels = 0;
  GLint skip_images = 0;
  GLint alignment = 4;
};

}  // namespace facet::gl
