/* Shadow mapping: the scene's depths from the light drawn into a depth texture through a
 * framebuffer object (no colour buffer: glDrawBuffer(GL_NONE)), with polygon offset; then the
 * scene from the eye, its GLSL 1.20 program taking each vertex to the light's texture space
 * through texture matrix 1 (bias · light projection · light view · inverse eye view, as the
 * classic fixed-function recipe sets it up) and comparing there with shadow2DProj on a
 * sampler2DShadow (GL_COMPARE_R_TO_TEXTURE, linear: percentage-closer at the edges). A teapot
 * and a sphere over a floor. */
#include <GL/glew.h>
#include <GL/freeglut.h>

#include "init_shader.h"

#define SHADOW 512

static const char* depth_vs = "void main() { gl_Position = ftransform(); }\n";
static const char* depth_fs = "void main() { gl_FragColor = vec4(1.0); }\n";

static const char* scene_vs =
    "#version 120\n"
    "uniform vec3 LightPosition;  // in eye space\n"
    "varying vec4 shadowCoord;\n"
    "varying vec3 normal;\n"
    "varying vec3 toLight;\n"
    "void main() {\n"
    "  vec4 ecPos = gl_ModelViewMatrix * gl_Vertex;\n"
    "  shadowCoord = gl_TextureMatrix[1] * ecPos;\n"
    "  normal = gl_NormalMatrix * gl_Normal;\n"
    "  toLight = LightPosition - ecPos.xyz;\n"
    "  gl_FrontColor = gl_Color;\n"
    "  gl_Position = gl_ProjectionMatrix * ecPos;\n"
    "}\n";
static const char* scene_fs =
    "#version 120\n"
    "uniform sampler2DShadow shadowMap;\n"
    "varying vec4 shadowCoord;\n"
    "varying vec3 normal;\n"
    "varying vec3 toLight;\n"
    "void main() {\n"
    "  float lit = shadow2DProj(shadowMap, shadowCoord).r;\n"
    "  float d = max(dot(normalize(normal), normalize(toLight)), 0.0);\n"
    "  gl_FragColor = vec4(gl_Color.rgb * (0.3 + 0.7 * d * lit), 1.0);\n"
    "}\n";

static GLuint depth_program, scene_program, framebuffer, shadow_texture;
static const GLfloat light_at[3] = {2.5f, 4.0f, 2.0f};

static void draw_scene(void) {
  glColor3f(0.8f, 0.8f, 0.75f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-3.0f, 0.0f, -3.0f);
  glVertex3f(-3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, -3.0f);
  glEnd();
  glPushMatrix();
  glTranslatef(-0.4f, 0.75f, 0.0f);
  glColor3f(0.9f, 0.5f, 0.2f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, 0.5f, 1.2f);
  glColor3f(0.3f, 0.6f, 0.9f);
  glutSolidSphere(0.5, 24, 18);
  glPopMatrix();
}

static void eye_view(void) {
  glLoadIdentity();
  gluLookAt(0.0, 3.5, 6.5, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
}

/* The inverse of a rigid transformation (a rotation then a translation), column-major. */
static void rigid_inverse(const GLfloat m[16], GLfloat out[16]) {
  int r, c;
  for (r = 0; r < 3; ++r)
    for (c = 0; c < 3; ++c) out[4 * c + r] = m[4 * r + c];
  for (r = 0; r < 3; ++r)
    out[12 + r] = -(out[r] * m[12] + out[4 + r] * m[13] + out[8 + r] * m[14]);
  out[3] = out[7] = out[11] = 0.0f;
  out[15] = 1.0f;
}

static void display(void) {
  GLfloat view[16], inverse_view[16], light_eye[4];
  /* The depths from the light. */
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  glViewport(0, 0, SHADOW, SHADOW);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  glUseProgram(depth_program);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 2.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(light_at[0], light_at[1], light_at[2], 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
  draw_scene();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);

  /* Texture matrix 1: eye space to the light's texture space. */
  eye_view();
  glGetFloatv(GL_MODELVIEW_MATRIX, view);
  rigid_inverse(view, inverse_view);
  glActiveTexture(GL_TEXTURE1);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glScalef(0.5f, 0.5f, 0.5f);
  gluPerspective(50.0, 1.0, 2.0, 12.0);
  gluLookAt(light_at[0], light_at[1], light_at[2], 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
  glMultMatrixf(inverse_view);
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);

  /* The scene from the eye. */
  glViewport(0, 0, 400, 400);
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  eye_view();
  glUseProgram(scene_program);
  light_eye[0] = view[0] * light_at[0] + view[4] * light_at[1] + view[8] * light_at[2] + view[12];
  light_eye[1] = view[1] * light_at[0] + view[5] * light_at[1] + view[9] * light_at[2] + view[13];
  light_eye[2] = view[2] * light_at[0] + view[6] * light_at[1] + view[10] * light_at[2] + view[14];
  glUniform3fv(glGetUniformLocation(scene_program, "LightPosition"), 1, light_eye);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glActiveTexture(GL_TEXTURE0);
  draw_scene();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(400, 400);
  glutCreateWindow("shadow mapping");
  init_glew();
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, SHADOW, SHADOW, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, NULL);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffersEXT(1, &framebuffer);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, framebuffer);
  glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_TEXTURE_2D,
                            shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) != GL_FRAMEBUFFER_COMPLETE_EXT) {
    fprintf(stderr, "the framebuffer object is not complete\n");
    return 1;
  }
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  depth_program = InitShader(depth_vs, depth_fs);
  scene_program = InitShader(scene_vs, scene_fs);
  glUniform1i(glGetUniformLocation(scene_program, "shadowMap"), 1);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
