/* A particle system in the vertex shader (000, "Particle System"): 2,000 particles leave the
 * origin together, each with a velocity of its own (an attribute), and the vertex shader
 * places each at time t under gravity, p = p0 + v·t + (g / 2m)·t² in y, through the uniform
 * ModelViewProjectionMatrix; they are drawn as 3-pixel points coloured by their velocity. The idle
 * callback advances t by a step a frame, so every run draws the same frames; 'q' ends the
 * program. The velocities come from a fixed linear congruential generator. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>

#include "init_shader.h"
#include "matrices.h"

#define NUM_PARTICLES 2000

static const char* vertex_shader =
    "#version 130\n"
    "in vec3 vPosition;\n"
    "in vec3 vVelocity;\n"
    "uniform mat4 ModelViewProjectionMatrix;\n"
    "uniform float g, m, t;\n"
    "out vec4 color;\n"
    "void main()\n"
    "{\n"
    "  vec3 object_pos;\n"
    "  object_pos.x = vPosition.x + vVelocity.x * t;\n"
    "  object_pos.y = vPosition.y + vVelocity.y * t + g / (2.0 * m) * t * t;\n"
    "  object_pos.z = vPosition.z + vVelocity.z * t;\n"
    "  float speed = length(vVelocity);\n"
    "  color = vec4(0.5 + 0.3 * speed, 0.3 + 0.4 * vVelocity.y, 0.5 + 0.5 * vVelocity.x, 1.0);\n"
    "  gl_Position = ModelViewProjectionMatrix * vec4(object_pos, 1.0);\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

static unsigned int seed = 2024u;
static GLfloat uniform_random(void) { /* in [−1, 1) */
  seed = seed * 1103515245u + 12345u;
  return (GLfloat)((seed >> 8) & 0xFFFFu) / 32768.0f - 1.0f;
}

static GLfloat t = 0.0f;
static GLint t_param;

void init(void) {
  static GLfloat positions[NUM_PARTICLES][3];
  static GLfloat velocities[NUM_PARTICLES][3];
  GLuint vao, buffer, program, loc;
  mat4 mvp;
  int i;
  for (i = 0; i < NUM_PARTICLES; ++i) {
    positions[i][0] = positions[i][1] = positions[i][2] = 0.0f;
    velocities[i][0] = 0.6f * uniform_random();
    velocities[i][1] = 1.0f + 0.5f * uniform_random(); /* upwards */
    velocities[i][2] = 0.6f * uniform_random();
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof positions + sizeof velocities, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof positions, positions);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof positions, sizeof velocities, velocities);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vVelocity");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof positions));
  glUniform1f(glGetUniformLocation(program, "g"), -9.8f);
  glUniform1f(glGetUniformLocation(program, "m"), 4.0f);
  mvp = multiply(perspective(60.0f, 1.0f, 0.5f, 10.0f),
                 multiply(translate(0.0f, -0.6f, -2.5f), rotate(0, 15.0f)));
  glUniformMatrix4fv(glGetUniformLocation(program, "ModelViewProjectionMatrix"), 1, GL_FALSE,
                     mvp.m);
  t_param = glGetUniformLocation(program, "t");
  glPointSize(3.0f);
  glClearColor(0.0, 0.0, 0.1, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glUniform1f(t_param, t);
  glDrawArrays(GL_POINTS, 0, NUM_PARTICLES);
  glutSwapBuffers();
}

void idle(void) {
  t += 0.1f;
  if (t > 1.2f) t = 0.0f; /* the next burst */
  glutPostRedisplay();
}

void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'q' || key == 'Q' || key == 033) exit(EXIT_SUCCESS);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Particles");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
