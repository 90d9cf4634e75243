// Texture objects (GL 1.5 §3.8.12): each target's images — mipmap levels, six faces for a cube
// map — with the parameters glTexParameter sets, and the names glGenTextures hands out.
//
// GL lets a program specify any level in any order, of any size and format; only a complete
// texture (§3.8.10: the levels from the base level on, each half the one before, all of one
// format) is sampled, and an incomplete one leaves its unit as if texturing were off. So the
// object keeps the levels as GL has them, and builds the pipeline::Texture a draw samples from
// them when it is first needed after a change (pipeline_texture()).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"

namespace facet::gl {

// The four texture targets of GL 1.5, as indices (a unit's enables and bindings).
enum class TextureTargetIndex : std::uint8_t { k1d, k2d, k3d, kCubeMap };
inline constexpr int kTextureTargets = 4;

// The per-object parameters of GL 1.5 table 6.17 (glTexParameter), GL's enums as given.
struct TextureParameters {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  glm::vec4 border_color{0, 0, 0, 0};
  float min_lod = -1000, max_lod = 1000;
  float lod_bias = 0;  // GL 1.4's per-object bias, added to the unit's
  GLint base_level = 0, max_level = 1000;
  float priority = 1;
  bool generate_mipmap = false;
  // A depth texture's (GL 1.4 §3.8.4): the comparison, and how the result reads.
  GLenum compare_mode = GL_NONE, compare_func = GL_LEQUAL, depth_mode = GL_LUMINANCE;
};

// One image of an object: a level of a face, as glTexImage gave it.
struct TextureImage {
  GLint internal_format = 0;  // as the program named it (glGetTexLevelParameter)
  pipeline::TextureFormat format = pipeline::TextureFormat::kRgba8;  // how Facet keeps it
  int bits[4] = {8, 8, 8, 8};  // the precision of r, g, b, a the format keeps
  // A depth texture's bits (GL_DEPTH_COMPONENT*: the depth in r, g and b), else 0.
  int depth_bits = 0;
  // A floating-point format's bits (GL_RGBA16F: 16, GL_RGBA32F: 32), else 0; its texels are
  // not clamped.
  int float_bits = 0;
  pipeline::TextureLevel texels;  // already at the format's precision
};

// An RGBA colour as a texel of the image's format, at its precision: its base format's
// components (luminance and intensity from red; absent colour 0, absent alpha 1), each
// rounded to the format's bits (a depth truncated, as Mesa packs depths).
glm::vec4 texel_of(const TextureImage& image, const glm::vec4& rgba);

class TextureObject {
 public:
  explicit TextureObject(TextureTargetIndex target) noexcept : target_(target) {}

  TextureTargetIndex target() const noexcept { return target_; }
  TextureParameters parameters;

  // The image of `level` of `face` (0 but for cube maps), or null.
  const TextureImage* image(int level, int face = 0) const noexcept;
  // Sets (replaces) an image. Level 0's size and format are the object's.
  void set_image(int level, int face, TextureImage image);
  // The image to update in place (glTexSubImage, glCopyTexSubImage); null when absent.
  TextureImage* image_for_update(int level, int face = 0) noexcept;
  // After a change to the images or to a parameter that decides completeness.
  void changed() noexcept {
    built_.reset();
    ++version_;
  }
  // Counts the changes (a framebuffer drawing into an image reloads it when this moved on).
  std::uint64_t version() const noexcept { return version_; }

  // Whether sampling with the current parameters reads a complete texture (§3.8.10): the base
  // level exists; with a mipmapped minification filter every level to min(max level, the
  // chain's last) follows it, each its predecessor's size halved, of the same format; a cube
  // map's faces are square, of one size and format.
  bool complete() const { return complete(parameters); }
  // The same under other sampling parameters (a sampler object's, Context::sampling).
  bool complete(const TextureParameters& p) const;
  // The texture as the pipeline samples it: the chain from the base level as far as it runs
  // unbroken to the maximum level (built after a change), whatever the filter (a sampler
  // object's may mipmap where the texture's does not). Only for a complete texture.
  const pipeline::Texture& pipeline_texture() const;
  // The sampler the parameters give (filters, wraps, border colour, LOD range, bias and levels,
  // a depth texture's comparison).
  pipeline::Sampler sampler() const { return sampler(parameters); }
  pipeline::Sampler sampler(const TextureParameters& p) const;
  // For a depth texture, the format GL_DEPTH_TEXTURE_MODE reads it as; else nullopt.
  std::optional<pipeline::TextureFormat> depth_as() const;

  // GL_GENERATE_MIPMAP: levels base + 1 on regenerated from the base level.
  void generate_mipmaps();

 private:
  int faces() const noexcept { return target_ == TextureTargetIndex::kCubeMap ? 6 : 1; }

  TextureTargetIndex target_;
  std::array<std::vector<std::optional<TextureImage>>, 6> images_;
  mutable std::optional<pipeline::Texture> built_;
  std::uint64_t version_ = 0;
};

// The names in use and their objects, and each target's default texture (name 0).
class TextureObjects {
 public:
  TextureObjects();

  void generate(GLsizei n, GLuint* names);
  // The object `name` names for `target`, made at its first bind; null when the name is
  // bound to another target already (GL_INVALID_OPERATION).
  std::shared_ptr<TextureObject> bind(TextureTargetIndex target, GLuint name);
  // The object of `name` on `target` (0: the default), or null.
  TextureObject* find(TextureTargetIndex target, GLuint name) const;
  bool exists(GLuint name) const;  // glIsTexture: a name bound at least once
  void remove(GLuint name) { objects_.erase(name); }
  std::shared_ptr<TextureObject> object(GLuint name) const;
  // The proxy of a target (GL_PROXY_TEXTURE_2D ...): images without texels, for queries.
  TextureObject& proxy(TextureTargetIndex target) {
    return *proxies_[static_cast<std::size_t>(target)];
  }

 private:
  std::map<GLuint, std::shared_ptr<TextureObject>> objects_;  // null: reserved, not yet bound
  std::array<std::shared_ptr<TextureObject>, kTextureTargets> defaults_, proxies_;
  GLuint next_ = 1;
};

// GL's texture target enum for an index, and the index of a target enum (nullopt: none).
GLenum target_enum(TextureTargetIndex target) noexcept;
std::optional<TextureTargetIndex> target_index(GLenum target) noexcept;

}  // namespace facet::gl
