// The GL context through its C entry points, in this process (the programs of gl/programs/
// hold it to Mesa): the error flag's rules, display lists, the OSMesa surface's formats and
// row orders, glReadPixels' formats and pack modes, and GLU's matrices against glm's.
#define GL_GLEXT_PROTOTYPES  // gl.h then declares GL 1.5's buffer objects
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "facet/gl/context.hpp"
#include "support/gl_surface.hpp"
#include "support/paths.hpp"

namespace {

using facet::testing::Surface;

// Fills the whole viewport with one colour.
void fill(float r, float g, float b) {
  glColor3f(r, g, b);
  glRectf(-1, -1, 1, 1);
}

TEST(GlErrors, TheFirstErrorSticksUntilRead) {
  Surface s(4, 4);
  ASSERT_TRUE(s.made_current);
  glEnable(0x1234);  // GL_INVALID_ENUM
  glLineWidth(-1);   // GL_INVALID_VALUE, dropped
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlErrors, ACallThatFailsChangesNothing) {
  Surface s(4, 4);
  glDepthFunc(GL_GREATER);
  glDepthFunc(GL_LINE);
  GLint func = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &func);
  EXPECT_EQ(func, GL_GREATER);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_FRONT, GL_RED);
  GLint modes[2] = {};
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_LINE);
  EXPECT_EQ(modes[1], GL_FILL);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(GlErrors, CallsBetweenBeginAndEndAreRefused) {
  Surface s(4, 4);
  glBegin(GL_TRIANGLES);
  glMatrixMode(GL_PROJECTION);  // refused
  glColor3f(1, 0, 0);           // allowed
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLint mode = 0;
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  EXPECT_EQ(mode, GL_MODELVIEW);
  GLfloat color[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[1], 0.0f);
}

TEST(GlErrors, WithoutAContextNothingHappens) {
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 1, 1);  // refused; nothing current here
  facet::gl::make_current(nullptr);
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
}

TEST(GlErrors, TheMatrixStacksOverflowAndUnderflow) {
  Surface s(4, 4);
  GLint max = 0;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max);
  for (int i = 1; i < max; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  for (int i = 1; i < max; ++i) glPopMatrix();
  glPopMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
}

TEST(GlStrings, NameTheImplementation) {
  Surface s(4, 4);
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "Facet");
  EXPECT_EQ(std::strncmp(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "2.0 Facet ", 10),
            0);
  EXPECT_NE(std::strstr(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "lanes"), nullptr);
  EXPECT_EQ(glGetString(GL_TEXTURE_2D), nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

// An extension in GL_EXTENSIONS has its entry points (exported by the drop-in libOSMesa.so.8, where
// a program finds them), and an extension's name of a core function is that function.
TEST(GlStrings, ListedExtensionsHaveTheirEntryPoints) {
  Surface s(4, 4);
  // Never unloaded (RTLD_NODELETE, no dlclose): ThreadSanitizer stops a process that unloads a
  // library its suppressions name.
  void* library = dlopen((facet::testing::build_dir() + "/dropin/libOSMesa.so.8").c_str(),
                         RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
  ASSERT_NE(library, nullptr) << dlerror();
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  const std::pair<const char*, std::vector<const char*>> entry_points[] = {
      {"GL_ARB_multitexture",
       {"glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord1dARB",
        "glMultiTexCoord2fARB", "glMultiTexCoord3svARB", "glMultiTexCoord4ivARB"}},
      {"GL_ARB_transpose_matrix",
       {"glLoadTransposeMatrixfARB", "glLoadTransposeMatrixdARB", "glMultTransposeMatrixfARB",
        "glMultTransposeMatrixdARB"}},
      {"GL_ARB_vertex_buffer_object",
       {"glBindBufferARB", "glBufferDataARB", "glBufferSubDataARB", "glDeleteBuffersARB",
        "glGenBuffersARB", "glGetBufferParameterivARB", "glGetBufferPointervARB",
        "glGetBufferSubDataARB", "glIsBufferARB", "glMapBufferARB", "glUnmapBufferARB"}},
      {"GL_ARB_window_pos", {"glWindowPos2iARB", "glWindowPos3fvARB"}},
      {"GL_ARB_point_parameters", {"glPointParameterfARB", "glPointParameterfvARB"}},
      {"GL_EXT_point_parameters", {"glPointParameterfEXT", "glPointParameterfvEXT"}},
      {"GL_ARB_depth_texture", {}},
      {"GL_ARB_imaging",
       {"glColorTable",
        "glColorSubTable",
        "glCopyColorTable",
        "glCopyColorSubTable",
        "glColorTableParameterfv",
        "glGetColorTable",
        "glGetColorTableParameteriv",
        "glConvolutionFilter1D",
        "glConvolutionFilter2D",
        "glSeparableFilter2D",
        "glCopyConvolutionFilter1D",
        "glCopyConvolutionFilter2D",
        "glConvolutionParameteri",
        "glConvolutionParameterfv",
        "glGetConvolutionFilter",
        "glGetSeparableFilter",
        "glGetConvolutionParameteriv",
        "glHistogram",
        "glResetHistogram",
        "glGetHistogram",
        "glGetHistogramParameteriv",
        "glMinmax",
        "glResetMinmax",
        "glGetMinmax",
        "glGetMinmaxParameteriv",
        "glBlendColor",
        "glBlendEquation"}},
      {"GL_ARB_shadow", {}},
      {"GL_EXT_shadow_funcs", {}},
      {"GL_ARB_occlusion_query",
       {"glGenQueriesARB", "glDeleteQueriesARB", "glIsQueryARB", "glBeginQueryARB", "glEndQueryARB",
        "glGetQueryivARB", "glGetQueryObjectivARB", "glGetQueryObjectuivARB"}},
      {"GL_ARB_texture_compression",
       {"glCompressedTexImage2DARB", "glCompressedTexSubImage3DARB", "glGetCompressedTexImageARB"}},
      {"GL_EXT_texture_object",
       {"glBindTextureEXT", "glGenTexturesEXT", "glDeleteTexturesEXT", "glIsTextureEXT",
        "glAreTexturesResidentEXT", "glPrioritizeTexturesEXT"}},
      {"GL_EXT_texture3D", {"glTexImage3DEXT", "glTexSubImage3DEXT"}},
      {"GL_EXT_subtexture", {"glTexSubImage1DEXT", "glTexSubImage2DEXT"}},
      {"GL_EXT_copy_texture", {"glCopyTexImage2DEXT", "glCopyTexSubImage3DEXT"}},
      {"GL_EXT_blend_color", {"glBlendColorEXT"}},
      {"GL_EXT_blend_minmax", {"glBlendEquationEXT"}},
      {"GL_EXT_blend_func_separate", {"glBlendFuncSeparateEXT"}},
      {"GL_EXT_blend_equation_separate", {"glBlendEquationSeparateEXT"}},
      {"GL_EXT_secondary_color", {"glSecondaryColor3fEXT", "glSecondaryColorPointerEXT"}},
      {"GL_EXT_fog_coord", {"glFogCoordfEXT", "glFogCoordPointerEXT"}},
      {"GL_EXT_draw_range_elements", {"glDrawRangeElementsEXT"}},
      {"GL_EXT_multi_draw_arrays", {"glMultiDrawArraysEXT", "glMultiDrawElementsEXT"}},
  };
  for (const auto& [name, functions] : entry_points) {
    ASSERT_NE(extensions.find(name), std::string::npos) << name;
    for (const char* f : functions) EXPECT_NE(dlsym(library, f), nullptr) << f;
  }
  // Each name is the core function.
  glActiveTextureARB(GL_TEXTURE2);
  GLint v = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
  EXPECT_EQ(v, GL_TEXTURE2);
  glActiveTextureARB(GL_TEXTURE0);
  GLuint t = 0;
  glGenTexturesEXT(1, &t);
  glBindTextureEXT(GL_TEXTURE_3D, t);
  const GLubyte texel[4] = {10, 20, 30, 40};
  glTexImage3DEXT(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &v);
  EXPECT_EQ(static_cast<GLuint>(v), t);
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &v);
  EXPECT_EQ(v, 1);
  EXPECT_EQ(glIsTextureEXT(t), GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // No compressed formats: every compressed upload names one Facet does not have.
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, texel);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &v);
  EXPECT_EQ(v, 0);
}

TEST(GlDisplayLists, CompileRecordsWithoutRunning) {
  Surface s(2, 2);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glClearColor(1, 0, 0, 1);
  glEndList();
  GLfloat clear[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[0], 0.0f);
  glCallList(list);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[0], 1.0f);
}

TEST(GlDisplayLists, CompileAndExecuteRunsAsItRecords) {
  Surface s(2, 2);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glLineWidth(3);
  glEndList();
  GLfloat width = 0;
  glGetFloatv(GL_LINE_WIDTH, &width);
  EXPECT_EQ(width, 3.0f);
}

TEST(GlDisplayLists, NestingStopsAtTheLimit) {
  Surface s(2, 2);
  // A list that calls itself and counts: it runs GL_MAX_LIST_NESTING times, then stops.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(list);
  glEndList();
  glCallList(list);
  GLfloat m[16] = {};
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  GLint nesting = 0;
  glGetIntegerv(GL_MAX_LIST_NESTING, &nesting);
  EXPECT_EQ(m[12], static_cast<float>(nesting));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlDisplayLists, NamesAreReservedAndFreed) {
  Surface s(2, 2);
  const GLuint a = glGenLists(3);
  EXPECT_GT(a, 0u);
  EXPECT_TRUE(glIsList(a) && glIsList(a + 1) && glIsList(a + 2));
  const GLuint b = glGenLists(2);
  EXPECT_EQ(b, a + 3);
  glDeleteLists(a, 3);
  EXPECT_FALSE(glIsList(a + 1));
  EXPECT_EQ(glGenLists(3), a);
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glNewList(a, GL_RED);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(OsMesa, MakeCurrentRefusesWhatItCannotDrawInto) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<std::uint8_t> buffer(64);
  EXPECT_FALSE(OSMesaMakeCurrent(c, nullptr, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 0, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(nullptr, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_EQ(OSMesaGetCurrentContext(), c);
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 4);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_RGBA);
  glGetIntegerv(GL_DEPTH_BITS, &v);
  EXPECT_EQ(v, 24);  // Mesa's choice for a request of 16
  glGetIntegerv(GL_STENCIL_BITS, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  OSMesaDestroyContext(c);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OsMesa, WritesTheBufferInItsFormatAndRowOrder) {
  {
    Surface s(2, 2, OSMESA_BGRA);
    glViewport(0, 0, 2, 1);  // the bottom row
    fill(1, 0.5f, 0);
    glFinish();
    const std::uint8_t* p = s.pixel(0, 0);
    EXPECT_EQ(p[0], 0);
    EXPECT_EQ(p[1], 128);
    EXPECT_EQ(p[2], 255);
    EXPECT_EQ(p[3], 255);
    EXPECT_EQ(s.pixel(0, 1)[2], 0);  // the top row is untouched
  }
  {
    Surface s(2, 2);
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top
    glViewport(0, 0, 2, 1);
    fill(0, 1, 0);
    glFinish();
    EXPECT_EQ(s.pixel(0, 1)[1], 255);
    EXPECT_EQ(s.pixel(0, 0)[1], 0);
  }
  {
    std::vector<std::uint8_t> rgb(3 * 3 * 2, 7);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(c, rgb.data(), GL_UNSIGNED_BYTE, 3, 2));
    glScissor(0, 0, 1, 1);
    glEnable(GL_SCISSOR_TEST);
    fill(0, 0, 1);
    glFinish();
    EXPECT_EQ(rgb[0], 0);
    EXPECT_EQ(rgb[2], 255);
    EXPECT_EQ(rgb[3], 7);  // what the client had there stays
    OSMesaDestroyContext(c);
  }
}

TEST(OsMesa, RowLengthStridesTheBuffer) {
  std::vector<std::uint8_t> buffer(8 * 2 * 4, 0);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 4, 2));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 8);
  fill(1, 1, 1);
  glFinish();
  EXPECT_EQ(buffer[(8 + 3) * 4], 255);  // row 1, pixel 3
  EXPECT_EQ(buffer[(4) * 4], 0);        // row 0, past the width
  OSMesaDestroyContext(c);
}

TEST(OsMesa, FloatBuffersKeepFloats) {
  std::vector<float> buffer(2 * 2 * 4, 0);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_FLOAT, 2, 2));
  fill(0.3f, 0.6f, 0.9f);
  glFinish();
  EXPECT_FLOAT_EQ(buffer[0], 0.3f);
  EXPECT_FLOAT_EQ(buffer[1], 0.6f);
  EXPECT_FLOAT_EQ(buffer[2], 0.9f);
  GLint bits = 0;
  glGetIntegerv(GL_RED_BITS, &bits);
  EXPECT_EQ(bits, 32);
  OSMesaDestroyContext(c);
}

TEST(OsMesa, TheDepthBufferReadsAsIntegers) {
  Surface s(2, 2, OSMESA_RGBA, GL_UNSIGNED_BYTE, 16, 0);
  glEnable(GL_DEPTH_TEST);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLint w = 0, h = 0, bytes = 0;
  void* depth = nullptr;
  ASSERT_TRUE(OSMesaGetDepthBuffer(s.context(), &w, &h, &bytes, &depth));
  EXPECT_EQ(w, 2);
  EXPECT_EQ(bytes, 4);
  std::uint32_t d = 0;
  std::memcpy(&d, depth, 4);
  EXPECT_EQ(d, 8388608u);  // 0.5 · (2²⁴ − 1), rounded
}

TEST(ReadPixels, FormatsTypesAndPackAlignment) {
  Surface s(3, 2);
  glColor4f(1, 0.5f, 0, 0.25f);
  glRectf(-1, -1, 1, 1);
  std::array<std::uint8_t, 32> rgb{};
  rgb.fill(9);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  // Rows of 9 bytes padded to 12 (GL_PACK_ALIGNMENT 4).
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 128);
  EXPECT_EQ(rgb[9], 9);
  EXPECT_EQ(rgb[12], 255);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  rgb.fill(9);
  glReadPixels(0, 0, 3, 2, GL_BGRA, GL_UNSIGNED_BYTE, rgb.data());
  EXPECT_EQ(rgb[0], 0);
  EXPECT_EQ(rgb[2], 255);
  EXPECT_EQ(rgb[3], 64);
  float f[4] = {};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, f);
  EXPECT_FLOAT_EQ(f[1], 128.0f / 255.0f);
  std::uint16_t lum = 0;
  glReadPixels(2, 1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, &lum);
  EXPECT_EQ(lum, 65535);  // r + g + b clamped to 1
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

TEST(Glu, MatricesAreGlmsWithinRoundOff) {
  Surface s(4, 4);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(60, 1.5, 0.5, 20);
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  const glm::mat4 p = glm::perspective(glm::radians(60.0f), 1.5f, 0.5f, 20.0f);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], glm::value_ptr(p)[i], 1e-6) << i;
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(1, 2, 3, 0, 0, 0, 0, 1, 0);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  const glm::mat4 v = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], glm::value_ptr(v)[i], 1e-6) << i;
}

TEST(Glu, ProjectAndUnProjectAreInverses) {
  const glm::dmat4 model = glm::rotate(glm::dmat4(1), 0.3, glm::dvec3(0, 1, 0));
  const glm::dmat4 proj = glm::perspective(0.8, 1.25, 1.0, 50.0);
  const GLint view[4] = {10, 20, 400, 320};
  GLdouble wx, wy, wz, ox, oy, oz;
  ASSERT_TRUE(
      gluProject(1.5, -0.5, -6, glm::value_ptr(model), glm::value_ptr(proj), view, &wx, &wy, &wz));
  ASSERT_TRUE(
      gluUnProject(wx, wy, wz, glm::value_ptr(model), glm::value_ptr(proj), view, &ox, &oy, &oz));
  EXPECT_NEAR(ox, 1.5, 1e-9);
  EXPECT_NEAR(oy, -0.5, 1e-9);
  EXPECT_NEAR(oz, -6, 1e-9);
  const glm::dmat4 singular(0.0);
  EXPECT_FALSE(gluUnProject(wx, wy, wz, glm::value_ptr(singular), glm::value_ptr(proj), view, &ox,
                            &oy, &oz));
}

TEST(Glu, StringsAndExtensions) {
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_STACK_UNDERFLOW)),
               "stack underflow");
  EXPECT_EQ(gluErrorString(0x9999), nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(gluGetString(GLU_VERSION)), "1.3");
  const auto* list = reinterpret_cast<const GLubyte*>("GL_A GL_AB GL_ABC");
  EXPECT_TRUE(gluCheckExtension(reinterpret_cast<const GLubyte*>("GL_AB"), list));
  EXPECT_TRUE(gluCheckExtension(reinterpret_cast<const GLubyte*>("GL_ABC"), list));
  EXPECT_FALSE(gluCheckExtension(reinterpret_cast<const GLubyte*>("GL_ABCD"), list));
  EXPECT_FALSE(gluCheckExtension(reinterpret_cast<const GLubyte*>("GL_B"), list));
}

// What GLU's NURBS tessellator mode hands its callbacks, as triangles (quad strips, strips,
// fans, triangles) and line strips.
struct NurbsOutput {
  GLenum mode = 0;
  std::vector<glm::vec3> primitive;
  std::vector<std::array<glm::vec3, 3>> triangles;
  std::vector<glm::vec3> line_points;
};
NurbsOutput nurbs_output;

void GLAPIENTRY nurbs_begin(GLenum mode) {
  nurbs_output.mode = mode;
  nurbs_output.primitive.clear();
}
void GLAPIENTRY nurbs_vertex(GLfloat* v) {
  nurbs_output.primitive.emplace_back(v[0], v[1], v[2]);
}
void GLAPIENTRY nurbs_end() {
  NurbsOutput& o = nurbs_output;
  const std::vector<glm::vec3>& p = o.primitive;
  if (o.mode == GL_LINE_STRIP || o.mode == GL_LINE_LOOP)
    o.line_points.insert(o.line_points.end(), p.begin(), p.end());
  if (o.mode == GL_TRIANGLES)
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      o.triangles.push_back({p[k], p[k + 1], p[k + 2]});
  if (o.mode == GL_QUAD_STRIP)
    for (std::size_t k = 0; k + 3 < p.size(); k += 2) {
      o.triangles.push_back({p[k], p[k + 1], p[k + 3]});
      o.triangles.push_back({p[k], p[k + 3], p[k + 2]});
    }
}

double xy_area(const std::array<glm::vec3, 3>& t) {
  return ((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x)) / 2.0;
}

GLUnurbs* nurbs_tessellator() {
  GLUnurbs* n = gluNewNurbsRenderer();
  gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
  gluNurbsProperty(n, GLU_U_STEP, 16);
  gluNurbsProperty(n, GLU_V_STEP, 16);
  gluNurbsCallback(n, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(nurbs_begin));
  gluNurbsCallback(n, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(nurbs_vertex));
  gluNurbsCallback(n, GLU_NURBS_END, reinterpret_cast<_GLUfuncptr>(nurbs_end));
  nurbs_output = {};
  return n;
}

// A bicubic surface whose control points lie in the plane z = x + 2y lies in it; a patch that
// is the unit square (x = u, y = v) covers it, less what the trim loops cut out; the rational
// circle's points lie on it.
TEST(Glu, NurbsTessellationLiesOnTheSurfaceAndHonoursTheTrims) {
  Surface s(8, 8);
  GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  GLfloat net[4][4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const float x = static_cast<float>(i * i) / 9.0f, y = static_cast<float>(j) / 3.0f;
      net[i][j][0] = x;
      net[i][j][1] = y;
      net[i][j][2] = x + 2 * y;
    }
  GLUnurbs* n = nurbs_tessellator();
  gluBeginSurface(n);
  gluNurbsSurface(n, 8, knots, 8, knots, 12, 3, &net[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluEndSurface(n);
  ASSERT_GT(nurbs_output.triangles.size(), 100u);
  for (const auto& t : nurbs_output.triangles)
    for (const glm::vec3& p : t) EXPECT_NEAR(p.z, p.x + 2 * p.y, 1e-5);

  GLfloat linear[4] = {0, 0, 1, 1};
  GLfloat square[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
  GLfloat hole[4][2] = {{0.2f, 0.2f}, {0.3f, 0.8f}, {0.7f, 0.3f}, {0.2f, 0.2f}};  // clockwise
  nurbs_output = {};
  gluBeginSurface(n);
  gluNurbsSurface(n, 4, linear, 4, linear, 6, 3, &square[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
  gluBeginTrim(n);
  gluPwlCurve(n, 4, &hole[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(n);
  gluEndSurface(n);
  double area = 0;
  for (const auto& t : nurbs_output.triangles) {
    // (Counter-clockwise, or a sliver whose corners the callbacks' floats make one point.)
    EXPECT_GT(xy_area(t), -1e-9);
    area += xy_area(t);
    if (xy_area(t) < 1e-9) continue;
    // No triangle lies inside the hole.
    const glm::vec3 c = (t[0] + t[1] + t[2]) / 3.0f;
    const auto left = [&](int a, int b) {
      return (hole[b][0] - hole[a][0]) * (c.y - hole[a][1]) -
             (hole[b][1] - hole[a][1]) * (c.x - hole[a][0]);
    };
    EXPECT_FALSE(left(0, 1) < 0 && left(1, 2) < 0 && left(2, 0) < 0) << c.x << ", " << c.y;
  }
  const double hole_area = 0.5 * std::abs((0.3 - 0.2) * (0.3 - 0.2) - (0.8 - 0.2) * (0.7 - 0.2));
  EXPECT_NEAR(area, 1 - hole_area, 1e-5);

  // Three quarters of the circle of radius 2 in rational quadratic arcs.
  GLfloat arc[7][4];
  const float x[7] = {1, 1, 0, -1, -1, -1, 0}, y[7] = {0, 1, 1, 1, 0, -1, -1};
  for (int k = 0; k < 7; ++k) {
    const float w = k % 2 == 1 ? 0.70710678f : 1.0f;
    arc[k][0] = 2 * x[k] * w;
    arc[k][1] = 2 * y[k] * w;
    arc[k][2] = 0;
    arc[k][3] = w;
  }
  GLfloat arc_knots[10] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 3};
  nurbs_output = {};
  gluBeginCurve(n);
  gluNurbsCurve(n, 10, arc_knots, 4, &arc[0][0], 3, GL_MAP1_VERTEX_4);
  gluEndCurve(n);
  ASSERT_GT(nurbs_output.line_points.size(), 20u);
  for (const glm::vec3& p : nurbs_output.line_points) EXPECT_NEAR(glm::length(p), 2.0f, 1e-5);
  gluDeleteNurbsRenderer(n);
}

}  // namespace

namespace {

TEST(GlVertexArrays, ADrawPastABuffersEndIsAnErrorAndDrawsNothing) {
  Surface s(4, 4);
  const GLfloat corners[] = {-1, -1, 1, -1, 1, 1};  // one triangle: three vertices
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 6);  // vertices 3 to 5 lie past the end
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  const GLuint past[] = {0, 1, 7};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, past);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLuint elements = 0;
  glGenBuffers(1, &elements);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
  const GLushort two[] = {0, 1};
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof two, two, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);  // three indices of two
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glFinish();
  for (std::size_t i = 0; i < s.pixels.size(); i += 4) ASSERT_EQ(s.pixels[i], 0) << i;
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);  // within the buffer: drawn
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(s.pixel(3, 0)[0], 255);
}

TEST(GlVertexArrays, BuffersMapAndUpdateAsTheSpecSays) {
  Surface s(2, 2);
  GLuint b = 0;
  glGenBuffers(1, &b);
  EXPECT_FALSE(glIsBuffer(b));  // a name, not yet a buffer
  glBindBuffer(GL_ARRAY_BUFFER, b);
  EXPECT_TRUE(glIsBuffer(b));
  const std::uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  glBufferData(GL_ARRAY_BUFFER, 8, bytes, GL_DYNAMIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 6, 4, bytes);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  auto* p = static_cast<std::uint8_t*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  ASSERT_NE(p, nullptr);
  p[0] = 42;
  EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_TRUE(glUnmapBuffer(GL_ARRAY_BUFFER));
  EXPECT_FALSE(glUnmapBuffer(GL_ARRAY_BUFFER));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  std::uint8_t back[2] = {};
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 2, back);
  EXPECT_EQ(back[0], 42);
  EXPECT_EQ(back[1], 2);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBufferData(GL_ARRAY_BUFFER, 4, bytes, GL_STATIC_DRAW);  // nothing bound
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glBindBuffer(GL_TEXTURE_2D, b);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

}  // namespace

namespace {

// Where Mesa 22 departs from the spec (attrib_stack.c avoids those cases), the spec's answers.
TEST(GlAttribStack, EnableBitRestoresTheLightsEnables) {
  Surface s(2, 2);
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_CLIP_PLANE2);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_LIGHT0));
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
  EXPECT_FALSE(glIsEnabled(GL_CLIP_PLANE2));
}

TEST(GlAttribStack, CurrentBitRestoresTheColourAfterALightingPop) {
  Surface s(2, 2);
  glColor3f(1, 0, 0);
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glEnable(GL_LIGHT0);
  glPopAttrib();
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glColor3f(0, 0, 1);
  glPopAttrib();
  GLfloat color[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[2], 0.0f);
}

TEST(GlAttribStack, OverflowAndUnderflowChangeNothing) {
  Surface s(2, 2);
  GLint depth = 0;
  glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &depth);
  for (GLint i = 0; i < depth; ++i) glPushAttrib(GL_LINE_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glLineWidth(3);
  glPushAttrib(GL_LINE_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  for (GLint i = 0; i < depth; ++i) glPopAttrib();
  glPopAttrib();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  GLfloat width = 0;
  glGetFloatv(GL_LINE_WIDTH, &width);
  EXPECT_EQ(width, 1.0f);
  glPopClientAttrib();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
}

}  // namespace

namespace {

// One point per pixel of a row of `width` pixels, drawn at pixel x's centre.
void point_at(int x) {
  glVertex2f(static_cast<float>(x) + 0.5f, 0.5f);
}
void row_projection(int width) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}
// Pixel x's red, green and blue.
std::array<int, 3> rgb(const Surface& s, int x) {
  const std::uint8_t* p = s.pixel(x, 0);
  return {p[0], p[1], p[2]};
}
using Rgb = std::array<int, 3>;

// Immediate mode keeps of each attribute only what varies within a primitive
// (immediate_vertices.hpp): the vertices before a change keep the value they were made with,
// those after take the new one, and a later primitive starts from the current values again.
TEST(GlImmediate, AnAttributeChangedMidPrimitiveReachesOnlyTheVerticesAfterIt) {
  Surface s(8, 1);
  row_projection(8);
  glEnable(GL_COLOR_SUM);
  glColor3f(1, 0, 0);
  glBegin(GL_POINTS);
  point_at(0);
  point_at(1);
  glColor3f(0, 1, 0);
  point_at(2);
  glSecondaryColor3f(0, 0, 1);
  point_at(3);
  glColor3f(1, 0, 0);
  point_at(4);
  glEnd();
  glBegin(GL_POINTS);
  point_at(5);
  glEnd();
  glFinish();
  EXPECT_EQ(rgb(s, 0), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(s, 1), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(s, 2), (Rgb{0, 255, 0}));
  EXPECT_EQ(rgb(s, 3), (Rgb{0, 255, 255}));
  EXPECT_EQ(rgb(s, 4), (Rgb{255, 0, 255}));
  EXPECT_EQ(rgb(s, 5), (Rgb{255, 0, 255}));
  EXPECT_EQ(rgb(s, 6), (Rgb{0, 0, 0}));
}

TEST(GlImmediate, ArrayElementsAndMaterialsVaryFromWhereTheyAreGiven) {
  Surface s(8, 1);
  row_projection(8);
  // glArrayElement: the element's colour for its vertex, and current after it.
  const GLfloat positions[] = {1.5f, 0.5f, 2.5f, 0.5f, 4.5f, 0.5f};
  const GLubyte colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glColor3f(1, 1, 1);
  glBegin(GL_POINTS);
  point_at(0);
  glArrayElement(0);
  glArrayElement(1);
  point_at(3);
  glArrayElement(2);
  glEnd();
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  // glMaterial between glBegin and glEnd: lit by the scene's ambient light alone.
  glEnable(GL_LIGHTING);
  const GLfloat white[] = {1, 1, 1, 1}, red[] = {1, 0, 0, 1}, green[] = {0, 1, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, red);
  glBegin(GL_POINTS);
  point_at(5);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, green);
  point_at(6);
  glEnd();
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(rgb(s, 0), (Rgb{255, 255, 255}));
  EXPECT_EQ(rgb(s, 1), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(s, 2), (Rgb{0, 255, 0}));
  EXPECT_EQ(rgb(s, 3), (Rgb{0, 255, 0}));
  EXPECT_EQ(rgb(s, 4), (Rgb{0, 0, 255}));
  EXPECT_EQ(rgb(s, 5), (Rgb{255, 0, 0}));
  EXPECT_EQ(rgb(s, 6), (Rgb{0, 255, 0}));
}

}  // namespace
