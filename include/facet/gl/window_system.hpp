// The window-system binding: what GLX or EGL gives a toolkit such as freeglut, for Facet's GLUT —
// a context made for a window's framebuffer configuration, made current on the window's surface
// at the window's size, and the swap that shows the window what was drawn.
//
// C functions, so that libglut.so.3 finds them in libOSMesa.so.8, which exports them beside GL's
// and OSMesa's names (src/dropin/osmesa.map); no system header declares them, and nothing but
// Facet's own libraries should call them.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {

struct FacetWindowConfig {
  int double_buffered;  // 0 or 1
  int depth_bits;       // 0, or a request: up to 24 gets 24 bits, more 32 (as OSMesa)
  int stencil_bits;     // 0, or any request: 8
  int accum_bits;       // 0, or any request: 16 per component
  int samples;          // 0 or 1: one a pixel; else at least this many, 4 or 8 (more than 8: one)
};

// An image a window shows: RGBA8, row 0 at the bottom, `stride` bytes from a row to the next.
// Valid during the call that gives it.
struct FacetWindowImage {
  const std::uint8_t* pixels;
  int width, height;
  std::size_t stride;
};

struct FacetWindowContext;
typedef void (*FacetWindowPresent)(void* user, const FacetWindowImage* image);

// A context for windows of this configuration; null where it cannot be made.
FacetWindowContext* facet_window_context_create(const FacetWindowConfig* config);
void facet_window_context_destroy(FacetWindowContext* context);

// Makes `context` current on the calling thread, drawing a surface of width × height: the first
// time, the viewport and scissor become the whole surface; at another size the buffers are made
// anew (their contents undefined, as a resized window's are). A null context: none current.
// Returns 0, changing nothing, for a size outside 1 to 16,384.
int facet_window_make_current(FacetWindowContext* context, int width, int height);

// Where the context's pictures go: `present` is called with the image to show at each swap, and
// for a single-buffered context also at glFlush and glFinish.
void facet_window_set_present(FacetWindowContext* context, FacetWindowPresent present, void* user);

// The display glXGetCurrentDisplay gives while the context is current (the toolkit's handle,
// which Facet's GLX functions take and do not look into).
void facet_window_context_set_display(FacetWindowContext* context, void* display);

// Shows what was drawn: double-buffered, the back buffer becomes the front (the new back
// buffer's contents are undefined, as GL allows); single-buffered, as glFlush. Either way the
// commands before it complete first.
void facet_window_swap_buffers(FacetWindowContext* context);

}  // extern "C"
