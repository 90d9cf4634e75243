// The built-in shaders with textures: Gouraud and flat shading with a MODULATE texture against
// Mesa's fixed-function lighting and texturing (within 2/255 per channel on at least 99% of the
// covered pixels, as the untextured shaders, with llvmpipe's LOD logarithm), and the Phong and
// unlit shaders by exact properties.
#include "facet/shading/textured_shaders.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/shading/procedural_textures.hpp"
#include "facet/shading/texture_mapping.hpp"
#include "support/lit_scenes.hpp"

namespace facet::shading {
namespace {

using testing::agreement;
using testing::kSize;

pipeline::Framebuffer framebuffer() {
  pipeline::Framebuffer fb(kSize, kSize,
                           pipeline::FramebufferFormat{.depth = pipeline::DepthFormat::kD24});
  fb.clear_color({0, 0, 0, 1});
  return fb;
}

// The sphere and floor with sphere-mapped coordinates, the checkerboard repeated 4 times.
geom::Mesh textured_scene() {
  const geom::Mesh mesh = testing::sphere_and_floor();
  TextureMapping m =
      fit_mapping(IntermediateSurface::kSphere, SecondMapping::kCentroid, mesh.bounds());
  m.axis = {0, 0, 1};  // the sphere's poles
  m.seam = {0, 1, 0};  // behind it, seen from the camera
  geom::Mesh out = with_texture_coordinates(mesh, m);
  for (glm::vec2& st : out.texcoords) st *= 4.0f;
  return out;
}

pipeline::TextureUnit checker_unit(const pipeline::Texture& t) {
  pipeline::TextureUnit unit;
  unit.texture = &t;
  unit.sampler.min_filter = pipeline::TextureFilter::kLinearMipmapLinear;
  unit.sampler.lod_log2 = pipeline::LodLog2::kPiecewiseLinear;
  return unit;
}

TEST(TexturedShaders, GouraudAndFlatModulateMatchMesa) {
  const geom::Mesh mesh = textured_scene();
  const pipeline::Texture board = checkerboard_texture({.dark = {0.2f, 0.3f, 0.9f}});
  const pipeline::TextureUnit unit = checker_unit(board);
  const reference::OsmesaTexturing mesa_unit{&board, unit.sampler, unit.function, unit.env_color};
  for (const testing::Case& c : testing::cases())
    for (ShadingMode mode : {ShadingMode::kGouraud, ShadingMode::kFlat}) {
      const LitUniforms u = testing::uniforms_for(c);
      pipeline::Framebuffer fb = framebuffer();
      pipeline::Renderer r(2);
      r.state().depth_test = true;
      draw_textured(r, fb, mesh, {&unit, 1}, LitProgram(u), mode);
      reference::OsmesaLitScene scene = testing::mesa_scene(mesh, u, mode == ShadingMode::kFlat);
      scene.texcoords = mesh.texcoords;
      scene.texture = &mesa_unit;
      const ImageRgba8 mesa = reference::osmesa_lit(kSize, kSize, scene, {0, 0, 0, 1});
      int covered = 0;
      EXPECT_GE(agreement(fb.color(), mesa, 2, &covered), 0.99)
          << "mode " << static_cast<int>(mode);
      EXPECT_GT(covered, kSize * kSize / 4);
    }
}

TEST(TexturedShaders, AWhiteModulateTextureChangesNothing) {
  const geom::Mesh mesh = textured_scene();
  const pipeline::Texture white = checkerboard_texture({.size = 4, .dark = {1, 1, 1}});
  const pipeline::TextureUnit unit = checker_unit(white);
  const LitUniforms u = testing::uniforms_for(testing::cases()[1]);
  const LitProgram program(u);
  for (ShadingMode mode : {ShadingMode::kGouraud, ShadingMode::kPhong}) {
    pipeline::Framebuffer plain = framebuffer(), textured = framebuffer();
    pipeline::Renderer r(2);
    r.state().depth_test = true;
    draw_lit(r, plain, mesh, program, mode);
    draw_textured(r, textured, mesh, {&unit, 1}, program, mode);
    EXPECT_TRUE(plain.color().pixels().size() == textured.color().pixels().size() &&
                std::equal(plain.color().pixels().begin(), plain.color().pixels().end(),
                           textured.color().pixels().begin()))
        << "mode " << static_cast<int>(mode);
  }
}

TEST(TexturedShaders, PhongModulatesTheLitColourByTheTexel) {
  // REPLACE gives the texture alone; MODULATE the product of the lit colour and that texture.
  const geom::Mesh mesh = textured_scene();
  const pipeline::Texture board = checkerboard_texture({.dark = {0.5f, 0.25f, 1}});
  pipeline::TextureUnit modulate = checker_unit(board), replace = modulate;
  replace.function = pipeline::TextureFunction::kReplace;
  const LitProgram program(testing::uniforms_for(testing::cases()[0]));
  pipeline::Framebuffer lit = framebuffer(), texels = framebuffer(), both = framebuffer();
  pipeline::Renderer r(2);
  r.state().depth_test = true;
  draw_lit(r, lit, mesh, program, ShadingMode::kPhong);
  draw_textured(r, texels, mesh, {&replace, 1}, program, ShadingMode::kPhong);
  draw_textured(r, both, mesh, {&modulate, 1}, program, ShadingMode::kPhong);
  int checked = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Rgba8 a = lit.color().at(x, y), b = texels.color().at(x, y), c = both.color().at(x, y);
      const int channels[3][3] = {{a.r, b.r, c.r}, {a.g, b.g, c.g}, {a.b, b.b, c.b}};
      // Each image is rounded to 8 bits: the two factors by up to ½ each (≤ 1 in the product)
      // and the product itself by ½.
      for (const auto& ch : channels) {
        EXPECT_NEAR(ch[2], ch[0] * ch[1] / 255.0, 1.51) << x << "," << y;
        ++checked;
      }
    }
  EXPECT_EQ(checked, kSize * kSize * 3);
}

TEST(TexturedShaders, UnlitNearestMapsTexelsToPixels) {
  // A screen-filling quad whose coordinates put one texel on each pixel: REPLACE copies the
  // texture; a second unit modulating by a constant grey halves it.
  const pipeline::Texture board = checkerboard_texture({.size = kSize, .square = 3});
  pipeline::TextureUnit unit;
  unit.texture = &board;
  unit.sampler.min_filter = unit.sampler.mag_filter = pipeline::TextureFilter::kNearest;
  unit.function = pipeline::TextureFunction::kReplace;
  geom::Mesh quad;
  quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  pipeline::Framebuffer fb = framebuffer();
  pipeline::Renderer r(2);
  draw_textured_unlit(r, fb, quad, {&unit, 1}, glm::mat4(1), glm::mat4(1), glm::vec4(1), {});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::uint8_t want = board.level(0).at(x, y).r > 0.5f ? 255 : 0;
      ASSERT_EQ(fb.color().at(x, y).r, want) << x << "," << y;
    }
  const std::uint8_t grey_texel[] = {128};
  pipeline::Texture grey(pipeline::TextureTarget::k2d, pipeline::TextureFormat::kL8);
  grey.set_image(0, 1, 1, 1, std::span<const std::uint8_t>(grey_texel));
  pipeline::TextureUnit second;
  second.texture = &grey;
  const pipeline::TextureUnit units[] = {unit, second};
  draw_textured_unlit(r, fb, quad, units, glm::mat4(1), glm::mat4(1), glm::vec4(1), {});
  for (int y = 0; y < kSize; y += 7)
    for (int x = 0; x < kSize; x += 5) {
      const int want = board.level(0).at(x, y).r > 0.5f ? 128 : 0;
      ASSERT_EQ(fb.color().at(x, y).g, want) << x << "," << y;
    }
}

TEST(TexturedShaders, RefuseMeshesWithoutCoordinates) {
  const geom::Mesh mesh = testing::sphere_and_floor();
  const pipeline::Texture board = checkerboard_texture();
  const pipeline::TextureUnit unit = checker_unit(board);
  pipeline::Framebuffer fb = framebuffer();
  pipeline::Renderer r(0);
  EXPECT_THROW(
      draw_textured(r, fb, mesh, {&unit, 1}, LitProgram(testing::uniforms_for(testing::cases()[0])),
                    ShadingMode::kGouraud),
      Error);
}

}  // namespace
}  // namespace facet::shading
