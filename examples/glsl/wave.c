/* Wave motion in the vertex shader (000, "Wave Motion Vertex Shader"): a flat mesh of 48×48
 * squares in the xz-plane whose heights the vertex shader sets, y + h·sin(time + xs·x) +
 * h·sin(time + zs·z), from the uniforms xs and zs (frequencies), h (height) and time; it
 * shades each vertex by its height, and the mesh is seen from above through a perspective
 * projection (a uniform matrix). The idle callback advances `time` by a step a frame, so every
 * run draws the same frames; 'q' ends the program. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>

#include "init_shader.h"
#include "matrices.h"

#define N 48 /* squares along each side */
#define NUM_VERTICES (6 * N * N)

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "uniform float xs, zs;  // frequencies\n"
    "uniform float h;       // height scale\n"
    "uniform float time;\n"
    "uniform mat4 ModelViewProjection;\n"
    "out vec4 color;\n"
    "void main()\n"
    "{\n"
    "  vec4 t = vPosition;\n"
    "  t.y = vPosition.y + h * sin(time + xs * vPosition.x) + h * sin(time + zs * vPosition.z);\n"
    "  float k = 0.5 + t.y / (4.0 * h);  // 0 at the troughs, 1 at the crests\n"
    "  color = vec4(mix(vec3(0.05, 0.2, 0.5), vec3(0.7, 0.9, 1.0), k), 1.0);\n"
    "  gl_Position = ModelViewProjection * t;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

static GLfloat points[NUM_VERTICES][4];
static GLfloat time_ = 0.0f;
static GLint time_param;

static void vertex_at(int* n, int i, int j) {
  points[*n][0] = -1.0f + 2.0f * (GLfloat)i / N;
  points[*n][1] = 0.0f;
  points[*n][2] = -1.0f + 2.0f * (GLfloat)j / N;
  points[*n][3] = 1.0f;
  ++*n;
}

void init(void) {
  GLuint vao, buffer, program, loc;
  mat4 mvp;
  int i, j, n = 0;
  for (i = 0; i < N; ++i)
    for (j = 0; j < N; ++j) {
      vertex_at(&n, i, j);
      vertex_at(&n, i + 1, j);
      vertex_at(&n, i + 1, j + 1);
      vertex_at(&n, i, j);
      vertex_at(&n, i + 1, j + 1);
      vertex_at(&n, i, j + 1);
    }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof points, points, GL_STATIC_DRAW);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glUniform1f(glGetUniformLocation(program, "xs"), 6.0f);
  glUniform1f(glGetUniformLocation(program, "zs"), 4.0f);
  glUniform1f(glGetUniformLocation(program, "h"), 0.08f);
  /* Seen from above and in front: tilted down 40°, 3.4 units away. */
  mvp = multiply(perspective(50.0f, 1.0f, 0.5f, 10.0f),
                 multiply(translate(0.0f, 0.0f, -3.4f), rotate(0, 40.0f)));
  glUniformMatrix4fv(glGetUniformLocation(program, "ModelViewProjection"), 1, GL_FALSE, mvp.m);
  time_param = glGetUniformLocation(program, "time");
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUniform1f(time_param, time_);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glutSwapBuffers();
}

void idle(void) {
  time_ += 0.3f;
  glutPostRedisplay();
}

void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'q' || key == 'Q' || key == 033) exit(EXIT_SUCCESS);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Wave");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
