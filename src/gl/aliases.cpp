// The extension names of core entry points (GL_ARB_multitexture's glActiveTextureARB,
// GL_ARB_vertex_buffer_object's glBindBufferARB, GL_EXT_texture_object's glBindTextureEXT, ...):
// each the core function under the name and signature glext.h gives the extension, for the
// programs written before the extension became core (and as Mesa's libraries export them).
// Only those whose extension's meaning is the core function's; glPolygonOffsetEXT, whose bias
// is scaled otherwise, is not one of them.
#include <GL/gl.h>
#include <GL/glext.h>

extern "C" {

void glActiveTextureARB(GLenum texture) {
  glActiveTexture(texture);
}
GLboolean glAreTexturesResidentEXT(GLsizei n, const GLuint* textures, GLboolean* residences) {
  return glAreTexturesResident(n, textures, residences);
}
void glArrayElementEXT(GLint i) {
  glArrayElement(i);
}
void glBindBufferARB(GLenum target, GLuint buffer) {
  glBindBuffer(target, buffer);
}
void glBindTextureEXT(GLenum target, GLuint texture) {
  glBindTexture(target, texture);
}
void glBlendColorEXT(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  glBlendColor(red, green, blue, alpha);
}
void glBlendEquationEXT(GLenum mode) {
  glBlendEquation(mode);
}
void glBlendEquationSeparateEXT(GLenum modeRGB, GLenum modeAlpha) {
  glBlendEquationSeparate(modeRGB, modeAlpha);
}
void glBlendFuncSeparateEXT(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                            GLenum dfactorAlpha) {
  glBlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);
}
void glBufferDataARB(GLenum target, GLsizeiptrARB size, const void* data, GLenum usage) {
  glBufferData(target, size, data, usage);
}
void glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, const void* data) {
  glBufferSubData(target, offset, size, data);
}
void glClientActiveTextureARB(GLenum texture) {
  glClientActiveTexture(texture);
}
void glCompressedTexImage1DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                               GLint border, GLsizei imageSize, const void* data) {
  glCompressedTexImage1D(target, level, internalformat, width, border, imageSize, data);
}
void glCompressedTexImage2DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                               GLsizei height, GLint border, GLsizei imageSize, const void* data) {
  glCompressedTexImage2D(target, level, internalformat, width, height, border, imageSize, data);
}
void glCompressedTexImage3DARB(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                               GLsizei height, GLsizei depth, GLint border, GLsizei imageSize,
                               const void* data) {
  glCompressedTexImage3D(target, level, internalformat, width, height, depth, border, imageSize,
                         data);
}
void glCompressedTexSubImage1DARB(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                  GLenum format, GLsizei imageSize, const void* data) {
  glCompressedTexSubImage1D(target, level, xoffset, width, format, imageSize, data);
}
void glCompressedTexSubImage2DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                  GLsizei width, GLsizei height, GLenum format, GLsizei imageSize,
                                  const void* data) {
  glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, imageSize,
                            data);
}
void glCompressedTexSubImage3DARB(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                  GLint zoffset, GLsizei width, GLsizei height, GLsizei depth,
                                  GLenum format, GLsizei imageSize, const void* data) {
  glCompressedTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                            imageSize, data);
}
void glCopyTexImage1DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                         GLsizei width, GLint border) {
  glCopyTexImage1D(target, level, internalformat, x, y, width, border);
}
void glCopyTexImage2DEXT(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                         GLsizei width, GLsizei height, GLint border) {
  glCopyTexImage2D(target, level, internalformat, x, y, width, height, border);
}
void glCopyTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                            GLsizei width) {
  glCopyTexSubImage1D(target, level, xoffset, x, y, width);
}
void glCopyTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                            GLint y, GLsizei width, GLsizei height) {
  glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height);
}
void glCopyTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                            GLint x, GLint y, GLsizei width, GLsizei height) {
  glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height);
}
void glDeleteBuffersARB(GLsizei n, const GLuint* buffers) {
  glDeleteBuffers(n, buffers);
}
void glDeleteTexturesEXT(GLsizei n, const GLuint* textures) {
  glDeleteTextures(n, textures);
}
void glDrawArraysEXT(GLenum mode, GLint first, GLsizei count) {
  glDrawArrays(mode, first, count);
}
void glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                            const void* indices) {
  glDrawRangeElements(mode, start, end, count, type, indices);
}
void glFogCoordPointerEXT(GLenum type, GLsizei stride, const void* pointer) {
  glFogCoordPointer(type, stride, pointer);
}
void glFogCoorddEXT(GLdouble coord) {
  glFogCoordd(coord);
}
void glFogCoorddvEXT(const GLdouble* coord) {
  glFogCoorddv(coord);
}
void glFogCoordfEXT(GLfloat coord) {
  glFogCoordf(coord);
}
void glFogCoordfvEXT(const GLfloat* coord) {
  glFogCoordfv(coord);
}
void glGenBuffersARB(GLsizei n, GLuint* buffers) {
  glGenBuffers(n, buffers);
}
void glGenTexturesEXT(GLsizei n, GLuint* textures) {
  glGenTextures(n, textures);
}
void glGetBufferParameterivARB(GLenum target, GLenum pname, GLint* params) {
  glGetBufferParameteriv(target, pname, params);
}
void glGetBufferPointervARB(GLenum target, GLenum pname, void** params) {
  glGetBufferPointerv(target, pname, params);
}
void glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, void* data) {
  glGetBufferSubData(target, offset, size, data);
}
void glGetCompressedTexImageARB(GLenum target, GLint level, void* img) {
  glGetCompressedTexImage(target, level, img);
}
void glGetPointervEXT(GLenum pname, void** params) {
  glGetPointerv(pname, params);
}
GLboolean glIsBufferARB(GLuint buffer) {
  return glIsBuffer(buffer);
}
GLboolean glIsTextureEXT(GLuint texture) {
  return glIsTexture(texture);
}
void glLoadTransposeMatrixdARB(const GLdouble* m) {
  glLoadTransposeMatrixd(m);
}
void glLoadTransposeMatrixfARB(const GLfloat* m) {
  glLoadTransposeMatrixf(m);
}
void* glMapBufferARB(GLenum target, GLenum access) {
  return glMapBuffer(target, access);
}
void glMultTransposeMatrixdARB(const GLdouble* m) {
  glMultTransposeMatrixd(m);
}
void glMultTransposeMatrixfARB(const GLfloat* m) {
  glMultTransposeMatrixf(m);
}
void glMultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count,
                          GLsizei primcount) {
  glMultiDrawArrays(mode, first, count, primcount);
}
void glMultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type,
                            const void* const* indices, GLsizei primcount) {
  glMultiDrawElements(mode, count, type, indices, primcount);
}
void glMultiTexCoord1dARB(GLenum target, GLdouble s) {
  glMultiTexCoord1d(target, s);
}
void glMultiTexCoord1dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord1dv(target, v);
}
void glMultiTexCoord1fARB(GLenum target, GLfloat s) {
  glMultiTexCoord1f(target, s);
}
void glMultiTexCoord1fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord1fv(target, v);
}
void glMultiTexCoord1iARB(GLenum target, GLint s) {
  glMultiTexCoord1i(target, s);
}
void glMultiTexCoord1ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord1iv(target, v);
}
void glMultiTexCoord1sARB(GLenum target, GLshort s) {
  glMultiTexCoord1s(target, s);
}
void glMultiTexCoord1svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord1sv(target, v);
}
void glMultiTexCoord2dARB(GLenum target, GLdouble s, GLdouble t) {
  glMultiTexCoord2d(target, s, t);
}
void glMultiTexCoord2dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord2dv(target, v);
}
void glMultiTexCoord2fARB(GLenum target, GLfloat s, GLfloat t) {
  glMultiTexCoord2f(target, s, t);
}
void glMultiTexCoord2fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord2fv(target, v);
}
void glMultiTexCoord2iARB(GLenum target, GLint s, GLint t) {
  glMultiTexCoord2i(target, s, t);
}
void glMultiTexCoord2ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord2iv(target, v);
}
void glMultiTexCoord2sARB(GLenum target, GLshort s, GLshort t) {
  glMultiTexCoord2s(target, s, t);
}
void glMultiTexCoord2svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord2sv(target, v);
}
void glMultiTexCoord3dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  glMultiTexCoord3d(target, s, t, r);
}
void glMultiTexCoord3dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord3dv(target, v);
}
void glMultiTexCoord3fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  glMultiTexCoord3f(target, s, t, r);
}
void glMultiTexCoord3fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord3fv(target, v);
}
void glMultiTexCoord3iARB(GLenum target, GLint s, GLint t, GLint r) {
  glMultiTexCoord3i(target, s, t, r);
}
void glMultiTexCoord3ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord3iv(target, v);
}
void glMultiTexCoord3sARB(GLenum target, GLshort s, GLshort t, GLshort r) {
  glMultiTexCoord3s(target, s, t, r);
}
void glMultiTexCoord3svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord3sv(target, v);
}
void glMultiTexCoord4dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  glMultiTexCoord4d(target, s, t, r, q);
}
void glMultiTexCoord4dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord4dv(target, v);
}
void glMultiTexCoord4fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  glMultiTexCoord4f(target, s, t, r, q);
}
void glMultiTexCoord4fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord4fv(target, v);
}
void glMultiTexCoord4iARB(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  glMultiTexCoord4i(target, s, t, r, q);
}
void glMultiTexCoord4ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord4iv(target, v);
}
void glMultiTexCoord4sARB(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
  glMultiTexCoord4s(target, s, t, r, q);
}
void glMultiTexCoord4svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord4sv(target, v);
}
void glPointParameterfARB(GLenum pname, GLfloat param) {
  glPointParameterf(pname, param);
}
void glPointParameterfEXT(GLenum pname, GLfloat param) {
  glPointParameterf(pname, param);
}
void glPointParameterfvARB(GLenum pname, const GLfloat* params) {
  glPointParameterfv(pname, params);
}
void glPointParameterfvEXT(GLenum pname, const GLfloat* params) {
  glPointParameterfv(pname, params);
}
void glPrioritizeTexturesEXT(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  glPrioritizeTextures(n, textures, priorities);
}
void glSampleCoverageARB(GLfloat value, GLboolean invert) {
  glSampleCoverage(value, invert);
}
void glSecondaryColor3bEXT(GLbyte red, GLbyte green, GLbyte blue) {
  glSecondaryColor3b(red, green, blue);
}
void glSecondaryColor3bvEXT(const GLbyte* v) {
  glSecondaryColor3bv(v);
}
void glSecondaryColor3dEXT(GLdouble red, GLdouble green, GLdouble blue) {
  glSecondaryColor3d(red, green, blue);
}
void glSecondaryColor3dvEXT(const GLdouble* v) {
  glSecondaryColor3dv(v);
}
void glSecondaryColor3fEXT(GLfloat red, GLfloat green, GLfloat blue) {
  glSecondaryColor3f(red, green, blue);
}
void glSecondaryColor3fvEXT(const GLfloat* v) {
  glSecondaryColor3fv(v);
}
void glSecondaryColor3iEXT(GLint red, GLint green, GLint blue) {
  glSecondaryColor3i(red, green, blue);
}
void glSecondaryColor3ivEXT(const GLint* v) {
  glSecondaryColor3iv(v);
}
void glSecondaryColor3sEXT(GLshort red, GLshort green, GLshort blue) {
  glSecondaryColor3s(red, green, blue);
}
void glSecondaryColor3svEXT(const GLshort* v) {
  glSecondaryColor3sv(v);
}
void glSecondaryColor3ubEXT(GLubyte red, GLubyte green, GLubyte blue) {
  glSecondaryColor3ub(red, green, blue);
}
void glSecondaryColor3ubvEXT(const GLubyte* v) {
  glSecondaryColor3ubv(v);
}
void glSecondaryColor3uiEXT(GLuint red, GLuint green, GLuint blue) {
  glSecondaryColor3ui(red, green, blue);
}
void glSecondaryColor3uivEXT(const GLuint* v) {
  glSecondaryColor3uiv(v);
}
void glSecondaryColor3usEXT(GLushort red, GLushort green, GLushort blue) {
  glSecondaryColor3us(red, green, blue);
}
void glSecondaryColor3usvEXT(const GLushort* v) {
  glSecondaryColor3usv(v);
}
void glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  glSecondaryColorPointer(size, type, stride, pointer);
}
void glTexImage3DEXT(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                     GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type,
                     const void* pixels) {
  glTexImage3D(target, level, static_cast<GLint>(internalformat), width, height, depth, border,
               format, type, pixels);
}
void glTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                        GLenum type, const void* pixels) {
  glTexSubImage1D(target, level, xoffset, width, format, type, pixels);
}
void glTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                        GLsizei height, GLenum format, GLenum type, const void* pixels) {
  glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels);
}
void glTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                        GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                        const void* pixels) {
  glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
                  pixels);
}
GLboolean glUnmapBufferARB(GLenum target) {
  return glUnmapBuffer(target);
}
void glWindowPos2dARB(GLdouble x, GLdouble y) {
  glWindowPos2d(x, y);
}
void glWindowPos2dvARB(const GLdouble* v) {
  glWindowPos2dv(v);
}
void glWindowPos2fARB(GLfloat x, GLfloat y) {
  glWindowPos2f(x, y);
}
void glWindowPos2fvARB(const GLfloat* v) {
  glWindowPos2fv(v);
}
void glWindowPos2iARB(GLint x, GLint y) {
  glWindowPos2i(x, y);
}
void glWindowPos2ivARB(const GLint* v) {
  glWindowPos2iv(v);
}
void glWindowPos2sARB(GLshort x, GLshort y) {
  glWindowPos2s(x, y);
}
void glWindowPos2svARB(const GLshort* v) {
  glWindowPos2sv(v);
}
void glWindowPos3dARB(GLdouble x, GLdouble y, GLdouble z) {
  glWindowPos3d(x, y, z);
}
void glWindowPos3dvARB(const GLdouble* v) {
  glWindowPos3dv(v);
}
void glWindowPos3fARB(GLfloat x, GLfloat y, GLfloat z) {
  glWindowPos3f(x, y, z);
}
void glWindowPos3fvARB(const GLfloat* v) {
  glWindowPos3fv(v);
}
void glWindowPos3iARB(GLint x, GLint y, GLint z) {
  glWindowPos3i(x, y, z);
}
void glWindowPos3ivARB(const GLint* v) {
  glWindowPos3iv(v);
}
void glWindowPos3sARB(GLshort x, GLshort y, GLshort z) {
  glWindowPos3s(x, y, z);
}
void glWindowPos3svARB(const GLshort* v) {
  glWindowPos3sv(v);
}

void glBeginQueryARB(GLenum target, GLuint id) {
  glBeginQuery(target, id);
}
void glDeleteQueriesARB(GLsizei n, const GLuint* ids) {
  glDeleteQueries(n, ids);
}
void glEndQueryARB(GLenum target) {
  glEndQuery(target);
}
void glGenQueriesARB(GLsizei n, GLuint* ids) {
  glGenQueries(n, ids);
}
void glGetQueryivARB(GLenum target, GLenum pname, GLint* params) {
  glGetQueryiv(target, pname, params);
}
void glGetQueryObjectivARB(GLuint id, GLenum pname, GLint* params) {
  glGetQueryObjectiv(id, pname, params);
}
void glGetQueryObjectuivARB(GLuint id, GLenum pname, GLuint* params) {
  glGetQueryObjectuiv(id, pname, params);
}
GLboolean glIsQueryARB(GLuint id) {
  return glIsQuery(id);
}

// GL_EXT_framebuffer_object, _blit and _multisample, and GL_ARB_draw_buffers (GL 3.0's and 2.0's).
GLenum glCheckFramebufferStatusEXT(GLenum target) {
  return glCheckFramebufferStatus(target);
}
void glBindFramebufferEXT(GLenum target, GLuint framebuffer) {
  glBindFramebuffer(target, framebuffer);
}
void glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) {
  glBindRenderbuffer(target, renderbuffer);
}
void glBlitFramebufferEXT(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0,
                          GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) {
  glBlitFramebuffer(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter);
}
void glDeleteFramebuffersEXT(GLsizei n, const GLuint* framebuffers) {
  glDeleteFramebuffers(n, framebuffers);
}
void glDeleteRenderbuffersEXT(GLsizei n, const GLuint* renderbuffers) {
  glDeleteRenderbuffers(n, renderbuffers);
}
void glDrawBuffersARB(GLsizei n, const GLenum* bufs) {
  glDrawBuffers(n, bufs);
}
void glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                  GLuint renderbuffer) {
  glFramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer);
}
void glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                               GLint level) {
  glFramebufferTexture1D(target, attachment, textarget, texture, level);
}
void glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                               GLint level) {
  glFramebufferTexture2D(target, attachment, textarget, texture, level);
}
void glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                               GLint level, GLint zoffset) {
  glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset);
}
void glGenFramebuffersEXT(GLsizei n, GLuint* framebuffers) {
  glGenFramebuffers(n, framebuffers);
}
void glGenRenderbuffersEXT(GLsizei n, GLuint* renderbuffers) {
  glGenRenderbuffers(n, renderbuffers);
}
void glGenerateMipmapEXT(GLenum target) {
  glGenerateMipmap(target);
}
void glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname,
                                              GLint* params) {
  glGetFramebufferAttachmentParameteriv(target, attachment, pname, params);
}
void glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint* params) {
  glGetRenderbufferParameteriv(target, pname, params);
}
GLboolean glIsFramebufferEXT(GLuint framebuffer) {
  return glIsFramebuffer(framebuffer);
}
GLboolean glIsRenderbufferEXT(GLuint renderbuffer) {
  return glIsRenderbuffer(renderbuffer);
}
void glRenderbufferStorageEXT(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) {
  glRenderbufferStorage(target, internalformat, width, height);
}
void glRenderbufferStorageMultisampleEXT(GLenum target, GLsizei samples, GLenum internalformat,
                                         GLsizei width, GLsizei height) {
  glRenderbufferStorageMultisample(target, samples, internalformat, width, height);
}

}  // extern "C"
