/* Texture mapping (000, "Fragment Shader Applications: texture mapping"): the colour cube's
 * faces, each with texture coordinates from corner to corner of a 64×64 checkerboard image
 * (glTexImage2D on texture unit 0, linearly filtered, repeated); the vertex shader turns the
 * cube by the uniform angles `theta` and passes colour and texture coordinate on, and the
 * fragment shader multiplies the colour by the texel it samples (texture2D on a sampler2D
 * uniform). The idle callback turns the cube a step about the axis the buttons choose; 'q'
 * ends the program. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>

#include "init_shader.h"

#define NUM_VERTICES 36
#define TEXTURE_SIZE 64

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec4 vColor;\n"
    "in vec2 vTexCoord;\n"
    "out vec4 color;\n"
    "out vec2 texCoord;\n"
    "uniform vec3 theta;\n"
    "void main()\n"
    "{\n"
    "  vec3 angles = radians(theta);\n"
    "  vec3 c = cos(angles);\n"
    "  vec3 s = sin(angles);\n"
    "  mat4 rx = mat4(1.0, 0.0, 0.0, 0.0, 0.0, c.x, s.x, 0.0,\n"
    "                 0.0, -s.x, c.x, 0.0, 0.0, 0.0, 0.0, 1.0);\n"
    "  mat4 ry = mat4(c.y, 0.0, -s.y, 0.0, 0.0, 1.0, 0.0, 0.0,\n"
    "                 s.y, 0.0, c.y, 0.0, 0.0, 0.0, 0.0, 1.0);\n"
    "  mat4 rz = mat4(c.z, s.z, 0.0, 0.0, -s.z, c.z, 0.0, 0.0,\n"
    "                 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);\n"
    "  color = vColor;\n"
    "  texCoord = vTexCoord;\n"
    "  gl_Position = rz * ry * rx * vPosition;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "in vec4 color;\n"
    "in vec2 texCoord;\n"
    "uniform sampler2D texture;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color * texture2D(texture, texCoord);\n"
    "}\n";

typedef struct {
  GLfloat x, y, z, w;
} vec4;
typedef struct {
  GLfloat s, t;
} vec2;

static vec4 points[NUM_VERTICES];
static vec4 quad_colors[NUM_VERTICES];
static vec2 tex_coords[NUM_VERTICES];
static int index_ = 0;

static const vec4 vertices[8] = {{-0.5f, -0.5f, 0.5f, 1}, {-0.5f, 0.5f, 0.5f, 1},
                                 {0.5f, 0.5f, 0.5f, 1},   {0.5f, -0.5f, 0.5f, 1},
                                 {-0.5f, -0.5f, -0.5f, 1}, {-0.5f, 0.5f, -0.5f, 1},
                                 {0.5f, 0.5f, -0.5f, 1},  {0.5f, -0.5f, -0.5f, 1}};
static const vec4 vertex_colors[8] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1},
                                      {0, 0, 1, 1}, {1, 0, 1, 1}, {1, 1, 1, 1}, {0, 1, 1, 1}};

/* A face a-b-c-d as two triangles in the colour of corner a, the texture's corners on the
 * face's. */
static void quad(int a, int b, int c, int d) {
  const int corners[6] = {a, b, c, a, c, d};
  const vec2 st[4] = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const int which[6] = {0, 1, 2, 0, 2, 3};
  int k;
  for (k = 0; k < 6; ++k) {
    quad_colors[index_] = vertex_colors[a];
    tex_coords[index_] = st[which[k]];
    points[index_++] = vertices[corners[k]];
  }
}

static void colorcube(void) {
  quad(1, 0, 3, 2);
  quad(2, 3, 7, 6);
  quad(3, 0, 4, 7);
  quad(6, 5, 1, 2);
  quad(4, 5, 6, 7);
  quad(5, 4, 0, 1);
}

enum { Xaxis = 0, Yaxis = 1, Zaxis = 2, NumAxes = 3 };
static int axis = Yaxis;
static GLfloat theta[NumAxes] = {25.0f, 35.0f, 0.0f};
static GLint theta_param;

void init(void) {
  static GLubyte image[TEXTURE_SIZE][TEXTURE_SIZE][3];
  GLuint vao, buffer, texture, program, loc;
  int i, j;
  /* The checkerboard: squares of 8 texels, white and black. */
  for (i = 0; i < TEXTURE_SIZE; i++)
    for (j = 0; j < TEXTURE_SIZE; j++) {
      const GLubyte c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
      image[i][j][0] = image[i][j][1] = image[i][j][2] = c;
    }
  colorcube();
  glGenTextures(1, &texture);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TEXTURE_SIZE, TEXTURE_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE,
               image);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);

  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof points + sizeof quad_colors + sizeof tex_coords, NULL,
               GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof points, points);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof points, sizeof quad_colors, quad_colors);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof points + sizeof quad_colors, sizeof tex_coords,
                  tex_coords);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vColor");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof points));
  loc = (GLuint)glGetAttribLocation(program, "vTexCoord");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0,
                        BUFFER_OFFSET(sizeof points + sizeof quad_colors));
  glUniform1i(glGetUniformLocation(program, "texture"), 0); /* texture unit 0 */
  theta_param = glGetUniformLocation(program, "theta");
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUniform3fv(theta_param, 1, theta);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glutSwapBuffers();
}

void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'q' || key == 'Q' || key == 033) exit(EXIT_SUCCESS);
}

void mouse(int button, int state, int x, int y) {
  (void)x;
  (void)y;
  if (state != GLUT_DOWN) return;
  if (button == GLUT_LEFT_BUTTON) axis = Xaxis;
  if (button == GLUT_MIDDLE_BUTTON) axis = Yaxis;
  if (button == GLUT_RIGHT_BUTTON) axis = Zaxis;
}

void idle(void) {
  theta[axis] += 6.0f;
  if (theta[axis] > 360.0f) theta[axis] -= 360.0f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(512, 512);
  glutCreateWindow("Textured Cube");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMouseFunc(mouse);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
