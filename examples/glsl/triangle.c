/* The texts' first shader program (000, "Vertex Arrays" to "Simple Fragment Program"): three
 * vertices in a buffer object of a vertex array object, a vertex shader passing each position
 * through (in vec4 vPosition) and a fragment shader that colours every fragment red, drawn
 * with glDrawArrays(GL_TRIANGLES, 0, 3) on a white background in a 512×512 window. */
#include <GL/glew.h>
#include <GL/glut.h>

#include "init_shader.h"

static const char* vertex_shader =
    "#version 130\n"
    "in vec4 vPosition;\n"
    "void main(void)\n"
    "{\n"
    "  gl_Position = vPosition;\n"
    "}\n";

static const char* fragment_shader =
    "#version 130\n"
    "void main(void)\n"
    "{\n"
    "  gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);\n"
    "}\n";

void init(void) {
  static const GLfloat vertices[3][2] = {{-0.75f, -0.75f}, {0.0f, 0.75f}, {0.75f, -0.75f}};
  GLuint abuffer, buffer, program, loc;
  glGenVertexArrays(1, &abuffer);
  glBindVertexArray(abuffer);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  program = InitShader(vertex_shader, fragment_shader);
  loc = (GLuint)glGetAttribLocation(program, "vPosition");
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 2, GL_FLOAT, GL_FALSE, 0, BUFFER_OFFSET(0));
  glClearColor(1.0, 1.0, 1.0, 1.0);
}

void mydisplay(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA);
  glutInitWindowSize(512, 512);
  glutCreateWindow("triangle");
  init_glew();
  init();
  glutDisplayFunc(mydisplay);
  glutMainLoop();
  return 0;
}
