/* The GLSL test programs' shader program: compiled and linked from a vertex and a fragment
 * shader's source, each status printed (compared with Mesa's like the rest of stdout). */
#ifndef FACET_TEST_GL_SHADERS_H
#define FACET_TEST_GL_SHADERS_H

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>

static GLuint shader(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  GLint ok = 0;
  glShaderSource(s, 1, &source, NULL);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  printf("compile %s: %d\n", type == GL_VERTEX_SHADER ? "vertex" : "fragment", ok);
  return s;
}

static __attribute__((unused)) GLuint program(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLint ok = 0;
  glAttachShader(p, shader(GL_VERTEX_SHADER, vs));
  glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs));
  glLinkProgram(p);
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  printf("link: %d\n", ok);
  return p;
}

#endif
