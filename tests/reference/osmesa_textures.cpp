// Texturing through OSMesa: Facet's texture objects uploaded level by level and drawn with GL's
// fixed-function texture environment.
#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

#include "facet/core/error.hpp"
#include "reference/osmesa_reference.hpp"

namespace facet::reference {

namespace {

using pipeline::CubeFace;
using pipeline::TextureFilter;
using pipeline::TextureFormat;
using pipeline::TextureTarget;
using pipeline::TextureWrap;

GLenum target_of(TextureTarget t) {
  switch (t) {
    case TextureTarget::k1d:
      return GL_TEXTURE_1D;
    case TextureTarget::k3d:
      return GL_TEXTURE_3D;
    case TextureTarget::kCubeMap:
      return GL_TEXTURE_CUBE_MAP;
    case TextureTarget::k2d:
      break;
  }
  return GL_TEXTURE_2D;
}

GLenum filter_of(TextureFilter f) {
  switch (f) {
    case TextureFilter::kNearest:
      return GL_NEAREST;
    case TextureFilter::kLinear:
      return GL_LINEAR;
    case TextureFilter::kNearestMipmapNearest:
      return GL_NEAREST_MIPMAP_NEAREST;
    case TextureFilter::kLinearMipmapNearest:
      return GL_LINEAR_MIPMAP_NEAREST;
    case TextureFilter::kNearestMipmapLinear:
      return GL_NEAREST_MIPMAP_LINEAR;
    case TextureFilter::kLinearMipmapLinear:
      return GL_LINEAR_MIPMAP_LINEAR;
  }
  return GL_NEAREST;
}

GLenum wrap_of(TextureWrap w) {
  switch (w) {
    case TextureWrap::kRepeat:
      return GL_REPEAT;
    case TextureWrap::kMirroredRepeat:
      return GL_MIRRORED_REPEAT;
    case TextureWrap::kClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case TextureWrap::kClampToBorder:
      return GL_CLAMP_TO_BORDER;
    case TextureWrap::kClamp:
      return GL_CLAMP;
  }
  return GL_REPEAT;
}

GLenum internal_format_of(TextureFormat f) {
  switch (f) {
    case TextureFormat::kRgb8:
      return GL_RGB8;
    case TextureFormat::kL8:
      return GL_LUMINANCE8;
    case TextureFormat::kLa8:
      return GL_LUMINANCE8_ALPHA8;
    case TextureFormat::kA8:
      return GL_ALPHA8;
    case TextureFormat::kI8:
      return GL_INTENSITY8;
    case TextureFormat::kRgba32f:
      return GL_RGBA32F;
    case TextureFormat::kRgba8:
      break;
  }
  return GL_RGBA8;
}

GLenum function_of(pipeline::TextureFunction f) {
  switch (f) {
    case pipeline::TextureFunction::kDecal:
      return GL_DECAL;
    case pipeline::TextureFunction::kBlend:
      return GL_BLEND;
    case pipeline::TextureFunction::kReplace:
      return GL_REPLACE;
    case pipeline::TextureFunction::kAdd:
      return GL_ADD;
    case pipeline::TextureFunction::kModulate:
      break;
  }
  return GL_MODULATE;
}

// Facet's stored texels as GL_RGBA floats: exact for the 8-bit formats, whose values are k/255.
void upload(const pipeline::Texture& texture) {
  const GLenum target = target_of(texture.target());
  const GLenum internal = internal_format_of(texture.format());
  const int faces = texture.target() == TextureTarget::kCubeMap ? pipeline::kCubeFaces : 1;
  for (int f = 0; f < faces; ++f) {
    const auto face = static_cast<CubeFace>(f);
    for (int k = 0; k < texture.level_count(face); ++k) {
      const pipeline::TextureLevel& level = texture.level(k, face);
      const float* data = &level.texels[0][0];
      switch (texture.target()) {
        case TextureTarget::k1d:
          glTexImage1D(target, k, static_cast<GLint>(internal), level.width, 0, GL_RGBA, GL_FLOAT,
                       data);
          break;
        case TextureTarget::k2d:
          glTexImage2D(target, k, static_cast<GLint>(internal), level.width, level.height, 0,
                       GL_RGBA, GL_FLOAT, data);
          break;
        case TextureTarget::kCubeMap:
          glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), k,
                       static_cast<GLint>(internal), level.width, level.height, 0, GL_RGBA,
                       GL_FLOAT, data);
          break;
        case TextureTarget::k3d:
          glTexImage3D(target, k, static_cast<GLint>(internal), level.width, level.height,
                       level.depth, 0, GL_RGBA, GL_FLOAT, data);
          break;
      }
    }
  }
}

}  // namespace

unsigned bind_osmesa_texture(const OsmesaTexturing& t) {
  if (t.texture == nullptr) throw Error(ErrorKind::kInvalidArgument, "osmesa: no texture");
  const GLenum target = target_of(t.texture->target());
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(target, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  upload(*t.texture);
  const pipeline::Sampler& s = t.sampler;
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter_of(s.min_filter)));
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter_of(s.mag_filter)));
  glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap_of(s.wrap_s)));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap_of(s.wrap_t)));
  glTexParameteri(target, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap_of(s.wrap_r)));
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, &s.border_color[0]);
  glTexParameterf(target, GL_TEXTURE_LOD_BIAS, s.lod_bias);
  glTexParameterf(target, GL_TEXTURE_MIN_LOD, s.min_lod);
  glTexParameterf(target, GL_TEXTURE_MAX_LOD, s.max_lod);
  glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, s.base_level);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, s.max_level);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(function_of(t.function)));
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &t.env_color[0]);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glEnable(target);
  return name;
}

ImageRgba8 osmesa_textured(int width, int height, std::span<const OsmesaTexturedVertex> v,
                           const OsmesaTexturing& t, glm::vec4 clear_color) {
  if (t.texture == nullptr) throw Error(ErrorKind::kInvalidArgument, "osmesa: no texture");
  return render_in_osmesa(width, height, [&] {
    glClearColor(clear_color.r, clear_color.g, clear_color.b, clear_color.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint name = bind_osmesa_texture(t);
    if (!v.empty()) {
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      glVertexPointer(4, GL_FLOAT, sizeof(OsmesaTexturedVertex), &v[0].position);
      glTexCoordPointer(4, GL_FLOAT, sizeof(OsmesaTexturedVertex), &v[0].texcoord);
      glColorPointer(4, GL_FLOAT, sizeof(OsmesaTexturedVertex), &v[0].color);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    }
    glDeleteTextures(1, &name);
  });
}

std::vector<pipeline::TextureLevel> osmesa_generated_mipmaps(const pipeline::Texture& texture) {
  if (texture.target() != TextureTarget::k2d || texture.level_count() == 0)
    throw Error(ErrorKind::kInvalidArgument, "osmesa: mipmaps of a 2D texture's level 0 only");
  std::vector<pipeline::TextureLevel> levels;
  render_in_osmesa(1, 1, [&] {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    const pipeline::TextureLevel& base = texture.level(0);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format_of(texture.format())),
                 base.width, base.height, 0, GL_RGBA, GL_FLOAT, &base.texels[0][0]);
    for (int k = 0; k < texture.full_chain_length(); ++k) {
      pipeline::TextureLevel level;
      level.width = std::max(1, base.width >> k);
      level.height = std::max(1, base.height >> k);
      level.depth = 1;
      level.texels.resize(static_cast<std::size_t>(level.width) * level.height);
      glGetTexImage(GL_TEXTURE_2D, k, GL_RGBA, GL_FLOAT, &level.texels[0][0]);
      levels.push_back(std::move(level));
    }
    glDeleteTextures(1, &name);
  });
  return levels;
}

}  // namespace facet::reference
