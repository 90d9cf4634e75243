/* Deferred shading in two passes: the geometry pass writes each pixel's surface colour and
 * eye-space normal to two colour attachments of a framebuffer object at once (gl_FragData[0]
 * and [1], glDrawBuffers); the lighting pass draws a square over the window whose fragment
 * shader reads both textures back and lights the pixel from three coloured directional lights.
 * The key 'n' shows the normals instead. */
#include <GL/glew.h>
#include <GL/freeglut.h>
#include <stdlib.h>

#include "init_shader.h"

#define SIZE 400

static const char* geometry_vs =
    "varying vec3 normal;\n"
    "void main() {\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  gl_FrontColor = gl_Color;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* geometry_fs =
    "varying vec3 normal;\n"
    "void main() {\n"
    "  gl_FragData[0] = gl_Color;\n"
    "  gl_FragData[1] = vec4(normalize(normal) * 0.5 + 0.5, 1.0);\n"
    "}\n";
static const char* lighting_vs =
    "void main() {\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;\n"
    "  gl_Position = gl_Vertex;\n"
    "}\n";
static const char* lighting_fs =
    "uniform sampler2D colors;\n"
    "uniform sampler2D normals;\n"
    "uniform bool showNormals;\n"
    "uniform vec3 directions[3];\n"
    "uniform vec3 lights[3];\n"
    "void main() {\n"
    "  vec4 c = texture2D(colors, gl_TexCoord[0].st);\n"
    "  vec3 n = texture2D(normals, gl_TexCoord[0].st).xyz * 2.0 - 1.0;\n"
    "  if (showNormals) { gl_FragColor = vec4(n * 0.5 + 0.5, 1.0); return; }\n"
    "  if (c.a == 0.0) { gl_FragColor = vec4(0.1, 0.1, 0.12, 1.0); return; }\n"
    "  vec3 sum = vec3(0.1);\n"
    "  for (int i = 0; i < 3; ++i)\n"
    "    sum += lights[i] * max(dot(normalize(n), normalize(directions[i])), 0.0);\n"
    "  gl_FragColor = vec4(c.rgb * sum, 1.0);\n"
    "}\n";

static GLuint geometry, lighting, framebuffer, textures[2];
static int show_normals = 0;

static void display(void) {
  static const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0_EXT, GL_COLOR_ATTACHMENT1_EXT};
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  glDrawBuffers(2, buffers);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(geometry);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glPushMatrix();
  glTranslatef(-0.8f, 0.6f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.9f, 0.9f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glTranslatef(1.0f, -1.0f, 0.0f);
  glRotatef(40.0f, 1.0f, 1.0f, 0.0f);
  glColor3f(0.9f, 0.8f, 0.5f);
  glutSolidTorus(0.35, 0.8, 20, 36);
  glDisable(GL_DEPTH_TEST);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glDrawBuffer(GL_BACK);

  glUseProgram(lighting);
  glUniform1i(glGetUniformLocation(lighting, "showNormals"), show_normals);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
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
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'n') show_normals = !show_normals;
  if (key == 'q') exit(0);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat directions[9] = {-1, 1, 1, 1, 0.5f, 1, 0, -1, 0.5f};
  static const GLfloat lights[9] = {0.9f, 0.4f, 0.3f, 0.3f, 0.5f, 0.9f, 0.2f, 0.6f, 0.2f};
  GLuint depth;
  int k;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(SIZE, SIZE);
  glutCreateWindow("deferred shading");
  init_glew();
  glGenTextures(2, textures);
  glGenFramebuffersEXT(1, &framebuffer);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  for (k = 0; k < 2; ++k) {
    glBindTexture(GL_TEXTURE_2D, textures[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT + (GLenum)k,
                              GL_TEXTURE_2D, textures[k], 0);
  }
  glGenRenderbuffersEXT(1, &depth);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, depth);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, SIZE, SIZE);
  glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT,
                               depth);
  if (glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) != GL_FRAMEBUFFER_COMPLETE_EXT) {
    fprintf(stderr, "the framebuffer object is not complete\n");
    return 1;
  }
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  geometry = InitShader(geometry_vs, geometry_fs);
  lighting = InitShader(lighting_vs, lighting_fs);
  glUniform1i(glGetUniformLocation(lighting, "colors"), 0);
  glUniform1i(glGetUniformLocation(lighting, "normals"), 1);
  glUniform3fv(glGetUniformLocation(lighting, "directions"), 3, directions);
  glUniform3fv(glGetUniformLocation(lighting, "lights"), 3, lights);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
