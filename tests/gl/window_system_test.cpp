// The window-system binding (window_system.hpp): what a window is shown and when, double- and
// single-buffered, at the window's size; and how a window's context and an OSMesa one take
// turns on a thread.
#include "facet/gl/window_system.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace {

// Every image a context presents, by its first pixel's red and its size.
struct Shown {
  std::vector<std::array<int, 3>> frames;  // red of pixel (0, 0), width, height
  static void record(void* user, const FacetWindowImage* image) {
    static_cast<Shown*>(user)->frames.push_back({image->pixels[0], image->width, image->height});
  }
};

void clear_to(float red) {
  glClearColor(red, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

TEST(WindowSystem, ADoubleBufferedWindowShowsItsFrontAtEachSwapAlone) {
  const FacetWindowConfig config{1, 24, 8, 0};
  FacetWindowContext* context = facet_window_context_create(&config);
  ASSERT_NE(context, nullptr);
  Shown shown;
  facet_window_set_present(context, &Shown::record, &shown);
  ASSERT_EQ(facet_window_make_current(context, 8, 4), 1);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[2], 8);
  EXPECT_EQ(viewport[3], 4);
  GLboolean doubled = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &doubled);
  EXPECT_EQ(doubled, GL_TRUE);
  clear_to(1);
  glFlush();  // the back buffer: nothing shown
  glFinish();
  EXPECT_TRUE(shown.frames.empty());
  facet_window_swap_buffers(context);
  clear_to(0.2f);  // into the new back buffer: the window still shows red
  facet_window_swap_buffers(context);
  ASSERT_EQ(shown.frames.size(), 2u);
  EXPECT_EQ(shown.frames[0], (std::array<int, 3>{255, 8, 4}));
  EXPECT_EQ(shown.frames[1], (std::array<int, 3>{51, 8, 4}));
  // A resized window: the new size, what the next frame draws.
  ASSERT_EQ(facet_window_make_current(context, 3, 5), 1);
  clear_to(1);
  facet_window_swap_buffers(context);
  ASSERT_EQ(shown.frames.size(), 3u);
  EXPECT_EQ(shown.frames[2], (std::array<int, 3>{255, 3, 5}));
  EXPECT_EQ(facet_window_make_current(context, 0, 5), 0);
  facet_window_context_destroy(context);
}

TEST(WindowSystem, ASingleBufferedWindowShowsItsBufferAtFlushAndSwap) {
  const FacetWindowConfig config{0, 0, 0, 0};
  FacetWindowContext* context = facet_window_context_create(&config);
  ASSERT_NE(context, nullptr);
  Shown shown;
  facet_window_set_present(context, &Shown::record, &shown);
  ASSERT_EQ(facet_window_make_current(context, 2, 2), 1);
  GLint depth_bits = -1;
  glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  EXPECT_EQ(depth_bits, 0);
  clear_to(1);
  glFlush();
  clear_to(0.2f);
  facet_window_swap_buffers(context);
  ASSERT_EQ(shown.frames.size(), 2u);
  EXPECT_EQ(shown.frames[0][0], 255);
  EXPECT_EQ(shown.frames[1][0], 51);
  facet_window_context_destroy(context);
}

TEST(WindowSystem, AWindowsContextDisplacesAnOsMesaOneOnTheThread) {
  OSMesaContext offscreen = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  std::vector<std::uint8_t> buffer(4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(offscreen, buffer.data(), GL_UNSIGNED_BYTE, 2, 2));
  EXPECT_EQ(OSMesaGetCurrentContext(), offscreen);
  const FacetWindowConfig config{1, 0, 0, 0};
  FacetWindowContext* window = facet_window_context_create(&config);
  ASSERT_EQ(facet_window_make_current(window, 2, 2), 1);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  OSMesaDestroyContext(offscreen);  // not current: the window's context stays so
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  facet_window_make_current(nullptr, 0, 0);
  facet_window_context_destroy(window);
}

}  // namespace
