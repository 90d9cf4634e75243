// Context — one GL rendering context: all of its state and objects, and the draws that turn
// that state into pipeline state and shaders (DESIGN.md, "The GL libraries").
//
// What the context owns: the state, in one struct per glPushAttrib group (attribute_groups.hpp),
// the matrix stacks, the error flag, glBegin/glEnd's gathered vertices, display lists, and the
// default framebuffer a surface gives it (OSMesa's client buffer, later a GLUT window). What the
// rest of Facet owns: vertex processing, clipping, rasterization and the fragment operations
// (pipeline), which a draw reaches through pipeline::Renderer (fixed_function.cpp). The C entry
// points (src/gl/*.cpp, one file per state group, as Mesa's main/ has them) validate their
// arguments, record an error and return, or set the state here; nothing but glEnd, the array
// draws, glClear and the pixel operations draws.
//
// A context is current on at most one thread (make_current); entry points find it through
// current_context(). GLSL programs and GLUT windows will live here too: a program object is
// context state like a texture, and a window is one more kind of surface.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <GL/gl.h>

#include "facet/geom/evaluators.hpp"
#include "facet/gl/attrib_stack.hpp"
#include "facet/gl/attribute_groups.hpp"
#include "facet/gl/display_list.hpp"
#include "facet/gl/error_flag.hpp"
#include "facet/gl/feedback.hpp"
#include "facet/gl/fixed_vertex.hpp"
#include "facet/gl/framebuffer_objects.hpp"
#include "facet/gl/imaging.hpp"
#include "facet/gl/immediate_vertices.hpp"
#include "facet/gl/matrix_stack.hpp"
#include "facet/gl/occlusion_queries.hpp"
#include "facet/gl/selection.hpp"
#include "facet/gl/shader_objects.hpp"
#include "facet/gl/texture_objects.hpp"
#include "facet/gl/vertex_arrays.hpp"
#include "facet/gl/vertex_source.hpp"
#include "facet/pipeline/accumulation_buffer.hpp"
#include "facet/pipeline/framebuffer.hpp"
#include "facet/pipeline/primitive_assembly.hpp"
#include "facet/pipeline/render_state.hpp"
#include "facet/pipeline/renderer.hpp"

namespace facet::gl {

// The buffers a context's default framebuffer has, as the context was created with them (the
// OSMesa or GLUT display mode). Zero bits: no such buffer, and its tests pass as GL says.
struct SurfaceConfig {
  int depth_bits = 24;   // 0, 24 or 32
  int stencil_bits = 8;  // 0 or 8
  int accum_bits = 0;    // per component: 0 or 16
  bool double_buffered = false;
  int samples = 1;  // 1, or multisampled: 4 or 8 (pipeline::Framebuffer's)
};

class Context {
 public:
  // Worker threads: `threads` (−1: FACET_THREADS when set, else every core).
  explicit Context(const SurfaceConfig& config, int threads = -1);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // --- the surface: the default framebuffer's size and colour format ---
  // Gives the context a default framebuffer of this size (keeping the one it has when size and
  // format are the same). The first time, the viewport and scissor become the whole surface,
  // as GL sets them when a context is first made current.
  void bind_surface(int width, int height, pipeline::ColorFormat format);
  bool has_surface() const noexcept { return framebuffer_ != nullptr; }
  pipeline::Framebuffer& surface() { return *framebuffer_; }
  // The accumulation buffer, with the surface when it was asked for (null otherwise).
  pipeline::AccumulationBuffer* accumulation_buffer() noexcept { return accum_buffer_.get(); }
  const SurfaceConfig& config() const noexcept { return config_; }
  // Where the surface shows what was drawn (OSMesa copies it into the client's buffer; a window
  // is given it, window_system.hpp): called at each swap, and for a single-buffered surface
  // also at glFlush and glFinish.
  void set_presenter(std::function<void(Context&)> present) { present_ = std::move(present); }
  // The window system's display the surface is on (glXGetCurrentDisplay), null for OSMesa's.
  void set_display(void* display) noexcept { display_ = display; }
  void* display() const noexcept { return display_; }
  // glFlush and glFinish: a single-buffered surface shows what was drawn (multisampled: its
  // samples resolved first); a double-buffered one its front buffer, where glDrawBuffer names
  // it.
  void present();
  // The buffer swap: a double-buffered surface's back buffer becomes its front (GL 1.5 §4.2.1:
  // the new back buffer's contents are undefined; here, the old front's), then it is shown; a
  // single-buffered surface is shown as at glFlush.
  void swap_buffers();
  // What the surface shows: the front buffer where double-buffered, else the one buffer (RGBA8).
  const ImageRgba8& shown_image() const;

  // --- the framebuffers drawn into and read from (framebuffers.cpp) ---
  // What draws write: the bound draw framebuffer object's draw target (its images loaded), or
  // the surface; null where there is nothing to draw into (no surface yet, or the framebuffer
  // object is incomplete: then after GL_INVALID_FRAMEBUFFER_OPERATION). The target counts as
  // written from then on.
  pipeline::Framebuffer* draw_framebuffer();
  // What reads read, the same way: a framebuffer object's read target (its read buffer's image
  // as attachment 0), or the surface.
  pipeline::Framebuffer* read_framebuffer();
  // Writes what draws left in a framebuffer object's target back to its textures and
  // renderbuffers; called before anything else reads or changes them.
  void store_written_target();
  // The depth and stencil bits and the samples of the draw and of the read framebuffer.
  FramebufferObject::Bits draw_bits() const;
  FramebufferObject::Bits read_bits() const;
  // Whether a framebuffer object is bound for drawing or for reading.
  bool draws_to_object() const noexcept { return framebuffer_objects.draw_binding != 0; }
  bool reads_from_object() const noexcept { return framebuffer_objects.read_binding != 0; }

  // --- the colour buffers glDrawBuffer and glReadBuffer name (GL 1.5 §4.2.1) ---
  // Whether draws reach a double-buffered surface's front buffer (GL_FRONT, GL_FRONT_LEFT,
  // GL_LEFT, GL_FRONT_AND_BACK; a multisampled surface's front is its resolved picture, without
  // samples: its draws go to the back buffer), and attachment 0 (the back buffer, or a
  // single-buffered surface's one buffer).
  bool draws_front() const noexcept;
  bool draws_back() const noexcept;
  // Whether reads come from a double-buffered surface's front buffer.
  bool reads_front() const noexcept;
  // Runs `draw` for each colour buffer drawn into: attachment 0 as it is, the front buffer by
  // exchanging it with attachment 0 around the draw; into both, the depth and stencil buffers
  // as they were before the first pass for the second, so that each fragment is tested once
  // and written to both. With none, once (depth and stencil are still written).
  void each_draw_buffer(const std::function<void()>& draw);
  // Runs `read` with the buffer glReadBuffer names as attachment 0 (a single-sampled
  // double-buffered surface's front exchanged in for it; a multisampled one's back buffer).
  void from_read_buffer(const std::function<void()>& read);

  // --- errors ---
  // Records `code` (when no error is pending) for the entry point running now, and prints it
  // with FACET_GL_DEBUG=1. `why` says what was wrong.
  void error(GLenum code, std::string_view why);
  void invalid_enum(std::string_view what, GLenum value);
  GLenum take_error() noexcept { return errors_.take(); }
  // The entry point running now, for error messages (set by the entry-point helpers).
  const char* function() const noexcept { return function_; }
  void set_function(const char* name) noexcept { function_ = name; }

  // --- glBegin/glEnd ---
  bool inside_begin_end() const noexcept { return begin_mode_.has_value(); }
  void begin(GLenum mode);
  void end();
  // glVertex: the position with a copy of the current attributes.
  void vertex(const glm::vec4& position);
  // A vertex with attributes of its own at `position` (an evaluator's, glEvalCoord).
  void vertex_with(const FixedVertex& attributes, const glm::vec4& position);
  // Before current attribute `a` (an ImmediateAttribute) changes: between glBegin and glEnd,
  // the vertices from here on carry their own values of it (ImmediateVertices::changes). Every
  // call that sets a current attribute calls this first.
  void attribute_changes(int a) {
    if (begin_mode_) immediate_.changes(a, current, draw_material());
  }
  // The current attributes as a vertex (at the origin): what glVertex copies, and what a
  // disabled vertex array leaves to each vertex.
  FixedVertex current_vertex() const;

  // --- materials ---
  // Applies `change` to the material of `face` (GL_FRONT, GL_BACK or GL_FRONT_AND_BACK); between
  // glBegin and glEnd the vertices after it take the new material.
  template <typename Change>
  void change_material(GLenum face, Change change) {
    if (face != GL_BACK) change(lighting.materials[0]);
    if (face != GL_FRONT) change(lighting.materials[1]);
    if (!inside_begin_end()) return;
    attribute_changes(kMaterial);
    draw_materials_.push_back(lighting.materials);
  }
  // With GL_COLOR_MATERIAL on, the current colour becomes the material parameter(s)
  // glColorMaterial names (GL 1.5 §2.14.3): at glColor, at glColorMaterial and when enabled.
  void track_color_material() {
    if (!lighting.color_material) return;
    const glm::vec4 c = current.color;
    const GLenum mode = lighting.color_material_mode;
    auto set = [&](MaterialState& m) {
      if (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) m.ambient = c;
      if (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) m.diffuse = c;
      if (mode == GL_SPECULAR) m.specular = c;
      if (mode == GL_EMISSION) m.emission = c;
    };
    if (lighting.color_material_face != GL_BACK) set(lighting.materials[0]);
    if (lighting.color_material_face != GL_FRONT) set(lighting.materials[1]);
  }
  // The materials of the draw being made: the current ones, and those glMaterial set between
  // glBegin and glEnd (FixedVertex::material indexes them).
  std::span<const std::array<MaterialState, 2>> draw_materials() const noexcept {
    return draw_materials_;
  }

  // --- matrices ---
  // The stack of the current matrix mode (glMatrixMode), and its top.
  MatrixStack& matrix_stack();
  glm::mat4& matrix() { return matrix_stack().top(); }
  // Multiplies the current matrix by m on the right (glMultMatrix, glRotate, ...).
  void multiply_matrix(const glm::mat4& m);
  const glm::mat4& modelview() const noexcept { return modelview_.top(); }
  const glm::mat4& projection() const noexcept { return projection_.top(); }
  MatrixStack& stack(GLenum mode);

  // --- textures ---
  // The object bound to `target` on the active unit (glTexImage, glTexParameter change it).
  TextureObject* bound_texture(TextureTargetIndex target) const {
    return textures.find(target, texture.active_unit().bound[static_cast<std::size_t>(target)]);
  }
  // The texture matrix of unit `unit`.
  const glm::mat4& texture_matrix(int unit) const {
    return texture_matrices_[static_cast<std::size_t>(unit)].top();
  }

  // --- display lists ---
  DisplayLists& lists() noexcept { return lists_; }
  const DisplayLists& lists() const noexcept { return lists_; }

  // --- drawing ---
  // Draws `vertices` (assembled through `indices`, or in order when empty) with the fixed-
  // function pipeline under the current state.
  void draw(pipeline::Primitive primitive, const VertexSource& vertices,
            std::span<const std::uint32_t> indices = {});
  void draw(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
            std::span<const std::uint32_t> indices = {}) {
    draw(primitive, VertexSource(vertices), indices);
  }
  // Draws one-pixel fragments at window positions (x, y, and z in [0, 1]; pixel centres), each
  // with its vertex's colour, texture coordinates and fog coordinate, through the fragment
  // state: what glBitmap and glDrawPixels make.
  void draw_window_points(std::span<const FixedVertex> points);
  // A draw with the current GLSL program (program_draw.cpp), which Context::draw makes while
  // one is in use.
  void draw_program(pipeline::Primitive primitive, const VertexSource& vertices,
                    std::span<const std::uint32_t> indices, int instances = 1);
  // glRasterPos: the raster position of object coordinates `object`, through the vertex
  // processing of a vertex there with the current attributes.
  void set_raster_position(const glm::vec4& object);
  // A draw's indices: `indices`, or without them 0 … count − 1 (in `storage`).
  static std::span<const std::uint32_t> listed_indices(std::span<const std::uint32_t> indices,
                                                       std::size_t count,
                                                       std::vector<std::uint32_t>& storage) {
    if (!indices.empty()) return indices;
    storage.resize(count);
    for (std::size_t i = 0; i < count; ++i) storage[i] = static_cast<std::uint32_t>(i);
    return storage;
  }
  // In GL_FEEDBACK mode: what draw() would have drawn, written to the feedback buffer
  // (feedback.cpp), from the vertices as the vertex processing leaves them (feedback_vertices).
  void feedback(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                std::span<const std::uint32_t> indices);
  struct FeedbackShaded {
    glm::vec4 position{0}, color{1}, tex_coord{0, 0, 0, 1};  // clip coordinates, unit 0's
  };
  std::vector<FeedbackShaded> feedback_vertices(std::span<const FixedVertex> vertices);
  // In GL_SELECT mode: the hits of what draw() would have drawn (selection.cpp).
  void select(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
              std::span<const std::uint32_t> indices);
  // The colour pixel transfer (GL 1.5 §3.6.5) of an image drawn, copied, read or made into a
  // texture: glPixelTransfer's scale, bias and maps, the imaging stages (imaging.hpp), then
  // each component clamped to [0, 1]. `pixels` holds width × height colours (× depth images
  // for 3D), replaced by the result; a REDUCE convolution changes `width` and `height`. False
  // where a histogram or minmax with its sink set consumed the pixels.
  bool transfer_colors(ImageShape shape, std::vector<glm::vec4>& pixels, int& width, int& height);
  // Whether transfer_colors leaves colours in [0, 1] as they are.
  bool colors_transfer_unchanged() const;
  // The colour buffer's pixels of a w × h rectangle at (x, y) as RGBA floats, or with `depths`
  // the depth buffer's values (through the depth scale and bias) in each component; 0 outside
  // the buffer.
  std::vector<glm::vec4> read_colors(GLint x, GLint y, GLsizei w, GLsizei h, bool depths = false);
  // glClear's `mask`, under the scissor and the write masks.
  void clear(GLbitfield mask);
  // glClearBuffer's: draw buffer `draw_buffer`'s colour (−1: none), the depth, the stencil.
  void clear_buffer(int draw_buffer, std::optional<glm::vec4> color, std::optional<float> depth,
                    std::optional<std::uint8_t> stencil);
  // The pipeline state the current GL state gives (the surface's buffers taken into account).
  pipeline::RenderState render_state() const;
  pipeline::Renderer& renderer() noexcept { return renderer_; }

  // GL_RESCALE_NORMAL's factor for the modelview matrix's inverse (1 when off or normalizing).
  float rescale_factor(const glm::mat3& inverse) const;

  // --- state: one struct per attribute group, read and written by the entry points ---
  CurrentGroup current;
  PointGroup point;
  LineGroup line;
  PolygonGroup polygon;
  PolygonStippleGroup polygon_stipple;
  LightingGroup lighting;
  DepthGroup depth;
  StencilGroup stencil;
  ViewportGroup viewport;
  TransformGroup transform;
  ColorBufferGroup color_buffer;
  ScissorGroup scissor;
  AccumGroup accum;
  MultisampleGroup multisample;
  HintGroup hints;
  FogGroup fog;
  ListGroup list;
  PixelStoreModes pack, unpack;
  PixelTransferGroup pixel_transfer;
  ClientArrays arrays;
  BufferObjects buffers;
  AttribStacks attrib_stacks;
  TextureGroup texture;
  geom::Evaluators evaluators;
  GLenum render_mode = GL_RENDER;
  Selection selection;
  Feedback feedback_buffer;
  TextureObjects textures;
  OcclusionQueries queries;
  Imaging imaging;
  GLenum read_buffer = GL_BACK;
  ShaderObjects shader_objects;
  GLuint current_program = 0;  // glUseProgram's
  // The generic attributes' current values (glVertexAttrib*), as four 32-bit components:
  // floats, or integers where glVertexAttribI* set them.
  std::array<std::array<std::uint32_t, 4>, kMaxVertexAttribs> generic_attribs = [] {
    std::array<std::array<std::uint32_t, 4>, kMaxVertexAttribs> a{};
    for (auto& v : a) v = {0, 0, 0, 0x3f800000u};  // (0, 0, 0, 1)
    return a;
  }();
  // Vertex array objects: the names glGenVertexArrays gave (whether bound since, which makes
  // the object), each object's arrays (the bound one's are `arrays`), and the binding.
  std::map<GLuint, bool> vertex_array_names;
  std::map<GLuint, ClientArrays> vertex_array_objects;
  GLuint vertex_array_binding = 0;
  FramebufferObjects framebuffer_objects;
  // Sampler objects (GL 3.3 §3.8.2): each name's sampling state, and the one bound to each unit
  // (0: none).
  std::map<GLuint, std::shared_ptr<TextureParameters>> samplers;
  std::array<GLuint, kMaxTextureUnits> sampler_bindings{};
  // What unit `unit` samples `object` with: its parameters, with the sampling state of the
  // sampler object bound to the unit in place of its own.
  TextureParameters sampling(int unit, const TextureObject& object) const;
  // GL 3.1's primitive restart: the index that ends a primitive in glDrawElements, when on.
  bool primitive_restart = false;
  GLuint primitive_restart_index = 0;
  // GL 2.0's GL_VERTEX_PROGRAM_TWO_SIDE: back faces drawn with a program take its
  // gl_BackColor and gl_BackSecondaryColor.
  bool program_two_side = false;

 private:
  // Draws with `front` shading the vertices of front faces and `back` (null: `front`) those of
  // back faces.
  template <typename VertexShader>
  void draw_with(pipeline::Primitive primitive, const VertexSource& vertices,
                 std::span<const std::uint32_t> indices, const VertexShader& front,
                 const VertexShader* back);
  // The same with the fragment shader of the fragment state (textures, colour sum, fog, alpha
  // test); `derivatives` for texture coordinates, the secondary colour at `secondary_at`.
  template <typename VertexShader, typename FragmentShader>
  void draw_faces(pipeline::Primitive primitive, const VertexSource& vertices,
                  std::span<const std::uint32_t> indices, const VertexShader& front,
                  const VertexShader* back, const FragmentShader& fs, bool derivatives = false,
                  int secondary_at = -1);

  SurfaceConfig config_;
  std::unique_ptr<pipeline::Framebuffer> framebuffer_;
  std::unique_ptr<pipeline::AccumulationBuffer> accum_buffer_;
  std::function<void(Context&)> present_;
  void* display_ = nullptr;
  pipeline::Renderer renderer_;
  ErrorFlag errors_;
  const char* function_ = "";
  int point_size_varying_ = -1;  // during a draw of attenuated points: where each size is
  // During a draw: the framebuffer it writes (draw_framebuffer()).
  pipeline::Framebuffer* target_ = nullptr;
  // The framebuffer object's target drawn into since its images were stored, or null.
  RenderTarget* written_target_ = nullptr;
  std::optional<GLenum> begin_mode_;
  // The index in draw_materials_ of the material a vertex made now takes.
  std::uint16_t draw_material() const noexcept {
    return static_cast<std::uint16_t>(std::min<std::size_t>(draw_materials_.size() - 1, 0xFFFF));
  }
  ImmediateVertices immediate_;
  std::vector<std::array<MaterialState, 2>> draw_materials_;
  bool drawing_immediate_ = false;
  bool window_space_ = false;  // draw_window_points is drawing
  // Clears the draw framebuffer's buffers `values` names, under the scissor and the masks;
  // false where there is none to clear.
  bool clear_with(const pipeline::ClearValues& values);
  // Runs `f` with the front buffer exchanged with attachment 0 (and back again, however f ends).
  void with_front_as_attachment(const std::function<void()>& f);
  MatrixStack modelview_{kMaxModelviewStackDepth};
  MatrixStack projection_{kMaxProjectionStackDepth};
  std::vector<MatrixStack> texture_matrices_;
  MatrixStack color_matrix_{kMaxColorMatrixStackDepth};
  DisplayLists lists_;
};

// The context current on this thread, or null.
Context* current_context() noexcept;
void make_current(Context* context) noexcept;

}  // namespace facet::gl
