/* GLUT's state and the rest of its API, printed, to compare with freeglut's: the initial
 * settings, glutInitDisplayString's words, game mode strings, what GLUT has none of (overlays,
 * colour maps, video resizing, spaceballs...), data kept with windows and menus, menu destroy
 * callbacks, the user-data callbacks (glut*Ucall), glutGetProcAddress and GLX's
 * glXGetProcAddressARB (what GLEW loads GL's entry points with), glutReportErrors, the
 * key repeat settings, and glutExit. With the argument "error"
 * or "warning", the program's own message handlers get GLUT's messages instead. */
#include <GL/freeglut.h>
#include <GL/glx.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int shown = 0;

static void handle_error(const char* format, va_list args) {
  printf("error handler: ");
  vprintf(format, args);
  printf("\n");
  fflush(stdout);
}

static void handle_warning(const char* format, va_list args, void* data) {
  printf("warning handler (%s): ", (const char*)data);
  vprintf(format, args);
  printf("\n");
}

static void timer_with(int value, void* data);

static void display_with(void* data) {
  if (++shown == 1) glutTimerFuncUcall(1, timer_with, 3, "user data");
  printf("display with %s\n", (const char*)data);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
}

static void timer_with(int value, void* data) {
  printf("timer %d with %s\n", value, (const char*)data);
  glutLeaveMainLoop();
}

static void menu_callback(int value) { printf("menu %d\n", value); }

static void menu_destroyed(void) { printf("menu %d destroyed\n", glutGetMenu()); }

static void closed(void) { printf("window %d closed\n", glutGetWindow()); }

static void display_string(const char* s) {
  glutInitDisplayString(s);
  printf("display string \"%s\": mode %d\n", s, glutGet(GLUT_INIT_DISPLAY_MODE));
}

static void game_mode(const char* s) {
  glutGameModeString(s);
  printf("game mode \"%s\": %d x %d, %d bits, %d Hz, active %d\n", s,
         glutGameModeGet(GLUT_GAME_MODE_WIDTH), glutGameModeGet(GLUT_GAME_MODE_HEIGHT),
         glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH), glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE),
         glutGameModeGet(GLUT_GAME_MODE_ACTIVE));
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  if (argc == 2 && strcmp(argv[1], "error") == 0) {
    glutInitErrorFunc(handle_error);
    glutSwapBuffers(); /* no window: the handler, then exit 1 */
    printf("not reached\n");
    return 0;
  }
  if (argc == 2 && strcmp(argv[1], "warning") == 0) {
    glutInitWarningFuncUcall(handle_warning, "mine");
    glutInitDisplayString("double bogus");
    glutGameModeString("nonsense");
    return 0;
  }
  printf("initial: mode %d, window %d x %d at %d %d, key repeat %d\n",
         glutGet(GLUT_INIT_DISPLAY_MODE), glutGet(GLUT_INIT_WINDOW_WIDTH),
         glutGet(GLUT_INIT_WINDOW_HEIGHT), glutGet(GLUT_INIT_WINDOW_X),
         glutGet(GLUT_INIT_WINDOW_Y), glutDeviceGet(GLUT_DEVICE_KEY_REPEAT));
  display_string("rgb double depth>=16 stencil~2");
  display_string("d");
  display_string("acc rgba alpha");
  display_string("rgba single samples=4 borderless");
  display_string("=3 index");
  game_mode("640x480:32@60");
  game_mode("800x600");
  game_mode(":16");
  game_mode("@75");
  glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);

  const int window = glutCreateWindow("api");
  glutDisplayFuncUcall(display_with, "data");
  glutCloseFunc(closed);
  printf("window %d: depth bits %d, double %d\n", window, glutGet(GLUT_WINDOW_DEPTH_SIZE),
         glutGet(GLUT_WINDOW_DOUBLEBUFFER));
  printf("layers: overlay possible %d, in use %d\n", glutLayerGet(GLUT_OVERLAY_POSSIBLE),
         glutLayerGet(GLUT_LAYER_IN_USE));
  glutEstablishOverlay();
  glutUseLayer(GLUT_OVERLAY);
  glutShowOverlay();
  glutRemoveOverlay();
  printf("video resize possible %d; colour 5 red %.1f\n",
         glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE), glutGetColor(5, GLUT_RED));
  glutSetColor(5, 1.0f, 0.0f, 0.0f);
  printf("devices: spaceball %d, dials %d, tablet %d, joystick %d\n",
         glutDeviceGet(GLUT_HAS_SPACEBALL), glutDeviceGet(GLUT_HAS_DIAL_AND_BUTTON_BOX),
         glutDeviceGet(GLUT_HAS_TABLET), glutDeviceGet(GLUT_HAS_JOYSTICK));

  static int window_data = 7;
  glutSetWindowData(&window_data);
  printf("window data %d\n", *(int*)glutGetWindowData());
  const int menu = glutCreateMenu(menu_callback);
  glutMenuDestroyFunc(menu_destroyed);
  glutSetMenuData(&window_data);
  glutSetMenuFont(menu, GLUT_BITMAP_HELVETICA_12);
  printf("menu %d data %d\n", menu, *(int*)glutGetMenuData());
  glutDestroyMenu(menu);
  printf("menu after %d\n", glutGetMenu());

  printf("proc: glutSwapBuffers %d, glClear %d\n",
         glutGetProcAddress("glutSwapBuffers") == (GLUTproc)glutSwapBuffers,
         glutGetProcAddress("glClear") != NULL);
  printf("glx proc: glCreateShader %d, glGenFramebuffers %d\n",
         glXGetProcAddressARB((const GLubyte*)"glCreateShader") != NULL,
         glXGetProcAddressARB((const GLubyte*)"glGenFramebuffers") != NULL);

  glEnable(0x1234); /* GL_INVALID_ENUM */
  glPopMatrix();    /* GL_STACK_UNDERFLOW */
  glutReportErrors();
  printf("errors after report: %d\n", (int)glGetError());

  glutSetKeyRepeat(GLUT_KEY_REPEAT_OFF);
  printf("key repeat off %d", glutDeviceGet(GLUT_DEVICE_KEY_REPEAT));
  glutSetKeyRepeat(GLUT_KEY_REPEAT_DEFAULT);
  printf(", default %d\n", glutDeviceGet(GLUT_DEVICE_KEY_REPEAT));
  fflush(stdout);

  /* glutLeaveMainLoop returns here, GLUT deinitialized (the window's close callback called). */
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutMainLoop();
  printf("shown %d, initialized %d\n", shown, glutGet(GLUT_INIT_STATE));

  /* Done (a glutExit after the loop's own deinitialization does nothing). */
  glutExit();
  printf("after glutExit: initialized %d\n", glutGet(GLUT_INIT_STATE));
  return 0;
}
