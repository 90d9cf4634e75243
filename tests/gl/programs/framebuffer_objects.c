/* Framebuffer objects, in six cells: a scene drawn into a texture with a depth renderbuffer,
 * then mipmapped (glGenerateMipmap) and shown shrunk on a quad; two draw buffers written apart
 * by one GLSL program (gl_FragData); a depth texture drawn with no colour buffer and compared as
 * a shadow map; a four-sample renderbuffer resolved by glBlitFramebuffer and a scaled blit of it,
 * nearest and linear; and a floating-point target whose values past 1 are read back. What each
 * query says (completeness, attachment parameters, errors) is printed. */
#include "shaders.h"
#include "window.h"

static GLuint scene_fbo, scene_texture, scene_depth;
static GLuint mrt_fbo, mrt_textures[2], mrt_program;
static GLuint shadow_fbo, shadow_texture, shadow_program;
static GLuint ms_fbo, ms_color, ms_depth;
static GLuint float_fbo, float_texture, float_program;

static const char* mrt_vs =
    "varying vec2 p;\n"
    "void main() { p = gl_Vertex.xy; gl_Position = ftransform(); }\n";
static const char* mrt_fs =
    "varying vec2 p;\n"
    "void main() {\n"
    "  gl_FragData[0] = vec4(0.5 + 0.5 * p.x, 0.2, 0.5 - 0.5 * p.y, 1.0);\n"
    "  gl_FragData[1] = vec4(vec3(step(0.0, sin(8.0 * p.x) * sin(8.0 * p.y))), 1.0);\n"
    "}\n";

static const char* shadow_vs =
    "varying vec3 uvz;\n"
    "void main() { uvz = vec3(gl_MultiTexCoord0.st, 0.45); gl_Position = ftransform(); }\n";
static const char* shadow_fs =
    "uniform sampler2DShadow depths;\n"
    "varying vec3 uvz;\n"
    "void main() {\n"
    "  float lit = shadow2D(depths, uvz).r;\n"
    "  gl_FragColor = vec4(mix(vec3(0.15, 0.1, 0.3), vec3(0.9, 0.8, 0.5), lit), 1.0);\n"
    "}\n";

static const char* float_vs = "void main() { gl_Position = ftransform(); }\n";
static const char* float_fs =
    "#version 130\n"
    "out vec4 color;\n"
    "void main() { color = vec4(2.5, -0.75, 1000.0, 0.125); }\n";

static void status(const char* what) {
  printf("%s: 0x%04x\n", what, glCheckFramebufferStatus(GL_FRAMEBUFFER));
}

static GLuint texture(GLint internal, int w, int h, GLenum format, GLenum type) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, NULL);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

static void quad(void) {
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
}

/* Two overlapping triangles with depth, z between −0.5 and 0.5. */
static void triangles(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.2f, 0.2f);
  glVertex3f(-0.9f, -0.8f, -0.5f);
  glColor3f(1, 1, 0.2f);
  glVertex3f(0.8f, -0.6f, 0.5f);
  glColor3f(1, 0.5f, 0);
  glVertex3f(0, 0.9f, 0);
  glColor3f(0.2f, 0.4f, 1);
  glVertex3f(-0.8f, 0.7f, 0.4f);
  glColor3f(0.2f, 1, 0.6f);
  glVertex3f(0.9f, 0.5f, -0.4f);
  glColor3f(0.6f, 0.2f, 1);
  glVertex3f(0.1f, -0.9f, 0.1f);
  glEnd();
}

void init(void) {
  GLint value = 0;
  GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};

  /* A scene texture with a depth renderbuffer. */
  glGenFramebuffers(1, &scene_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  status("empty");
  scene_texture = texture(GL_RGBA8, 128, 128, GL_RGBA, GL_UNSIGNED_BYTE);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_texture, 0);
  glGenRenderbuffers(1, &scene_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, scene_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 128, 128);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &value);
  printf("depth renderbuffer bits: %d\n", value);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, scene_depth);
  status("scene");
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &value);
  printf("colour attachment type: 0x%04x\n", value);
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &value);
  printf("depth attachment bits: %d\n", value);
  glDrawBuffer(GL_COLOR_ATTACHMENT1);
  status("draw buffer not attached");
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  print_errors("scene");

  /* Two colour textures, written apart. */
  glGenFramebuffers(1, &mrt_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, mrt_fbo);
  mrt_textures[0] = texture(GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE);
  mrt_textures[1] = texture(GL_RGB8, 64, 64, GL_RGB, GL_UNSIGNED_BYTE);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, mrt_textures[0], 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, mrt_textures[1], 0);
  glDrawBuffers(2, both);
  status("two draw buffers");
  glGetIntegerv(GL_DRAW_BUFFER1, &value);
  printf("draw buffer 1: 0x%04x\n", value);
  mrt_program = program(mrt_vs, mrt_fs);

  /* A depth texture alone. */
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  shadow_texture = texture(GL_DEPTH_COMPONENT24, 64, 64, GL_DEPTH_COMPONENT, GL_FLOAT);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  status("depth only, draw buffer 0");
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  status("depth only");
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  shadow_program = program(shadow_vs, shadow_fs);

  /* Four samples, colour and depth-stencil renderbuffers. */
  glGenFramebuffers(1, &ms_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
  glGenRenderbuffers(1, &ms_color);
  glBindRenderbuffer(GL_RENDERBUFFER, ms_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 100, 100);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &value);
  printf("samples: %d\n", value);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color);
  glGenRenderbuffers(1, &ms_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, ms_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 100, 100);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ms_depth);
  status("samples differ");
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, 100, 100);
  status("four samples");

  /* A floating-point target. */
  glGenFramebuffers(1, &float_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, float_fbo);
  float_texture = texture(GL_RGBA32F, 8, 8, GL_RGBA, GL_FLOAT);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, float_texture, 0);
  status("float");
  float_program = program(float_vs, float_fs);

  /* Misuse: the default framebuffer takes no attachments; a renderbuffer name never bound. */
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_texture, 0);
  print_errors("attach to the default framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 77);
  print_errors("an unknown renderbuffer");
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, scene_texture, 0);
  print_errors("the wrong texture target");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  print_errors("init");
}

static void cell(int k) {
  glViewport((k % 3) * 100, (k / 3) * 100, 100, 100);
}

void display(void) {
  static GLfloat floats[8 * 8 * 4];
  GLubyte bytes[4] = {0, 0, 0, 0};
  GLuint incomplete;

  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* The scene into its texture, with depth; then mipmapped and shown at 100 × 100 and shrunk. */
  glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  glViewport(0, 0, 128, 128);
  glClearColor(0.2f, 0.25f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  triangles();
  glDisable(GL_DEPTH_TEST);
  glReadPixels(64, 64, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
  printf("scene centre: %d %d %d %d\n", bytes[0], bytes[1], bytes[2], bytes[3]);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, scene_texture);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  cell(0);
  quad();
  glViewport(100, 0, 37, 37);
  quad();
  glDisable(GL_TEXTURE_2D);

  /* Two draw buffers; each shown in half a cell. */
  glBindFramebuffer(GL_FRAMEBUFFER, mrt_fbo);
  glViewport(0, 0, 64, 64);
  glUseProgram(mrt_program);
  quad();
  glUseProgram(0);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(10, 50, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
  printf("second draw buffer: %d %d %d %d\n", bytes[0], bytes[1], bytes[2], bytes[3]);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, mrt_textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glViewport(200, 0, 50, 100);
  quad();
  glBindTexture(GL_TEXTURE_2D, mrt_textures[1]);
  glViewport(250, 0, 50, 100);
  quad();
  glDisable(GL_TEXTURE_2D);

  /* The depth texture: the scene's depths, then compared at 0.45 across a quad. */
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, 64, 64);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  triangles();
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glUseProgram(shadow_program);
  cell(3);
  quad();
  glUseProgram(0);

  /* Four samples resolved into a cell, and a blit scaled from 100 × 100 to 60 × 80 and 40 × 20. */
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
  glViewport(0, 0, 100, 100);
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);
  triangles();
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, 100, 100, 100, 100, 200, 200, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  print_errors("resolve");
  glBlitFramebuffer(0, 0, 100, 100, 200, 100, 250, 150, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  print_errors("a scaled blit from samples");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glBlitFramebuffer(100, 100, 200, 200, 200, 100, 260, 180, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBlitFramebuffer(100, 100, 200, 200, 300, 200, 260, 180, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  print_errors("scaled blits");

  /* Float colours past [0, 1], read back. */
  glBindFramebuffer(GL_FRAMEBUFFER, float_fbo);
  glViewport(0, 0, 8, 8);
  glUseProgram(float_program);
  quad();
  glUseProgram(0);
  glReadPixels(3, 3, 1, 1, GL_RGBA, GL_FLOAT, floats);
  printf("float target: %g %g %g %g\n", floats[0], floats[1], floats[2], floats[3]);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, float_texture);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, floats);
  printf("float texture: %g %g %g %g\n", floats[108], floats[109], floats[110], floats[111]);

  /* An incomplete framebuffer draws nothing. */
  glGenFramebuffers(1, &incomplete);
  glBindFramebuffer(GL_FRAMEBUFFER, incomplete);
  status("nothing attached");
  glClear(GL_COLOR_BUFFER_BIT);
  print_errors("clear an incomplete framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &incomplete);
  printf("deleted: %d\n", glIsFramebuffer(incomplete));
  print_errors("display");
}

int main(int argc, char** argv) {
  struct window w = {300, 200, 24, 8, 0};
  return run_window(argc, argv, w, init, display);
}
