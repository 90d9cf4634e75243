/* Lighting in GLSL, the way courses write it, on GLU spheres: Blinn–Phong per fragment from the
 * fixed-function lights and material (gl_LightSource[], gl_FrontMaterial, gl_NormalMatrix);
 * toon shading by an if/else ladder; an array of user light structs looped over with continue
 * and attenuation; and, on a quad strip of the program's own, bands from smoothstep and sin with
 * a flat integer varying (GLSL 1.30). (Not on a GLU sphere: Facet's GLU computes its vertices in
 * double, Mesa's in float, and a vertex on a band's boundary, x = 0 on a meridian, would fall
 * on either side.) */
#include <math.h>

#include "shaders.h"
#include "window.h"

static const char* eye_vs =
    "varying vec3 n;\n"
    "varying vec3 eye;\n"
    "void main() {\n"
    "  n = gl_NormalMatrix * gl_Normal;\n"
    "  eye = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "}\n";

static const char* phong_fs =
    "varying vec3 n;\n"
    "varying vec3 eye;\n"
    "void main() {\n"
    "  vec3 N = normalize(n);\n"
    "  vec4 color = gl_FrontLightModelProduct.sceneColor;\n"
    "  for (int i = 0; i < 2; ++i) {\n"
    "    vec3 L = normalize(gl_LightSource[i].position.xyz - eye);\n"
    "    vec3 H = normalize(L - normalize(eye));\n"
    "    float d = max(dot(N, L), 0.0);\n"
    "    float s = d > 0.0 ? pow(max(dot(N, H), 0.0), gl_FrontMaterial.shininess) : 0.0;\n"
    "    color += gl_FrontLightProduct[i].ambient + gl_FrontLightProduct[i].diffuse * d +\n"
    "             gl_FrontLightProduct[i].specular * s;\n"
    "  }\n"
    "  gl_FragColor = clamp(color, 0.0, 1.0);\n"
    "}\n";

static const char* toon_fs =
    "varying vec3 n;\n"
    "varying vec3 eye;\n"
    "uniform vec3 light;\n"
    "void main() {\n"
    "  float i = dot(normalize(n), normalize(light));\n"
    "  vec4 c;\n"
    "  if (i > 0.95) c = vec4(1.0, 0.5, 0.5, 1.0);\n"
    "  else if (i > 0.5) c = vec4(0.6, 0.3, 0.3, 1.0);\n"
    "  else if (i > 0.25) c = vec4(0.4, 0.2, 0.2, 1.0);\n"
    "  else c = vec4(0.2, 0.1, 0.1, 1.0);\n"
    "  gl_FragColor = c;\n"
    "}\n";

static const char* lights_fs =
    "#version 120\n"
    "struct Light { vec3 position; vec3 color; float range; bool on; };\n"
    "uniform Light lights[3];\n"
    "uniform int count;\n"
    "varying vec3 n;\n"
    "varying vec3 eye;\n"
    "vec3 shade(Light l, vec3 N) {\n"
    "  vec3 d = l.position - eye;\n"
    "  float k = clamp(1.0 - length(d) / l.range, 0.0, 1.0);\n"
    "  return l.color * max(dot(N, normalize(d)), 0.0) * k * k;\n"
    "}\n"
    "void main() {\n"
    "  vec3 N = normalize(n);\n"
    "  vec3 sum = vec3(0.05);\n"
    "  for (int i = 0; i < count; ++i) {\n"
    "    if (!lights[i].on) continue;\n"
    "    sum += shade(lights[i], N);\n"
    "  }\n"
    "  gl_FragColor = vec4(min(sum, vec3(1.0)), 1.0);\n"
    "}\n";

static const char* bands_vs =
    "#version 130\n"
    "flat out int band;\n"
    "out float height;\n"
    "void main() {\n"
    "  height = gl_Vertex.y;\n"
    "  band = int(floor((gl_Vertex.x + 1.0) * 3.0));\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* bands_fs =
    "#version 130\n"
    "flat in int band;\n"
    "in float height;\n"
    "out vec4 color;\n"
    "const vec3 palette[3] = vec3[3](vec3(0.9, 0.4, 0.1), vec3(0.2, 0.7, 0.3), vec3(0.2, 0.3, 0.9));\n"
    "void main() {\n"
    "  float stripe = smoothstep(0.3, 0.7, 0.5 + 0.5 * sin(height * 12.0));\n"
    "  color = vec4(palette[band % 3] * (0.5 + 0.5 * stripe), 1.0);\n"
    "}\n";

static GLuint phong, toon, lights, bands;
static GLUquadric* sphere;

void init(void) {
  const GLfloat white[4] = {1, 1, 1, 1}, blue[4] = {0.3f, 0.4f, 1, 1}, dim[4] = {0.1f, 0.1f, 0.1f, 1};
  const GLfloat red[4] = {0.8f, 0.2f, 0.2f, 1}, spec[4] = {0.9f, 0.9f, 0.9f, 1};
  phong = program(eye_vs, phong_fs);
  toon = program(eye_vs, toon_fs);
  lights = program(eye_vs, lights_fs);
  bands = program(bands_vs, bands_fs);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  glEnable(GL_DEPTH_TEST);
  sphere = gluNewQuadric();
  glUseProgram(lights);
  glUniform1i(glGetUniformLocation(lights, "count"), 3);
  glUniform3f(glGetUniformLocation(lights, "lights[0].position"), 2, 2, -1);
  glUniform3f(glGetUniformLocation(lights, "lights[0].color"), 1, 0.8f, 0.3f);
  glUniform1f(glGetUniformLocation(lights, "lights[0].range"), 9);
  glUniform1i(glGetUniformLocation(lights, "lights[0].on"), 1);
  glUniform3f(glGetUniformLocation(lights, "lights[1].position"), -2, -1, -1);
  glUniform3f(glGetUniformLocation(lights, "lights[1].color"), 0.3f, 0.5f, 1);
  glUniform1f(glGetUniformLocation(lights, "lights[1].range"), 8);
  glUniform1i(glGetUniformLocation(lights, "lights[1].on"), 1);
  glUniform3f(glGetUniformLocation(lights, "lights[2].position"), 0, 0, 3);
  glUniform3f(glGetUniformLocation(lights, "lights[2].color"), 1, 1, 1);
  glUniform1f(glGetUniformLocation(lights, "lights[2].range"), 9);
  glUniform1i(glGetUniformLocation(lights, "lights[2].on"), 0);
  glUseProgram(toon);
  glUniform3f(glGetUniformLocation(toon, "light"), 1, 1, 1);
  glUseProgram(0);
  print_errors("init");
}

static void cell(int k) {
  glViewport((k % 2) * 200, (k / 2) * 200, 200, 200);
}

void display(void) {
  const GLfloat p0[4] = {3, 3, 2, 1}, p1[4] = {-3, -1, 2, 1};
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glTranslatef(0, 0, -4);
  glRotatef(-60, 1, 0, 0);
  gluQuadricNormals(sphere, GLU_SMOOTH);

  cell(0);
  glUseProgram(phong);
  gluSphere(sphere, 1.2, 32, 24);
  cell(1);
  glUseProgram(toon);
  gluSphere(sphere, 1.2, 32, 24);
  cell(2);
  glUseProgram(lights);
  gluSphere(sphere, 1.2, 32, 24);
  cell(3);
  glUseProgram(bands);
  glBegin(GL_QUAD_STRIP);
  {
    int i;
    for (i = 0; i <= 20; ++i) {
      const float a = 3.14159265f * (float)i / 20.0f, x = cosf(a);
      glVertex3f(x, -1.1f, sinf(a));
      glVertex3f(x * 0.8f, 1.1f, sinf(a) * 0.8f);
    }
  }
  glEnd();
  glUseProgram(0);
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {400, 400, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
