// The context's own work: creation, the surface, the error flag, the current context of each
// thread, the matrix stacks and glBegin/glEnd's gathering of vertices.
#include "facet/gl/context.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

#include "enums.hpp"
#include "facet/core/error.hpp"

namespace facet::gl {

namespace {

// The calling thread's current context, which every GL call reads first (through a TLS
// descriptor where the compiler has them: src/gl/CMakeLists.txt).
thread_local Context* t_current = nullptr;

// FACET_THREADS=N: N worker threads (0: draw on the calling thread); unset or malformed: every
// core.
int threads_from_environment() {
  const char* env = std::getenv("FACET_THREADS");
  if (env == nullptr || *env == '\0') return -1;
  int n = -1;
  const char* end = env + std::strlen(env);
  const auto [ptr, ec] = std::from_chars(env, end, n);
  if (ec != std::errc() || ptr != end || n < 0 || n > 256) return -1;
  return n;
}

}  // namespace

Context* current_context() noexcept {
  return t_current;
}

void make_current(Context* context) noexcept {
  t_current = context;
}

Context::Context(const SurfaceConfig& config, int threads)
    : config_(config), renderer_(threads >= 0 ? threads : threads_from_environment()) {
  texture_matrices_.reserve(kMaxTextureUnits);
  for (int i = 0; i < kMaxTextureUnits; ++i) texture_matrices_.emplace_back(kMaxTextureStackDepth);
  color_buffer.draw_buffer = config.double_buffered ? GL_BACK : GL_FRONT;
  read_buffer = color_buffer.draw_buffer;
}

Context::~Context() {
  if (t_current == this) t_current = nullptr;
}

void Context::bind_surface(int width, int height, pipeline::ColorFormat format) {
  const bool first = framebuffer_ == nullptr;
  if (first || framebuffer_->width() != width || framebuffer_->height() != height ||
      framebuffer_->color_format(0) != format) {
    pipeline::FramebufferFormat f;
    f.colors = {format};
    // A 24-bit depth buffer rounds each depth to 24 bits; 32 bits are kept as floats.
    f.depth = config_.depth_bits > 24 ? pipeline::DepthFormat::kD32F : pipeline::DepthFormat::kD24;
    f.double_buffered = config_.double_buffered;
    f.samples = config_.samples;
    framebuffer_ = std::make_unique<pipeline::Framebuffer>(width, height, f);
    // The accumulation buffer's 16 bits per component, kept as Mesa keeps them.
    if (config_.accum_bits > 0)
      accum_buffer_ = std::make_unique<pipeline::AccumulationBuffer>(width, height, 16);
  }
  if (first) {
    viewport.width = width;
    viewport.height = height;
    scissor.width = width;
    scissor.height = height;
  }
}

void Context::present() {
  if (!present_ || !framebuffer_) return;
  if (config_.double_buffered) {
    if (draws_front()) present_(*this);
    return;
  }
  framebuffer_->resolve();
  present_(*this);
}

namespace {

bool names_front(GLenum buffer) {
  return buffer == GL_FRONT || buffer == GL_FRONT_LEFT || buffer == GL_LEFT ||
         buffer == GL_FRONT_AND_BACK;
}
bool names_back(GLenum buffer) {
  return buffer == GL_BACK || buffer == GL_BACK_LEFT || buffer == GL_LEFT ||
         buffer == GL_FRONT_AND_BACK;
}

}  // namespace

bool Context::draws_front() const noexcept {
  return config_.double_buffered && config_.samples == 1 && names_front(color_buffer.draw_buffer);
}

bool Context::draws_back() const noexcept {
  const GLenum b = color_buffer.draw_buffer;
  if (!config_.double_buffered) return b != GL_NONE;
  return names_back(b) || (config_.samples > 1 && names_front(b));
}

bool Context::reads_front() const noexcept {
  return config_.double_buffered && names_front(read_buffer);
}

void Context::each_draw_buffer(const std::function<void()>& draw) {
  if (draws_to_object()) return draw();  // the draw target holds the draw buffers
  const bool back = draws_back(), front = draws_front() && framebuffer_ != nullptr;
  if (!front) return draw();
  if (back) {
    const DepthImage depths = framebuffer_->depth();
    const StencilImage stencils = framebuffer_->stencil();
    draw();
    framebuffer_->depth() = depths;
    framebuffer_->stencil() = stencils;
  }
  with_front_as_attachment(draw);
}

void Context::from_read_buffer(const std::function<void()>& read) {
  if (reads_from_object()) return read();  // the read target holds the read buffer
  if (reads_front() && config_.samples == 1 && framebuffer_ != nullptr)
    return with_front_as_attachment(read);
  read();
}

void Context::with_front_as_attachment(const std::function<void()>& f) {
  framebuffer_->exchange_front();
  try {
    f();
  } catch (...) {
    framebuffer_->exchange_front();
    throw;
  }
  framebuffer_->exchange_front();
}

void Context::swap_buffers() {
  if (!framebuffer_) return;
  if (config_.double_buffered) framebuffer_->swap_buffers();
  if (present_) present_(*this);
}

const ImageRgba8& Context::shown_image() const {
  return config_.double_buffered ? framebuffer_->front() : framebuffer_->color();
}

void Context::error(GLenum code, std::string_view why) {
  errors_.record(code, function_, why);
}

void Context::invalid_enum(std::string_view what, GLenum value) {
  char hex[16];
  const auto [end, ec] = std::to_chars(hex, hex + sizeof hex, value, 16);
  error(GL_INVALID_ENUM,
        str_cat(what, " 0x", std::string_view(hex, end - hex), " is not accepted"));
}

MatrixStack& Context::stack(GLenum mode) {
  switch (mode) {
    case GL_PROJECTION:
      return projection_;
    case GL_TEXTURE:
      return texture_matrices_[static_cast<std::size_t>(texture.active - GL_TEXTURE0)];
    case GL_COLOR:
      return color_matrix_;
    default:
      return modelview_;
  }
}

MatrixStack& Context::matrix_stack() {
  return stack(transform.matrix_mode);
}

void Context::multiply_matrix(const glm::mat4& m) {
  glm::mat4& top = matrix();
  top = top * m;
}

void Context::begin(GLenum mode) {
  if (!primitive(mode)) return invalid_enum("mode", mode);
  begin_mode_ = mode;
  immediate_.clear();
  draw_materials_.assign(1, lighting.materials);
}

void Context::end() {
  const GLenum mode = *begin_mode_;
  begin_mode_.reset();
  // The draw lights the vertices with the materials gathered since glBegin.
  struct Immediate {
    bool& flag;
    ~Immediate() { flag = false; }
  } immediate{drawing_immediate_};
  drawing_immediate_ = true;
  FixedVertex constant = current_vertex();
  constant.material = draw_material();
  draw(*primitive(mode), VertexSource(immediate_, constant));
  immediate_.clear();
}

FixedVertex Context::current_vertex() const {
  FixedVertex v;
  v.color = current.color;
  v.secondary_color = current.secondary_color;
  v.normal = current.normal;
  v.fog_coord = current.fog_coord;
  v.tex_coords = current.tex_coords;
  v.edge_flag = current.edge_flag;
  return v;
}

void Context::vertex(const glm::vec4& position) {
  immediate_.add(position, current, draw_material());
}

void Context::vertex_with(const FixedVertex& attributes, const glm::vec4& position) {
  immediate_.add(attributes, position, current, draw_material());
}

}  // namespace facet::gl
