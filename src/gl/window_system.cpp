// The window-system binding (window_system.hpp): a window's context is a Context with the
// window's configuration, drawing a framebuffer of the window's size, double-buffered where the
// window is (the pipeline's front image beside attachment 0), and presenting to the toolkit.
#include "facet/gl/window_system.hpp"

#include "facet/gl/context.hpp"

struct FacetWindowContext {
  explicit FacetWindowContext(const facet::gl::SurfaceConfig& config) : gl(config) {
    gl.set_presenter([this](facet::gl::Context& c) {
      if (present == nullptr) return;
      const facet::ImageRgba8& shown = c.shown_image();
      const FacetWindowImage image{reinterpret_cast<const std::uint8_t*>(shown.data()),
                                   shown.width(), shown.height(),
                                   static_cast<std::size_t>(shown.width()) * 4};
      present(user, &image);
    });
  }

  facet::gl::Context gl;
  FacetWindowPresent present = nullptr;
  void* user = nullptr;
};

extern "C" {

FacetWindowContext* facet_window_context_create(const FacetWindowConfig* config) {
  if (config == nullptr) return nullptr;
  facet::gl::SurfaceConfig c;
  c.depth_bits = config->depth_bits <= 0 ? 0 : config->depth_bits <= 24 ? 24 : 32;
  c.stencil_bits = config->stencil_bits > 0 ? 8 : 0;
  c.accum_bits = config->accum_bits > 0 ? 16 : 0;
  c.double_buffered = config->double_buffered != 0;
  c.samples = config->samples <= 1 || config->samples > 8 ? 1 : config->samples <= 4 ? 4 : 8;
  try {
    return new FacetWindowContext(c);
  } catch (...) {
    return nullptr;
  }
}

void facet_window_context_destroy(FacetWindowContext* context) {
  delete context;  // (no longer current, where it was: ~Context)
}

int facet_window_make_current(FacetWindowContext* context, int width, int height) {
  if (context == nullptr) {
    facet::gl::make_current(nullptr);
    return 1;
  }
  constexpr int kMaxSize = 16384;
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) return 0;
  try {
    context->gl.bind_surface(width, height, facet::pipeline::ColorFormat::kRgba8);
  } catch (...) {
    return 0;
  }
  facet::gl::make_current(&context->gl);
  return 1;
}

void facet_window_set_present(FacetWindowContext* context, FacetWindowPresent present, void* user) {
  if (context == nullptr) return;
  context->present = present;
  context->user = user;
}

void facet_window_context_set_display(FacetWindowContext* context, void* display) {
  if (context != nullptr) context->gl.set_display(display);
}

void facet_window_swap_buffers(FacetWindowContext* context) {
  if (context != nullptr) context->gl.swap_buffers();
}

}  // extern "C"
