// Framebuffer objects and the GL 3.x draws and objects through the C entry points, in this
// process: what draws leave in attached textures and renderbuffers, completeness and the errors
// of misuse, the bounds checks of instanced and base-vertex draws, point sprites' origin, and
// sampler objects' completeness and deletion (framebuffer_objects.c, glsl_instancing.c and
// sampler_objects.c hold the pictures to Mesa).
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "support/gl_surface.hpp"

namespace {

using facet::testing::Surface;

GLuint color_texture(int w, int h, GLint internal = GL_RGBA8) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  return t;
}

GLuint framebuffer_with(GLuint texture) {
  GLuint f = 0;
  glGenFramebuffers(1, &f);
  glBindFramebuffer(GL_FRAMEBUFFER, f);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  return f;
}

TEST(FramebufferObjects, WhatIsDrawnLandsInTheAttachedTexture) {
  Surface s(8, 8);
  ASSERT_TRUE(s.made_current);
  const GLuint t = color_texture(4, 4);
  framebuffer_with(t);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 4, 4);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 0, 0);  // the bottom-left 2 × 2 texels
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::array<GLubyte, 4 * 4 * 4> texels{};
  glBindTexture(GL_TEXTURE_2D, t);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(texels[0], 255);  // (0, 0): red
  EXPECT_EQ(texels[2], 0);
  EXPECT_EQ(texels[4 * (3 * 4 + 3) + 2], 255);  // (3, 3): blue
  EXPECT_EQ(texels[4 * (3 * 4 + 3) + 0], 0);
  // The surface was not drawn into.
  glFinish();
  EXPECT_EQ(s.pixel(0, 0)[0], 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(FramebufferObjects, ATextureChangedAfterADrawIsWhatTheNextDrawBlendsWith) {
  Surface s(4, 4);
  const GLuint t = color_texture(2, 2);
  framebuffer_with(t);
  glViewport(0, 0, 2, 2);
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // A texture call between draws sees the draw, and the next draw sees the call.
  const std::array<GLubyte, 4> white = {255, 255, 255, 255};
  glBindTexture(GL_TEXTURE_2D, t);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white.data());
  std::array<GLubyte, 4> p{};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  EXPECT_EQ(p[0], 255);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  EXPECT_EQ(p[0], 128);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(FramebufferObjects, AnIncompleteFramebufferRefusesDrawsAndReads) {
  Surface s(4, 4);
  GLuint f = 0;
  glGenFramebuffers(1, &f);
  glBindFramebuffer(GL_FRAMEBUFFER, f);
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
            static_cast<GLenum>(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT));
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_FRAMEBUFFER_OPERATION));
  std::array<GLubyte, 4> p{1, 2, 3, 4};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_FRAMEBUFFER_OPERATION));
  EXPECT_EQ(p[0], 1);
  // A luminance texture is not colour-renderable.
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
            static_cast<GLenum>(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT));
}

TEST(FramebufferObjects, MisusedCallsSetTheirErrorsAndChangeNothing) {
  Surface s(4, 4);
  const GLuint t = color_texture(2, 2);
  framebuffer_with(t);
  const GLenum twice[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT0};
  glDrawBuffers(2, twice);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  const GLenum back = GL_BACK;
  glDrawBuffers(1, &back);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLint b = 0;
  glGetIntegerv(GL_DRAW_BUFFER0, &b);
  EXPECT_EQ(b, GL_COLOR_ATTACHMENT0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 9, GL_TEXTURE_2D, t, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBlitFramebuffer(0, 0, 1, 1, 0, 0, 2, 2, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, -1, 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 64, GL_RGBA8, 4, 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glRenderbufferStorage(GL_RENDERBUFFER, GL_LUMINANCE, 4, 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  GLint w = -1;
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
  EXPECT_EQ(w, 0);
}

TEST(FramebufferObjects, ADeletedBoundFramebufferLeavesTheDefaultBound) {
  Surface s(4, 4);
  const GLuint f = framebuffer_with(color_texture(2, 2));
  glDeleteFramebuffers(1, &f);
  GLint bound = -1;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
  EXPECT_EQ(bound, 0);
  EXPECT_EQ(glIsFramebuffer(f), GL_FALSE);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(s.pixel(0, 0)[0], 255);
}

TEST(InstancedDraws, InstancedArraysPastTheirBufferAreRefused) {
  Surface s(4, 4);
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const std::vector<GLfloat> data(8, 0.0f);  // four instances of a vec2
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(GLfloat)), data.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(1);
  glEnableClientState(GL_VERTEX_ARRAY);
  const std::array<GLfloat, 6> triangle = {-1, -1, 1, -1, 0, 1};
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glVertexPointer(2, GL_FLOAT, 0, triangle.data());
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 5);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glVertexAttribDivisor(1, 2);  // eight instances read four elements
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 8);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  const std::array<GLushort, 3> indices = {0, 1, 2};
  glDrawElementsBaseVertex(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, indices.data(), -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(InstancedDraws, OnlyRestartIndicesEndAPrimitive) {
  Surface s(8, 8);
  glEnableClientState(GL_VERTEX_ARRAY);
  // Two squares' strips, one index list: with the restart index (9) between them, two squares;
  // without, a strip that also spans the gap.
  const std::array<GLfloat, 16> v = {-1,   -1, -0.5f, -1, -1,   1, -0.5f, 1,
                                     0.5f, -1, 1,     -1, 0.5f, 1, 1,     1};
  glVertexPointer(2, GL_FLOAT, 0, v.data());
  const std::array<GLubyte, 9> indices = {0, 1, 2, 3, 9, 4, 5, 6, 7};
  glColor3f(1, 1, 1);
  glEnable(GL_PRIMITIVE_RESTART);
  glPrimitiveRestartIndex(9);
  glDrawElements(GL_TRIANGLE_STRIP, 9, GL_UNSIGNED_BYTE, indices.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glFinish();
  EXPECT_EQ(s.pixel(0, 4)[0], 255);
  EXPECT_EQ(s.pixel(4, 4)[0], 0);  // the gap
  EXPECT_EQ(s.pixel(7, 4)[0], 255);
}

TEST(PointSprites, TheOriginDecidesWhichWayTRuns) {
  Surface s(16, 16);
  // A 16-pixel sprite over the surface, its texture two texels high: red below, green above.
  const std::array<GLubyte, 8> texels = {255, 0, 0, 255, 0, 255, 0, 255};
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_POINT_SPRITE);
  glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPointSize(16);
  const auto draw = [] {
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
  };
  draw();  // GL_UPPER_LEFT: t = 0 at the top, texel row 0 (red) there
  glFinish();
  EXPECT_EQ(s.pixel(8, 14)[0], 255);
  EXPECT_EQ(s.pixel(8, 1)[1], 255);
  glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
  draw();
  glFinish();
  EXPECT_EQ(s.pixel(8, 1)[0], 255);
  EXPECT_EQ(s.pixel(8, 14)[1], 255);
  GLint origin = 0;
  glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &origin);
  EXPECT_EQ(origin, GL_LOWER_LEFT);
  glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_RED);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

TEST(SamplerObjects, ABoundSamplerDecidesCompletenessAndItsDeletionUnbindsIt) {
  Surface s(4, 4);
  // A 2 × 2 texture with only its base level: complete under GL_NEAREST, not under a mipmapped
  // filter.
  const std::array<GLubyte, 16> red = {255, 0, 0, 255, 255, 0, 0, 255,
                                       255, 0, 0, 255, 255, 0, 0, 255};
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, red.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  GLuint sampler = 0;
  glGenSamplers(1, &sampler);
  glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glBindSampler(0, sampler);
  glColor3f(0, 0, 1);
  glRectf(-1, -1, 1, 1);  // incomplete under the sampler: the unit is off, the colour blue
  glFinish();
  EXPECT_EQ(s.pixel(1, 1)[2], 255);
  glDeleteSamplers(1, &sampler);
  GLint bound = -1;
  glGetIntegerv(GL_SAMPLER_BINDING, &bound);
  EXPECT_EQ(bound, 0);
  glRectf(-1, -1, 1, 1);  // the texture's own filter again: red
  glFinish();
  EXPECT_EQ(s.pixel(1, 1)[0], 255);
  GLint filter = 0;
  glGetSamplerParameteriv(sampler, GL_TEXTURE_MIN_FILTER, &filter);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(filter, 0);
}

}  // namespace
