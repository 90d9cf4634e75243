/* Per-vertex and per-fragment lighting (000, "Vertex vs Fragment Lighting"): a sphere made by
 * subdividing a tetrahedron four times and pushing each new vertex out to the unit sphere,
 * lit by one point light with the modified Phong (Blinn) model — ambient, diffuse and
 * specular products of the light's and the material's colours, as uniforms. By default the
 * vertex shader computes the colour at each vertex and the rasterizer interpolates it; with
 * the argument "fragment" the vertex shader passes the eye-space normal, light and eye
 * vectors on and the fragment shader lights each fragment. 'q' ends the program. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdlib.h>
#include <string.h>

#include "init_shader.h"
#include "matrices.h"

#define NUM_TIMES_TO_SUBDIVIDE 4
#define NUM_TRIANGLES (4 * 256) /* 4 · 4^NUM_TIMES_TO_SUBDIVIDE */
#define NUM_VERTICES (3 * NUM_TRIANGLES)

/* The lighting at each vertex. */
static const char* vertex_lighting_vs =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec3 vNormal;\n"
    "out vec4 color;\n"
    "uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;\n"
    "uniform mat4 ModelView;\n"
    "uniform mat4 Projection;\n"
    "uniform vec4 LightPosition;\n"
    "uniform float Shininess;\n"
    "void main()\n"
    "{\n"
    "  vec3 pos = (ModelView * vPosition).xyz;\n"
    "  vec3 L = normalize(LightPosition.xyz - pos);\n"
    "  vec3 E = normalize(-pos);\n"
    "  vec3 H = normalize(L + E);\n"
    "  vec3 N = normalize((ModelView * vec4(vNormal, 0.0)).xyz);\n"
    "  vec4 ambient = AmbientProduct;\n"
    "  float Kd = max(dot(L, N), 0.0);\n"
    "  vec4 diffuse = Kd * DiffuseProduct;\n"
    "  float Ks = pow(max(dot(N, H), 0.0), Shininess);\n"
    "  vec4 specular = Ks * SpecularProduct;\n"
    "  if (dot(L, N) < 0.0) specular = vec4(0.0, 0.0, 0.0, 1.0);\n"
    "  gl_Position = Projection * ModelView * vPosition;\n"
    "  color = ambient + diffuse + specular;\n"
    "  color.a = 1.0;\n"
    "}\n";
static const char* vertex_lighting_fs =
    "#version 130\n"
    "in vec4 color;\n"
    "void main()\n"
    "{\n"
    "  gl_FragColor = color;\n"
    "}\n";

/* The lighting at each fragment, from the interpolated vectors. */
static const char* fragment_lighting_vs =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "in vec3 vNormal;\n"
    "out vec3 fN;\n"
    "out vec3 fE;\n"
    "out vec3 fL;\n"
    "uniform mat4 ModelView;\n"
    "uniform vec4 LightPosition;\n"
    "uniform mat4 Projection;\n"
    "void main()\n"
    "{\n"
    "  vec3 pos = (ModelView * vPosition).xyz;\n"
    "  fN = (ModelView * vec4(vNormal, 0.0)).xyz;\n"
    "  fE = -pos;\n"
    "  fL = LightPosition.xyz - pos;\n"
    "  gl_Position = Projection * ModelView * vPosition;\n"
    "}\n";
static const char* fragment_lighting_fs =
    "#version 130\n"
    "in vec3 fN;\n"
    "in vec3 fL;\n"
    "in vec3 fE;\n"
    "uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;\n"
    "uniform float Shininess;\n"
    "void main()\n"
    "{\n"
    "  vec3 N = normalize(fN);\n"
    "  vec3 E = normalize(fE);\n"
    "  vec3 L = normalize(fL);\n"
    "  vec3 H = normalize(L + E);\n"
    "  vec4 ambient = AmbientProduct;\n"
    "  float Kd = max(dot(L, N), 0.0);\n"
    "  vec4 diffuse = Kd * DiffuseProduct;\n"
    "  float Ks = pow(max(dot(N, H), 0.0), Shininess);\n"
    "  vec4 specular = Ks * SpecularProduct;\n"
    "  if (dot(L, N) < 0.0) specular = vec4(0.0, 0.0, 0.0, 1.0);\n"
    "  gl_FragColor = ambient + diffuse + specular;\n"
    "  gl_FragColor.a = 1.0;\n"
    "}\n";

typedef struct {
  GLfloat x, y, z, w;
} point4;
typedef struct {
  GLfloat x, y, z;
} vec3;

static point4 points[NUM_VERTICES];
static vec3 normals[NUM_VERTICES];
static int index_ = 0;
static int per_fragment = 0;

static point4 unit(point4 p) {
  const float len = (float)sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  const point4 u = {p.x / len, p.y / len, p.z / len, 1.0f};
  return u;
}

static void triangle(point4 a, point4 b, point4 c) {
  const point4 v[3] = {a, b, c};
  int k;
  for (k = 0; k < 3; ++k) {
    const vec3 n = {v[k].x, v[k].y, v[k].z}; /* a unit sphere's normal is its point */
    normals[index_] = n;
    points[index_++] = v[k];
  }
}

static void divide_triangle(point4 a, point4 b, point4 c, int count) {
  if (count > 0) {
    const point4 ab = {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2, 1};
    const point4 ac = {(a.x + c.x) / 2, (a.y + c.y) / 2, (a.z + c.z) / 2, 1};
    const point4 bc = {(b.x + c.x) / 2, (b.y + c.y) / 2, (b.z + c.z) / 2, 1};
    const point4 v1 = unit(ab), v2 = unit(ac), v3 = unit(bc);
    divide_triangle(a, v1, v2, count - 1);
    divide_triangle(c, v2, v3, count - 1);
    divide_triangle(b, v3, v1, count - 1);
    divide_triangle(v1, v3, v2, count - 1);
  } else {
    triangle(a, b, c);
  }
}

static void tetrahedron(int count) {
  const point4 v[4] = {{0.0f, 0.0f, 1.0f, 1.0f},
                       {0.0f, 0.942809f, -0.333333f, 1.0f},
                       {-0.816497f, -0.471405f, -0.333333f, 1.0f},
                       {0.816497f, -0.471405f, -0.333333f, 1.0f}};
  divide_triangle(v[0], v[1], v[2], count);
  divide_triangle(v[3], v[2], v[1], count);
  divide_triangle(v[0], v[3], v[1], count);
  divide_triangle(v[0], v[2], v[3], count);
}

void init(void) {
  /* The light's and the material's colours, multiplied component by component. */
  const GLfloat light_ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  const GLfloat light_diffuse[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat light_specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat material_ambient[4] = {1.0f, 0.0f, 1.0f, 1.0f};
  const GLfloat material_diffuse[4] = {1.0f, 0.8f, 0.0f, 1.0f};
  const GLfloat material_specular[4] = {1.0f, 0.8f, 0.0f, 1.0f};
  const GLfloat light_position[4] = {1.5f, 2.0f, 2.0f, 1.0f}; /* in eye coordinates */
  GLfloat ambient[4], diffuse[4], specular[4];
  GLuint vao, buffer, program, loc;
  mat4 model_view, projection;
  int k;
  tetrahedron(NUM_TIMES_TO_SUBDIVIDE);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof points + sizeof normals, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof points, points);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof points, sizeof normals, normals);
  program = per_fragment ? InitShader(fragment_lighting_vs, fragment_lighting_fs)
                         : InitShader(vertex_lighting_vs, vertex_lighting_fs);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  loc = (GLuint)glGetAttribLocation(program, "vNormal");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(sizeof points));
  for (k = 0; k < 4; ++k) {
    ambient[k] = light_ambient[k] * material_ambient[k];
    diffuse[k] = light_diffuse[k] * material_diffuse[k];
    specular[k] = light_specular[k] * material_specular[k];
  }
  glUniform4fv(glGetUniformLocation(program, "AmbientProduct"), 1, ambient);
  glUniform4fv(glGetUniformLocation(program, "DiffuseProduct"), 1, diffuse);
  glUniform4fv(glGetUniformLocation(program, "SpecularProduct"), 1, specular);
  glUniform4fv(glGetUniformLocation(program, "LightPosition"), 1, light_position);
  glUniform1f(glGetUniformLocation(program, "Shininess"), 20.0f);
  /* The sphere 3 units in front of the eye, seen through a 45° frustum. */
  model_view = multiply(translate(0.0f, 0.0f, -3.0f), rotate(1, 20.0f));
  projection = perspective(45.0f, 1.0f, 0.5f, 10.0f);
  glUniformMatrix4fv(glGetUniformLocation(program, "ModelView"), 1, GL_FALSE, model_view.m);
  glUniformMatrix4fv(glGetUniformLocation(program, "Projection"), 1, GL_FALSE, projection.m);
  glEnable(GL_DEPTH_TEST);
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, NUM_VERTICES);
  glutSwapBuffers();
}

void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  if (key == 'q' || key == 'Q' || key == 033) exit(EXIT_SUCCESS);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  if (argc > 1 && strcmp(argv[1], "fragment") == 0) per_fragment = 1;
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(512, 512);
  glutCreateWindow(per_fragment ? "Sphere: per-fragment lighting" : "Sphere: per-vertex lighting");
  init_glew();
  init();
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
