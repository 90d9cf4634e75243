/* The texts' InitShader (000, "Linking Shaders with Application"): a vertex and a fragment
 * shader compiled from their source, linked into a program object and made current. The texts
 * read each source from a file (readShaderSource); these programs keep theirs as strings, so a
 * binary runs from anywhere. Any error prints the info log, which names the line, and ends the
 * program. */
#ifndef FACET_EXAMPLES_GLSL_INIT_SHADER_H
#define FACET_EXAMPLES_GLSL_INIT_SHADER_H

#include <GL/glew.h>
#include <stdio.h>
#include <stdlib.h>

static GLuint compile_shader(GLenum type, const char* source) {
  GLuint shader = glCreateShader(type);
  GLint compiled = 0;
  glShaderSource(shader, 1, &source, NULL);
  glCompileShader(shader);
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (!compiled) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, NULL, log);
    fprintf(stderr, "%s shader failed to compile:\n%s\n",
            type == GL_VERTEX_SHADER ? "vertex" : "fragment", log);
    exit(EXIT_FAILURE);
  }
  return shader;
}

static GLuint InitShader(const char* vertex_source, const char* fragment_source) {
  GLuint program = glCreateProgram();
  GLint linked = 0;
  glAttachShader(program, compile_shader(GL_VERTEX_SHADER, vertex_source));
  glAttachShader(program, compile_shader(GL_FRAGMENT_SHADER, fragment_source));
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, NULL, log);
    fprintf(stderr, "shader program failed to link:\n%s\n", log);
    exit(EXIT_FAILURE);
  }
  glUseProgram(program);
  return program;
}

/* glewInit after the window's context is made, as the texts do; a program that cannot load
 * GL's entry points stops here. */
static void init_glew(void) {
  const GLenum error = glewInit();
  if (error != GLEW_OK) {
    fprintf(stderr, "glewInit: %s\n", (const char*)glewGetErrorString(error));
    exit(EXIT_FAILURE);
  }
}

#define BUFFER_OFFSET(offset) ((GLvoid*)(offset))

#endif
