// `facet view [SCENE.json | MODEL.obj | MODEL.ply | teapot]`: the interactive viewer
// (view/viewer.hpp) in a window of Facet's GLUT — on a display through SDL2, or headless with the
// FACET_GLUT_* variables (docs/glut.md), as any GLUT program. Each frame is drawn by Facet's
// renderer and put in the window with glDrawPixels.
#include <GL/freeglut.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "commands/options.hpp"
#include "commands/scene_input.hpp"
#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/scene/scene_file.hpp"
#include "view/viewer.hpp"

namespace facet::cli {
namespace {

// GLUT's callbacks are plain functions: the one viewer they work.
struct Session {
  std::unique_ptr<Viewer> viewer;
  std::ostream* out = nullptr;
  int width = 0, height = 0;
  ImageRgba8 last;  // the last frame drawn, for screenshots
  int button = -1;  // the button dragging (−1: none)
  bool panning = false;
  glm::vec2 from{0, 0};
};
Session* session = nullptr;

void screenshot() {
  Session& s = *session;
  std::string path;
  for (int n = 1;; ++n) {
    path = "facet-view-" + std::to_string(n) + ".png";
    if (!std::filesystem::exists(path)) break;
  }
  write_image(path, s.last);
  *s.out << path << std::endl;
}

void display() {
  Session& s = *session;
  double ms = 0;
  s.last = s.viewer->render(s.width, s.height, ms);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, s.width, 0, s.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRasterPos2i(0, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glDrawPixels(s.last.width(), s.last.height(), GL_RGBA, GL_UNSIGNED_BYTE, s.last.view().data());
  glutSwapBuffers();
  char title[256];
  std::snprintf(title, sizeof title, "facet view — %s — %s — %.1f ms", s.viewer->name().c_str(),
                s.viewer->describe().c_str(), ms);
  glutSetWindowTitle(title);
}

void reshape(int width, int height) {
  session->width = width;
  session->height = height;
  glViewport(0, 0, width, height);
}

void keyboard(unsigned char key, int, int) {
  if (key == 'q' || key == 27) std::exit(0);
  if (session->viewer->key(key, screenshot)) glutPostRedisplay();
}

// The arrows turn the scene by 5° (as a drag across the ball would).
void special(int key, int, int) {
  Session& s = *session;
  const glm::vec2 centre(static_cast<float>(s.width) / 2, static_cast<float>(s.height) / 2);
  const float step = 0.5f * static_cast<float>(std::min(s.width, s.height)) * 0.0872f;
  glm::vec2 to = centre;
  if (key == GLUT_KEY_LEFT) to.x -= step;
  if (key == GLUT_KEY_RIGHT) to.x += step;
  if (key == GLUT_KEY_UP) to.y -= step;
  if (key == GLUT_KEY_DOWN) to.y += step;
  if (to == centre) return;
  s.viewer->drag_rotate(centre, to, s.width, s.height);
  glutPostRedisplay();
}

void mouse(int button, int state, int x, int y) {
  Session& s = *session;
  if (button == 3 || button == 4) {  // the wheel, as buttons
    if (state == GLUT_DOWN) {
      s.viewer->wheel(button == 3 ? 1 : -1);
      glutPostRedisplay();
    }
    return;
  }
  if (state == GLUT_UP) {
    if (button == s.button) s.button = -1;
    return;
  }
  s.button = button;
  s.panning = button == GLUT_MIDDLE_BUTTON ||
              (button == GLUT_LEFT_BUTTON && (glutGetModifiers() & GLUT_ACTIVE_SHIFT) != 0);
  s.from = {static_cast<float>(x), static_cast<float>(y)};
}

void motion(int x, int y) {
  Session& s = *session;
  if (s.button < 0) return;
  const glm::vec2 to(static_cast<float>(x), static_cast<float>(y));
  if (s.panning)
    s.viewer->drag_pan(s.from, to, s.width, s.height);
  else
    s.viewer->drag_rotate(s.from, to, s.width, s.height);
  s.from = to;
  glutPostRedisplay();
}

// The right button's menu: each entry the key that does the same.
void menu(int key) {
  keyboard(static_cast<unsigned char>(key), 0, 0);
}

void make_menus() {
  const int shading = glutCreateMenu(menu);
  glutAddMenuEntry("Scene's own  0", '0');
  glutAddMenuEntry("Unlit  1", '1');
  glutAddMenuEntry("Flat  2", '2');
  glutAddMenuEntry("Gouraud  3", '3');
  glutAddMenuEntry("Phong  4", '4');
  glutCreateMenu(menu);
  glutAddSubMenu("Shading", shading);
  glutAddMenuEntry("Wireframe  w", 'w');
  glutAddMenuEntry("Next visibility method  h", 'h');
  glutAddMenuEntry("Multisampling  m", 'm');
  glutAddMenuEntry("Background  b", 'b');
  glutAddMenuEntry("Reset view  r", 'r');
  glutAddMenuEntry("Screenshot  s", 's');
  glutAddMenuEntry("Quit  q", 'q');
  glutAttachMenu(GLUT_RIGHT_BUTTON);
}

}  // namespace

void add_view_command(CLI::App& app, Context& context) {
  struct Options {
    std::string input;
    std::string size;
    int tessellation = 12;
    std::string shading;
    std::string hsr;
    int msaa = 1;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("view", "View a 3D scene (JSON), a model or the teapot in a window");
  cmd->add_option("input", options->input,
                  "a scene file (.json), a model (.obj, .ply), or teapot (the default)");
  cmd->add_option("--size", options->size, "the window's size WIDTHxHEIGHT (default: the scene's)");
  cmd->add_option("--tessellation", options->tessellation,
                  "divisions per side of each teapot patch, 1 to 64 (default 12)");
  cmd->add_option("--shading", options->shading, "start with unlit, flat, gouraud or phong");
  cmd->add_option("--hsr", options->hsr,
                  "start with a visibility method: zbuffer, painter, depth-sort, bsp, warnock, "
                  "scanline or raycast");
  cmd->add_option("--msaa", options->msaa, "start with 1 (default), 4 or 8 samples per pixel");
  cmd->footer(std::string(Viewer::help()) +
              "\n\nWithout a display, or with FACET_GLUT_HEADLESS=1, it runs headless: "
              "FACET_GLUT_OUTPUT, FACET_GLUT_FRAMES\nand FACET_GLUT_EVENTS (docs/glut.md) give "
              "its frames and input.\n"
              "Example: facet view examples/scenes/cube.json\n"
              "         FACET_GLUT_FRAMES=1 FACET_GLUT_OUTPUT=view.png facet view teapot");
  cmd->callback([options, &context] {
    context.action = [options, &context] {
      std::optional<Size> size;
      if (!options->size.empty()) size = parse_size(options->size, "--size");
      if (options->msaa != 1 && options->msaa != 4 && options->msaa != 8)
        throw_invalid_argument("--msaa", options->msaa, "must be 1, 4 or 8");
      std::optional<scene::Shading> shading;
      if (!options->shading.empty()) {
        shading = scene::parse_shading(options->shading);
        if (!shading)
          throw_invalid_argument("--shading", options->shading,
                                 "must be unlit, flat, gouraud or phong");
      }
      std::optional<hsr::HsrMethod> method;
      if (!options->hsr.empty()) {
        method = hsr::parse_hsr_method(options->hsr);
        if (!method)
          throw_invalid_argument(
              "--hsr", options->hsr,
              "must be zbuffer, painter, depth-sort, bsp, warnock, scanline or raycast");
      }
      scene::Scene s = scene_from_input(options->input, size, options->tessellation);
      const std::string name = options->input.empty() ? "teapot"
                               : options->input == "teapot"
                                   ? "teapot"
                                   : std::filesystem::path(options->input).filename().string();
      static Session the_session;  // (lives to the exit GLUT ends the program with)
      session = &the_session;
      session->out = &context.out;
      session->width = s.width;
      session->height = s.height;
      session->viewer = std::make_unique<Viewer>(std::move(s), name);
      ViewerState& state = session->viewer->state();
      state.shading = shading;
      state.hsr = method;
      state.msaa = options->msaa;

      int argc = 1;
      char program[] = "facet";
      char* argv[] = {program, nullptr};
      glutInit(&argc, argv);
      glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
      glutInitWindowSize(session->width, session->height);
      glutCreateWindow(("facet view — " + name).c_str());
      glutDisplayFunc(display);
      glutReshapeFunc(reshape);
      glutKeyboardFunc(keyboard);
      glutSpecialFunc(special);
      glutMouseFunc(mouse);
      glutMotionFunc(motion);
      make_menus();
      glutMainLoop();
    };
  });
}

}  // namespace facet::cli
