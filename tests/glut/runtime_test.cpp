// GLUT's runtime in this process: the order of callbacks in a pass of the main loop, the
// frames a window presents, timers on the back end's clock, input events and their callbacks,
// and the headless back end's options, file names, files and clock. (The texts' programs run
// through the drop-in library in glut_programs_test.cpp.)
#include <GL/freeglut.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "facet/core/image_file.hpp"
#include "facet/glut/event_script.hpp"
#include "facet/glut/headless_backend.hpp"
#include "facet/glut/runtime.hpp"
#include "support/paths.hpp"

namespace facet::glut {
namespace {

// A back end whose windows record what they are shown, with input the test queues and a clock
// it sets.
struct RecordingBackend final : Backend {
  struct Frame {
    int window, width, height;
    Rgba8 first;  // pixel (0, 0), bottom left
  };
  std::vector<Frame> frames;
  std::vector<Event> queued;
  double clock = 0;
  bool on_display = false;  // windows on a display (menus drawn, input routed to sub-windows)

  void open_window(int, const std::string&, int, int, int, int) override {}
  void close_window(int) override {}
  void set_title(int, const std::string&) override {}
  bool shows_menus() const override { return on_display; }
  // The last picture shown again with a menu over it (RGBA, rows from the bottom).
  std::vector<std::uint8_t> refreshed;
  int refreshed_width = 0, refreshed_height = 0;
  void refresh(int, const FacetWindowImage& image) override {
    refreshed.assign(image.pixels, image.pixels + image.stride * image.height);
    refreshed_width = image.width;
    refreshed_height = image.height;
  }
  void warp_pointer(int id, int x, int y) override {
    Event e;
    e.kind = Event::Kind::kMotion;
    e.window = id;
    e.x = x;
    e.y = y;
    queued.push_back(e);
  }
  void resize_window(int id, int width, int height) override {
    Event e;
    e.kind = Event::Kind::kReshape;
    e.window = id;
    e.width = width;
    e.height = height;
    queued.push_back(e);
  }
  void show(int id, const FacetWindowImage& image) override {
    const auto* p = image.pixels;
    frames.push_back({id, image.width, image.height, {p[0], p[1], p[2], p[3]}});
  }
  bool poll(std::vector<Event>& out, double) override {
    out.insert(out.end(), queued.begin(), queued.end());
    queued.clear();
    return true;
  }
  double now_ms() override { return clock; }
  bool finished() const override { return false; }
  int screen_width() const override { return 640; }
  int screen_height() const override { return 480; }
  void* display() const override { return nullptr; }
};

// The runtime of this process, given a recording back end once for all the tests.
RecordingBackend& backend() {
  static RecordingBackend* b = [] {
    auto owned = std::make_unique<RecordingBackend>();
    RecordingBackend* raw = owned.get();
    runtime().init_with(std::move(owned), "runtime_test");
    return raw;
  }();
  return *b;
}

std::vector<std::string> calls;
void display_red() {
  calls.push_back("display");
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}
void reshape(int w, int h) {
  calls.push_back("reshape " + std::to_string(w) + "x" + std::to_string(h));
  glViewport(0, 0, w, h);
}
void timer(int value) {
  calls.push_back("timer " + std::to_string(value));
}
void keyboard(unsigned char key, int x, int y) {
  calls.push_back(std::string("key ") + static_cast<char>(key) + " " + std::to_string(x) + "," +
                  std::to_string(y) + " modifiers " + std::to_string(glutGetModifiers()));
}
void mouse(int button, int state, int x, int y) {
  calls.push_back("mouse " + std::to_string(button) + (state == GLUT_DOWN ? " down " : " up ") +
                  std::to_string(x) + "," + std::to_string(y));
}
void motion(int x, int y) {
  calls.push_back("motion " + std::to_string(x) + "," + std::to_string(y));
}
void passive(int x, int y) {
  calls.push_back("passive " + std::to_string(x) + "," + std::to_string(y));
}

// A double-buffered window of w × h with the callbacks above, current; the calls so far cleared.
int make_window(int w, int h) {
  backend();
  calls.clear();
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(w, h);
  const int id = glutCreateWindow("test");
  glutDisplayFunc(display_red);
  glutReshapeFunc(reshape);
  return id;
}

TEST(GlutRuntime, AWindowIsReshapedThenDisplayedAndShowsWhatItSwapped) {
  const int id = make_window(32, 16);
  const std::size_t before = backend().frames.size();
  glutMainLoopEvent();
  ASSERT_EQ(calls, (std::vector<std::string>{"reshape 32x16", "display"}));
  ASSERT_EQ(backend().frames.size(), before + 1);
  const RecordingBackend::Frame& f = backend().frames.back();
  EXPECT_EQ(f.window, id);
  EXPECT_EQ(f.width, 32);
  EXPECT_EQ(f.height, 16);
  EXPECT_EQ(f.first, (Rgba8{255, 0, 0, 255}));
  // Nothing asked: nothing drawn; a redisplay asked: drawn once in the next pass.
  glutMainLoopEvent();
  EXPECT_EQ(calls.size(), 2u);
  glutPostRedisplay();
  glutPostRedisplay();
  glutMainLoopEvent();
  EXPECT_EQ(calls.size(), 3u);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 32);
  EXPECT_EQ(glutGet(GLUT_WINDOW_DOUBLEBUFFER), 1);
  EXPECT_EQ(glutGet(GLUT_WINDOW_DEPTH_SIZE), 0);
  EXPECT_EQ(glutGet(GLUT_SCREEN_WIDTH), 640);
  glutDestroyWindow(id);
  EXPECT_EQ(glutGetWindow(), 0);
}

TEST(GlutRuntime, AReshapedWindowReportsItsSizeAndDrawsAtIt) {
  const int id = make_window(8, 8);
  glutMainLoopEvent();
  glutReshapeWindow(20, 10);
  glutMainLoopEvent();
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(calls[2], "reshape 20x10");
  EXPECT_EQ(calls[3], "display");
  EXPECT_EQ(backend().frames.back().width, 20);
  EXPECT_EQ(backend().frames.back().height, 10);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[2], 20);
  glutDestroyWindow(id);
}

TEST(GlutRuntime, TimersFireOnTheBackEndsClockInOrder) {
  const int id = make_window(4, 4);
  glutMainLoopEvent();
  calls.clear();
  backend().clock = 1000;
  glutTimerFunc(50, timer, 2);
  glutTimerFunc(20, timer, 1);
  glutTimerFunc(50, timer, 3);
  glutMainLoopEvent();
  EXPECT_TRUE(calls.empty());
  backend().clock = 1030;
  glutMainLoopEvent();
  EXPECT_EQ(calls, (std::vector<std::string>{"timer 1"}));
  backend().clock = 1050;
  glutMainLoopEvent();
  EXPECT_EQ(calls, (std::vector<std::string>{"timer 1", "timer 2", "timer 3"}));
  EXPECT_EQ(glutGet(GLUT_ELAPSED_TIME), 1050);
  glutDestroyWindow(id);
}

TEST(GlutRuntime, InputReachesTheEventsWindowsCallbacks) {
  const int id = make_window(4, 4);
  glutKeyboardFunc(keyboard);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutPassiveMotionFunc(passive);
  glutMainLoopEvent();
  calls.clear();
  Event key;
  key.kind = Event::Kind::kKeyDown;
  key.window = id;
  key.key = 'q';
  key.x = 1;
  key.y = 2;
  key.modifiers = GLUT_ACTIVE_SHIFT;
  Event press = key;
  press.kind = Event::Kind::kButtonDown;
  press.button = GLUT_RIGHT_BUTTON;
  Event drag = key;
  drag.kind = Event::Kind::kMotion;
  drag.buttons = 1 << GLUT_RIGHT_BUTTON;
  Event hover = drag;
  hover.buttons = 0;
  Event wheel = key;
  wheel.kind = Event::Kind::kWheel;
  wheel.value = -1;
  backend().queued = {key, press, drag, hover, wheel};
  glutMainLoopEvent();
  EXPECT_EQ(calls,
            (std::vector<std::string>{"key q 1,2 modifiers 1", "mouse 2 down 1,2", "motion 1,2",
                                      "passive 1,2", "mouse 4 down 1,2", "mouse 4 up 1,2"}));
  glutDestroyWindow(id);
}

void mouse_in(int button, int state, int x, int y) {
  calls.push_back("window " + std::to_string(glutGetWindow()) + " mouse " + std::to_string(button) +
                  (state == GLUT_DOWN ? " down " : " up ") + std::to_string(x) + "," +
                  std::to_string(y));
}
void motion_in(int x, int y) {
  calls.push_back("window " + std::to_string(glutGetWindow()) + " motion " + std::to_string(x) +
                  "," + std::to_string(y));
}
void key_in(unsigned char key, int x, int y) {
  calls.push_back("window " + std::to_string(glutGetWindow()) + " key " + static_cast<char>(key) +
                  " " + std::to_string(x) + "," + std::to_string(y));
}

// On a display, input comes to the top-level window: it goes to the sub-window under the
// pointer, in the sub-window's coordinates, and while a button is held to the window it was
// pressed in; headless, every event goes to the window it names.
TEST(GlutRuntime, OnADisplayInputGoesToTheSubWindowUnderThePointer) {
  const int top = make_window(100, 80);
  glutMouseFunc(mouse_in);
  glutMotionFunc(motion_in);
  glutKeyboardFunc(key_in);
  const int sub = glutCreateSubWindow(top, 20, 10, 30, 30);
  glutDisplayFunc(display_red);
  glutMouseFunc(mouse_in);
  glutMotionFunc(motion_in);
  glutKeyboardFunc(key_in);
  glutMainLoopEvent();
  calls.clear();
  const auto event = [&](Event::Kind kind, int window, int x, int y) {
    Event e;
    e.kind = kind;
    e.window = window;
    e.button = GLUT_LEFT_BUTTON;
    e.buttons = kind == Event::Kind::kMotion ? 1 << GLUT_LEFT_BUTTON : 0;
    e.key = 'k';
    e.x = x;
    e.y = y;
    return e;
  };
  using K = Event::Kind;
  backend().on_display = true;
  backend().queued = {event(K::kButtonDown, top, 25, 15), event(K::kMotion, top, 90, 70),
                      event(K::kButtonUp, top, 90, 70),   event(K::kButtonDown, top, 90, 70),
                      event(K::kButtonUp, top, 90, 70),   event(K::kKeyDown, top, 22, 12),
                      event(K::kButtonDown, sub, 1, 1)};
  glutMainLoopEvent();
  const std::string t = "window " + std::to_string(top), s = "window " + std::to_string(sub);
  EXPECT_EQ(calls, (std::vector<std::string>{s + " mouse 0 down 5,5", s + " motion 70,60",
                                             s + " mouse 0 up 70,60", t + " mouse 0 down 90,70",
                                             t + " mouse 0 up 90,70", s + " key k 2,2",
                                             s + " mouse 0 down 1,1"}));
  calls.clear();
  // A menu opened in the sub-window is drawn at the press, in the top-level window's picture.
  glutSetWindow(sub);
  glutCreateMenu([](int) {});
  glutAddMenuEntry("entry", 1);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  Event menu_press = event(K::kButtonDown, top, 25, 15);
  menu_press.button = GLUT_RIGHT_BUTTON;
  backend().queued = {menu_press};
  glutMainLoopEvent();
  ASSERT_EQ(backend().refreshed_width, 100);
  const auto grey_at = [](int x, int y_from_top) {
    const std::size_t at =
        (static_cast<std::size_t>(80 - 1 - y_from_top) * 100 + static_cast<std::size_t>(x)) * 4;
    return backend().refreshed[at] == 217 && backend().refreshed[at + 1] == 217;
  };
  EXPECT_TRUE(grey_at(27, 17));  // (the panel's inside, just below and right of the press)
  EXPECT_FALSE(grey_at(7, 7));
  Event menu_release = menu_press;
  menu_release.kind = K::kButtonUp;
  menu_release.x = menu_release.y = 0;
  backend().queued = {menu_release};
  glutMainLoopEvent();
  calls.clear();
  backend().on_display = false;
  backend().queued = {event(K::kButtonDown, top, 25, 15)};
  glutMainLoopEvent();
  EXPECT_EQ(calls, (std::vector<std::string>{t + " mouse 0 down 25,15"}));
  glutDestroyWindow(top);
}

TEST(GlutRuntime, FullScreenTakesTheScreenAndGivesItBack) {
  const int id = make_window(30, 20);
  glutMainLoopEvent();
  glutFullScreen();
  glutMainLoopEvent();
  EXPECT_EQ(calls.back(), "display");
  EXPECT_EQ(calls[calls.size() - 2], "reshape 640x480");  // the recording back end's screen
  EXPECT_EQ(glutGet(GLUT_FULL_SCREEN), 1);
  glutFullScreenToggle();
  glutMainLoopEvent();
  EXPECT_EQ(calls[calls.size() - 2], "reshape 30x20");
  EXPECT_EQ(glutGet(GLUT_FULL_SCREEN), 0);
  glutSetCursor(GLUT_CURSOR_CROSSHAIR);
  EXPECT_EQ(glutGet(GLUT_WINDOW_CURSOR), GLUT_CURSOR_CROSSHAIR);
  glutDestroyWindow(id);
}

TEST(GlutRuntime, DevicesLayersExtensionsAndKeyRepeatAreReported) {
  const int id = make_window(4, 4);
  EXPECT_EQ(glutDeviceGet(GLUT_HAS_KEYBOARD), 1);
  EXPECT_EQ(glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS), 3);
  EXPECT_EQ(glutDeviceGet(GLUT_HAS_JOYSTICK), 0);
  EXPECT_EQ(glutDeviceGet(GLUT_DEVICE_IGNORE_KEY_REPEAT), 0);
  glutIgnoreKeyRepeat(1);
  EXPECT_EQ(glutDeviceGet(GLUT_DEVICE_IGNORE_KEY_REPEAT), 1);
  glutSetKeyRepeat(GLUT_KEY_REPEAT_OFF);
  EXPECT_EQ(glutDeviceGet(GLUT_DEVICE_KEY_REPEAT), GLUT_KEY_REPEAT_OFF);
  glutSetKeyRepeat(GLUT_KEY_REPEAT_DEFAULT);
  EXPECT_EQ(glutLayerGet(GLUT_OVERLAY_POSSIBLE), 0);
  EXPECT_EQ(glutLayerGet(GLUT_LAYER_IN_USE), GLUT_NORMAL);
  // Whole names of GL_EXTENSIONS only.
  EXPECT_EQ(glutExtensionSupported("GL_ARB_imaging"), 1);
  EXPECT_EQ(glutExtensionSupported("GL_ARB_imag"), 0);
  EXPECT_EQ(glutExtensionSupported("GL_ARB_imaging GL_EXT_abgr"), 0);
  EXPECT_EQ(glutExtensionSupported(""), 0);
  glutInitContextVersion(1, 5);
  EXPECT_EQ(glutGet(GLUT_INIT_MINOR_VERSION), 5);
  glutInitContextVersion(1, 0);
  glutDestroyWindow(id);
}

int chosen_value = 0, chosen_menu = 0;
void on_menu(int value) {
  chosen_value = value;
  chosen_menu = glutGetMenu();
  calls.push_back("menu " + std::to_string(value));
}
void on_status(int status, int x, int y) {
  calls.push_back(std::string(status == GLUT_MENU_IN_USE ? "in use " : "not in use ") +
                  std::to_string(x) + "," + std::to_string(y));
}

TEST(GlutRuntime, AMenuChoiceReachesTheMenuThatHoldsTheEntry) {
  const int id = make_window(4, 4);
  glutMouseFunc(mouse);
  const int colours = glutCreateMenu(on_menu);
  glutAddMenuEntry("red", 1);
  glutAddMenuEntry("green", 2);
  const int top = glutCreateMenu(on_menu);
  glutAddSubMenu("colours", colours);
  glutAddMenuEntry("quit", 9);
  EXPECT_EQ(glutGet(GLUT_MENU_NUM_ITEMS), 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  glutMenuStatusFunc(on_status);
  glutMainLoopEvent();
  calls.clear();
  Event press;
  press.kind = Event::Kind::kButtonDown;
  press.window = id;
  press.button = GLUT_RIGHT_BUTTON;
  press.x = 3;
  press.y = 1;
  Event choice = press;
  choice.kind = Event::Kind::kMenuChoice;
  choice.value = 2;
  Event left = press;
  left.button = GLUT_LEFT_BUTTON;
  backend().queued = {press, choice, left};
  glutMainLoopEvent();
  // The attached button opens the menu, not the mouse callback; the choice is the sub-menu's.
  EXPECT_EQ(calls, (std::vector<std::string>{"in use 3,1", "menu 2", "not in use 3,1",
                                             "mouse 0 down 3,1"}));
  EXPECT_EQ(chosen_value, 2);
  EXPECT_EQ(chosen_menu, colours);
  // Items changed and removed, by number from 1.
  glutSetMenu(top);
  glutChangeToMenuEntry(2, "exit", 8);
  glutRemoveMenuItem(1);
  EXPECT_EQ(glutGet(GLUT_MENU_NUM_ITEMS), 1);
  calls.clear();
  choice.value = 8;
  backend().queued = {choice};
  glutMainLoopEvent();
  EXPECT_EQ(chosen_menu, top);
  glutMenuStatusFunc(nullptr);
  glutDestroyMenu(top);
  glutDestroyMenu(colours);
  EXPECT_EQ(glutGetMenu(), 0);
  glutDestroyWindow(id);
}

TEST(GlutHeadless, OptionsComeFromTheEnvironmentAndBadOnesAreNamed) {
  setenv("FACET_GLUT_FRAMES", "3", 1);
  setenv("FACET_GLUT_FPS", "25", 1);
  setenv("FACET_GLUT_OUTPUT", "f%d.png", 1);
  std::string error;
  const auto o = run_options_from_environment(error);
  ASSERT_TRUE(o.has_value()) << error;
  EXPECT_EQ(o->frames, 3);
  EXPECT_EQ(o->fps, 25);
  EXPECT_EQ(frame_file_name(o->output, 12), "f12.png");
  EXPECT_EQ(frame_file_name("last.png", 12), "last.png");
  setenv("FACET_GLUT_FRAMES", "two", 1);
  EXPECT_FALSE(run_options_from_environment(error).has_value());
  EXPECT_NE(error.find("FACET_GLUT_FRAMES=two"), std::string::npos) << error;
  setenv("FACET_GLUT_FRAMES", "2", 1);
  setenv("FACET_GLUT_FPS", "0", 1);
  EXPECT_FALSE(run_options_from_environment(error).has_value());
  EXPECT_NE(error.find("FACET_GLUT_FPS=0"), std::string::npos) << error;
  unsetenv("FACET_GLUT_FRAMES");
  unsetenv("FACET_GLUT_FPS");
  unsetenv("FACET_GLUT_OUTPUT");
}

TEST(GlutHeadless, FramesAreWrittenNumberedAndAdvanceTheClock) {
  const std::filesystem::path dir = std::filesystem::path(testing::test_output_dir()) / "glut";
  std::filesystem::create_directories(dir);
  RunOptions o;
  o.output = (dir / "frame%d.png").string();
  o.frames = 2;
  o.fps = 50;
  HeadlessBackend b(o);
  const std::vector<std::uint8_t> pixels = {255, 0, 0, 0, 0, 255, 0, 128};  // 1 × 2, bottom up
  const FacetWindowImage image{pixels.data(), 1, 2, 4};
  b.show(1, image);
  EXPECT_EQ(b.now_ms(), 20);
  EXPECT_FALSE(b.finished());
  b.show(1, image);
  EXPECT_TRUE(b.finished());
  const AnyImage written = read_image((dir / "frame2.png").string());
  const auto& rgb = std::get<ImageRgb8>(written);  // opaque, as a window shows it
  EXPECT_EQ(rgb(0, 0), (Rgb8{255, 0, 0}));         // row 0 is the bottom, as it was shown
  EXPECT_EQ(rgb(0, 1), (Rgb8{0, 255, 0}));
  std::vector<Event> events;
  EXPECT_TRUE(b.poll(events, 5));  // a finite wait passes on the virtual clock
  EXPECT_EQ(b.now_ms(), 45);
  EXPECT_FALSE(b.poll(events, std::numeric_limits<double>::infinity()));
}

TEST(GlutEventScript, WordsBecomeEventsAtThePointersPlace) {
  const auto parsed = parse_event_script(
      "key a, click right 10 20; wait 2\nspecial shift+f1 "
      "press left 3 4 move 5 6 key ctrl+c window 2 reshape 40 30");
  ASSERT_TRUE(std::holds_alternative<std::vector<ScriptStep>>(parsed))
      << std::get<std::string>(parsed);
  const auto& steps = std::get<std::vector<ScriptStep>>(parsed);
  using K = Event::Kind;
  ASSERT_EQ(steps.size(), 12u);
  EXPECT_EQ(steps[0].event.kind, K::kKeyDown);
  EXPECT_EQ(steps[0].event.key, 'a');
  EXPECT_EQ(steps[1].event.kind, K::kKeyUp);
  EXPECT_EQ(steps[2].event.kind, K::kButtonDown);
  EXPECT_EQ(steps[2].event.button, GLUT_RIGHT_BUTTON);
  EXPECT_EQ(steps[3].event.kind, K::kButtonUp);
  EXPECT_EQ(steps[3].event.y, 20);
  EXPECT_TRUE(steps[4].wait);
  EXPECT_EQ(steps[4].frames, 2);
  EXPECT_EQ(steps[5].event.kind, K::kSpecialDown);
  EXPECT_EQ(steps[5].event.key, GLUT_KEY_F1);
  EXPECT_EQ(steps[5].event.modifiers, GLUT_ACTIVE_SHIFT);
  EXPECT_EQ(steps[5].event.x, 10);  // where the pointer was last
  EXPECT_EQ(steps[8].event.kind, K::kMotion);
  EXPECT_EQ(steps[8].event.buttons, 1 << GLUT_LEFT_BUTTON);  // a drag: left is held
  EXPECT_EQ(steps[9].event.key, 3);                          // ctrl+c
  EXPECT_EQ(steps[9].event.x, 5);
  EXPECT_EQ(steps[11].event.kind, K::kReshape);
  EXPECT_EQ(steps[11].event.window, 2);
  EXPECT_EQ(steps[11].event.width, 40);
  EXPECT_EQ(steps[0].event.window, 1);
  const auto menu = parse_event_script("menu -3");
  ASSERT_TRUE(std::holds_alternative<std::vector<ScriptStep>>(menu));
  EXPECT_EQ(std::get<std::vector<ScriptStep>>(menu)[0].event.kind, K::kMenuChoice);
  EXPECT_EQ(std::get<std::vector<ScriptStep>>(menu)[0].event.value, -3);
}

TEST(GlutEventScript, AWrongWordIsNamed) {
  const auto error = [](std::string_view text) {
    const auto parsed = parse_event_script(text);
    return std::holds_alternative<std::string>(parsed) ? std::get<std::string>(parsed) : "";
  };
  EXPECT_TRUE(error("key a jump 3").starts_with("word 3 \"jump\" is not an event ("));
  EXPECT_EQ(error("click left 10"), "\"click\" at the end needs a y coordinate");
  EXPECT_TRUE(error("key xx").starts_with("word 2 \"xx\" is not a key ("));
  EXPECT_TRUE(error("wait -1").starts_with("word 2 \"-1\" is not a number of frames ("));
  EXPECT_TRUE(error("press thumb 1 2").starts_with("word 2 \"thumb\" is not a mouse button"));
  EXPECT_EQ(error(""), "");
}

TEST(GlutEventScript, TheHeadlessBackEndPlaysItAfterTheFirstFrame) {
  RunOptions o;
  o.fps = 10;  // 100 ms a frame
  o.events = std::get<std::vector<ScriptStep>>(parse_event_script("key a wait 3 key b"));
  HeadlessBackend b(o);
  std::vector<Event> events;
  EXPECT_TRUE(b.poll(events, 0));
  EXPECT_TRUE(events.empty());  // no frame yet
  const std::vector<std::uint8_t> pixel = {0, 0, 0, 255};
  b.show(1, FacetWindowImage{pixel.data(), 1, 1, 4});
  b.poll(events, 0);
  ASSERT_EQ(events.size(), 2u);  // a's press and release, then the wait
  EXPECT_EQ(events[0].key, 'a');
  events.clear();
  b.show(1, FacetWindowImage{pixel.data(), 1, 1, 4});  // one frame of the three
  b.poll(events, 0);
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(b.poll(events, std::numeric_limits<double>::infinity()));  // idle: time jumps
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].key, 'b');
  EXPECT_EQ(b.now_ms(), 400);
  events.clear();
  EXPECT_FALSE(b.poll(events, std::numeric_limits<double>::infinity()));  // nothing more
}

}  // namespace
}  // namespace facet::glut
