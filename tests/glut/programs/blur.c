/* A separable Gaussian blur in two passes through framebuffer objects (ping-pong): the scene
 * (flat-coloured shapes) into texture A; A blurred horizontally into texture B by a fragment
 * shader with a loop over nine weights (uniform arrays); B blurred vertically onto the window.
 * 'b' doubles the blur's reach. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <stdlib.h>

#include "init_shader.h"

#define SIZE 256

static const char* scene_vs = "void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }\n";
static const char* scene_fs = "void main() { gl_FragColor = gl_Color; }\n";
static const char* blur_vs =
    "void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = gl_Vertex; }\n";
static const char* blur_fs =
    "#version 120\n"
    "uniform sampler2D image;\n"
    "uniform vec2 step;  // one tap's offset\n"
    "uniform float weights[5];\n"
    "void main() {\n"
    "  vec2 uv = gl_TexCoord[0].st;\n"
    "  vec3 sum = texture2D(image, uv).rgb * weights[0];\n"
    "  for (int i = 1; i < 5; ++i) {\n"
    "    sum += texture2D(image, uv + float(i) * step).rgb * weights[i];\n"
    "    sum += texture2D(image, uv - float(i) * step).rgb * weights[i];\n"
    "  }\n"
    "  gl_FragColor = vec4(sum, 1.0);\n"
    "}\n";

static GLuint scene, blur, framebuffers[2], textures[2];
static GLfloat reach = 1.0f;

static void square(void) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-1, -1);
  glTexCoord2f(1, 0);
  glVertex2f(1, -1);
  glTexCoord2f(1, 1);
  glVertex2f(1, 1);
  glTexCoord2f(0, 1);
  glVertex2f(-1, 1);
  glEnd();
}

static void display(void) {
  GLint step_at;
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffers[0]);
  glViewport(0, 0, SIZE, SIZE);
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(scene);
  glColor3f(1.0f, 0.8f, 0.2f);
  glRectf(-0.7f, -0.2f, -0.1f, 0.6f);
  glColor3f(0.2f, 0.9f, 0.5f);
  glBegin(GL_TRIANGLES);
  glVertex2f(0.0f, -0.7f);
  glVertex2f(0.8f, -0.6f);
  glVertex2f(0.4f, 0.7f);
  glEnd();
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(-0.8f, -0.8f, 0.9f, -0.75f);

  glUseProgram(blur);
  step_at = glGetUniformLocation(blur, "step");
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffers[1]);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glUniform2f(step_at, reach / SIZE, 0.0f);
  square();
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glViewport(0, 0, 400, 400);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glUniform2f(step_at, 0.0f, reach / SIZE);
  square();
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'b') reach *= 2.0f;
  if (key == 'q') exit(0);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat weights[5] = {0.2270270f, 0.1945946f, 0.1216216f, 0.0540541f, 0.0162162f};
  int k;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(400, 400);
  glutCreateWindow("blur");
  init_glew();
  glGenTextures(2, textures);
  glGenFramebuffersEXT(2, framebuffers);
  for (k = 0; k < 2; ++k) {
    glBindTexture(GL_TEXTURE_2D, textures[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffers[k]);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D,
                              textures[k], 0);
    if (glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) != GL_FRAMEBUFFER_COMPLETE_EXT) {
      fprintf(stderr, "framebuffer object %d is not complete\n", k);
      return 1;
    }
  }
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  scene = InitShader(scene_vs, scene_fs);
  blur = InitShader(blur_vs, blur_fs);
  glUniform1i(glGetUniformLocation(blur, "image"), 0);
  glUniform1fv(glGetUniformLocation(blur, "weights"), 5, weights);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
