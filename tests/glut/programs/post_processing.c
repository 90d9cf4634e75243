/* A post-processing pass: the scene (GLUT's shapes, lit per vertex by a GLSL 1.10 shader) drawn
 * into a texture through a framebuffer object with a depth renderbuffer (EXT_framebuffer_object,
 * whose names GLEW loads), then the texture drawn over the window by a second program: a Sobel
 * filter of its luminance darkens the edges over a desaturated copy (a cartoon's ink lines).
 * The key 'p' shows the scene without the pass. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <stdlib.h>

#include "init_shader.h"

#define SIZE 400

static const char* scene_vs =
    "void main() {\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  float d = max(dot(n, normalize(vec3(-0.5, 0.6, 1.0))), 0.0);\n"
    "  gl_FrontColor = vec4(gl_Color.rgb * (0.25 + 0.75 * d), 1.0);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* scene_fs = "void main() { gl_FragColor = gl_Color; }\n";

static const char* pass_vs =
    "#version 130\n"
    "in vec2 vPosition;\n"
    "out vec2 uv;\n"
    "void main() {\n"
    "  uv = vPosition * 0.5 + 0.5;\n"
    "  gl_Position = vec4(vPosition, 0.0, 1.0);\n"
    "}\n";
static const char* pass_fs =
    "#version 130\n"
    "uniform sampler2D scene;\n"
    "uniform vec2 texel;  // one texel's size\n"
    "in vec2 uv;\n"
    "out vec4 frag;\n"
    "float luminance(vec2 at) { return dot(texture(scene, at).rgb, vec3(0.299, 0.587, 0.114)); }\n"
    "void main() {\n"
    "  float k[9];\n"
    "  for (int j = 0; j < 3; ++j)\n"
    "    for (int i = 0; i < 3; ++i)\n"
    "      k[3 * j + i] = luminance(uv + texel * vec2(i - 1, j - 1));\n"
    "  float gx = (k[2] + 2.0 * k[5] + k[8]) - (k[0] + 2.0 * k[3] + k[6]);\n"
    "  float gy = (k[6] + 2.0 * k[7] + k[8]) - (k[0] + 2.0 * k[1] + k[2]);\n"
    "  float edge = clamp(length(vec2(gx, gy)) * 2.0, 0.0, 1.0);\n"
    "  vec3 c = texture(scene, uv).rgb;\n"
    "  vec3 soft = mix(vec3(k[4]), c, 0.6);\n"
    "  frag = vec4(soft * (1.0 - edge), 1.0);\n"
    "}\n";

static GLuint scene_program, pass_program, framebuffer, color_texture, vao;
static int post = 1;

static void draw_scene(void) {
  glClearColor(0.95f, 0.95f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(scene_program);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glPushMatrix();
  glTranslatef(-0.8f, 0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glColor3f(0.9f, 0.4f, 0.2f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.2f, -0.9f, 0.0f);
  glRotatef(50.0f, 1.0f, 0.2f, 0.0f);
  glColor3f(0.3f, 0.5f, 0.9f);
  glutSolidTorus(0.3, 0.7, 20, 32);
  glPopMatrix();
  glTranslatef(-1.0f, -1.2f, 0.5f);
  glColor3f(0.4f, 0.8f, 0.3f);
  glutSolidCube(0.9);
  glDisable(GL_DEPTH_TEST);
}

static void display(void) {
  if (!post) {
    draw_scene();
    glutSwapBuffers();
    return;
  }
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  draw_scene();
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glUseProgram(pass_program);
  glBindTexture(GL_TEXTURE_2D, color_texture);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glBindVertexArray(0);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'p') post = !post;
  if (key == 'q') exit(0);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat square[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  GLuint depth, buffer, loc;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(SIZE, SIZE);
  glutCreateWindow("post-processing");
  init_glew();
  /* The scene's texture and depth, attached to a framebuffer object. */
  glGenTextures(1, &color_texture);
  glBindTexture(GL_TEXTURE_2D, color_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenRenderbuffersEXT(1, &depth);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, depth);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, SIZE, SIZE);
  glGenFramebuffersEXT(1, &framebuffer);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D,
                            color_texture, 0);
  glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT,
                               depth);
  if (glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) != GL_FRAMEBUFFER_COMPLETE_EXT) {
    fprintf(stderr, "the framebuffer object is not complete\n");
    return 1;
  }
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);

  scene_program = InitShader(scene_vs, scene_fs);
  pass_program = InitShader(pass_vs, pass_fs);
  glUniform1i(glGetUniformLocation(pass_program, "scene"), 0);
  glUniform2f(glGetUniformLocation(pass_program, "texel"), 1.0f / SIZE, 1.0f / SIZE);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof square, square, GL_STATIC_DRAW);
  loc = (GLuint)glGetAttribLocation(pass_program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
