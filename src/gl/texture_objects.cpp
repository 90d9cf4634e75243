// Texture objects: their images, completeness, the pipeline texture and sampler they give, and
// the names.
#include "facet/gl/texture_objects.hpp"

#include <algorithm>
#include <bit>
#include <vector>

#include "entry.hpp"
#include "enums.hpp"

namespace facet::gl {

GLenum target_enum(TextureTargetIndex target) noexcept {
  switch (target) {
    case TextureTargetIndex::k1d:
      return GL_TEXTURE_1D;
    case TextureTargetIndex::k2d:
      return GL_TEXTURE_2D;
    case TextureTargetIndex::k3d:
      return GL_TEXTURE_3D;
    case TextureTargetIndex::kCubeMap:
      return GL_TEXTURE_CUBE_MAP;
  }
  return GL_TEXTURE_2D;
}

std::optional<TextureTargetIndex> target_index(GLenum target) noexcept {
  switch (target) {
    case GL_TEXTURE_1D:
      return TextureTargetIndex::k1d;
    case GL_TEXTURE_2D:
      return TextureTargetIndex::k2d;
    case GL_TEXTURE_3D:
      return TextureTargetIndex::k3d;
    case GL_TEXTURE_CUBE_MAP:
      return TextureTargetIndex::kCubeMap;
    default:
      return std::nullopt;
  }
}

namespace {

bool mipmapped(GLenum min_filter) noexcept {
  return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}

pipeline::TextureTarget pipeline_target(TextureTargetIndex t) noexcept {
  switch (t) {
    case TextureTargetIndex::k1d:
      return pipeline::TextureTarget::k1d;
    case TextureTargetIndex::k3d:
      return pipeline::TextureTarget::k3d;
    case TextureTargetIndex::kCubeMap:
      return pipeline::TextureTarget::kCubeMap;
    case TextureTargetIndex::k2d:
      break;
  }
  return pipeline::TextureTarget::k2d;
}

pipeline::TextureFilter filter_of(GLenum f) noexcept {
  using pipeline::TextureFilter;
  switch (f) {
    case GL_NEAREST:
      return TextureFilter::kNearest;
    case GL_LINEAR:
      return TextureFilter::kLinear;
    case GL_NEAREST_MIPMAP_NEAREST:
      return TextureFilter::kNearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return TextureFilter::kLinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::kNearestMipmapLinear;
    default:
      return TextureFilter::kLinearMipmapLinear;
  }
}

pipeline::TextureWrap wrap_of(GLenum w) noexcept {
  using pipeline::TextureWrap;
  switch (w) {
    case GL_CLAMP:
      return TextureWrap::kClamp;
    case GL_CLAMP_TO_EDGE:
      return TextureWrap::kClampToEdge;
    case GL_CLAMP_TO_BORDER:
      return TextureWrap::kClampToBorder;
    case GL_MIRRORED_REPEAT:
      return TextureWrap::kMirroredRepeat;
    default:
      return TextureWrap::kRepeat;
  }
}

// The size level `l` of a chain has, from its base of `base` texels (GL 1.5 (3.17)).
int halved(int base, int l) noexcept {
  return std::max(1, base >> l);
}

}  // namespace

const TextureImage* TextureObject::image(int level, int face) const noexcept {
  const auto& chain = images_[static_cast<std::size_t>(face)];
  if (level < 0 || level >= static_cast<int>(chain.size())) return nullptr;
  const auto& image = chain[static_cast<std::size_t>(level)];
  return image ? &*image : nullptr;
}

TextureImage* TextureObject::image_for_update(int level, int face) noexcept {
  auto& chain = images_[static_cast<std::size_t>(face)];
  if (level < 0 || level >= static_cast<int>(chain.size())) return nullptr;
  auto& image = chain[static_cast<std::size_t>(level)];
  changed();
  return image ? &*image : nullptr;
}

void TextureObject::set_image(int level, int face, TextureImage image) {
  auto& chain = images_[static_cast<std::size_t>(face)];
  if (static_cast<int>(chain.size()) <= level) chain.resize(static_cast<std::size_t>(level) + 1);
  chain[static_cast<std::size_t>(level)] = std::move(image);
  changed();
}

bool TextureObject::complete(const TextureParameters& p) const {
  const int base = p.base_level;
  if (base < 0 || p.max_level < base) return false;
  const TextureImage* first = image(base);
  if (first == nullptr) return false;
  const pipeline::TextureLevel& b = first->texels;
  for (int f = 0; f < faces(); ++f) {
    const TextureImage* face = image(base, f);
    if (face == nullptr || face->format != first->format) return false;
    if (faces() > 1 && (face->texels.width != b.width || face->texels.height != b.width))
      return false;
  }
  if (!mipmapped(p.min_filter)) return true;
  const int largest = std::max({b.width, b.height, b.depth});
  const int chain = static_cast<int>(std::bit_width(static_cast<unsigned>(largest)));
  const int last = std::min(base + chain - 1, p.max_level);
  for (int l = base + 1; l <= last; ++l) {
    for (int f = 0; f < faces(); ++f) {
      const TextureImage* i = image(l, f);
      if (i == nullptr || i->format != first->format) return false;
      const int k = l - base;
      if (i->texels.width != halved(b.width, k) || i->texels.height != halved(b.height, k) ||
          i->texels.depth != halved(b.depth, k))
        return false;
    }
  }
  return true;
}

const pipeline::Texture& TextureObject::pipeline_texture() const {
  if (built_) return *built_;
  // The chain from the base level (the pipeline's level 0) while it runs unbroken: what a
  // complete texture samples (sampler() sets the levels relative to it).
  const int base = parameters.base_level;
  const TextureImage* first = image(base);
  pipeline::Texture t(pipeline_target(target_), first->format);
  const int last = parameters.max_level;
  for (int f = 0; f < faces(); ++f) {
    for (int l = base; l <= last; ++l) {
      const TextureImage* i = image(l, f);
      if (i == nullptr || i->format != first->format) break;
      const int k = l - base;
      const pipeline::TextureLevel& b = first->texels;
      if (k > 0 &&
          (i->texels.width != halved(b.width, k) || i->texels.height != halved(b.height, k) ||
           i->texels.depth != halved(b.depth, k) || k >= t.full_chain_length()))
        break;
      t.set_level(k, i->texels, static_cast<pipeline::CubeFace>(f));
    }
  }
  built_.emplace(std::move(t));
  return *built_;
}

pipeline::Sampler TextureObject::sampler(const TextureParameters& p) const {
  pipeline::Sampler s;
  s.min_filter = filter_of(p.min_filter);
  s.mag_filter = filter_of(p.mag_filter);
  s.wrap_s = wrap_of(p.wrap_s);
  s.wrap_t = wrap_of(p.wrap_t);
  s.wrap_r = wrap_of(p.wrap_r);
  s.border_color = glm::clamp(p.border_color, 0.0f, 1.0f);
  s.min_lod = p.min_lod;
  s.max_lod = p.max_lod;
  s.lod_bias = p.lod_bias;
  // The pipeline texture starts at the base level.
  s.base_level = 0;
  s.max_level = std::max(0, p.max_level - p.base_level);
  // Mesa's llvmpipe takes λ's logarithm from the float's bits.
  s.lod_log2 = pipeline::LodLog2::kPiecewiseLinear;
  if (depth_as() && p.compare_mode == GL_COMPARE_R_TO_TEXTURE)
    s.compare = compare_func(p.compare_func);
  return s;
}

std::optional<pipeline::TextureFormat> TextureObject::depth_as() const {
  const TextureImage* base = image(parameters.base_level);
  if (base == nullptr || base->depth_bits == 0) return std::nullopt;
  switch (parameters.depth_mode) {
    case GL_INTENSITY:
      return pipeline::TextureFormat::kI8;
    case GL_ALPHA:
      return pipeline::TextureFormat::kA8;
    default:
      return pipeline::TextureFormat::kL8;
  }
}

void TextureObject::generate_mipmaps() {
  const int base = parameters.base_level;
  for (int f = 0; f < faces(); ++f) {
    const TextureImage* first = image(base, f);
    if (first == nullptr) continue;
    pipeline::Texture t(pipeline_target(target_) == pipeline::TextureTarget::kCubeMap
                            ? pipeline::TextureTarget::k2d
                            : pipeline_target(target_),
                        first->format);
    t.set_level(0, first->texels);
    t.generate_mipmaps();
    const TextureImage pattern = *first;
    for (int k = 1; k < t.level_count() && base + k <= parameters.max_level; ++k) {
      TextureImage i = pattern;
      i.texels = t.level(k);
      set_image(base + k, f, std::move(i));
    }
  }
  changed();
}

TextureObjects::TextureObjects() {
  for (int t = 0; t < kTextureTargets; ++t) {
    const auto target = static_cast<TextureTargetIndex>(t);
    defaults_[static_cast<std::size_t>(t)] = std::make_shared<TextureObject>(target);
    proxies_[static_cast<std::size_t>(t)] = std::make_shared<TextureObject>(target);
  }
}

void TextureObjects::generate(GLsizei n, GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    while (objects_.contains(next_) || next_ == 0) ++next_;
    objects_.emplace(next_, nullptr);
    names[i] = next_++;
  }
}

std::shared_ptr<TextureObject> TextureObjects::bind(TextureTargetIndex target, GLuint name) {
  if (name == 0) return defaults_[static_cast<std::size_t>(target)];
  auto& slot = objects_[name];
  if (!slot) slot = std::make_shared<TextureObject>(target);
  if (slot->target() != target) return nullptr;
  return slot;
}

TextureObject* TextureObjects::find(TextureTargetIndex target, GLuint name) const {
  if (name == 0) return defaults_[static_cast<std::size_t>(target)].get();
  const auto it = objects_.find(name);
  if (it == objects_.end() || !it->second || it->second->target() != target) return nullptr;
  return it->second.get();
}

bool TextureObjects::exists(GLuint name) const {
  const auto it = objects_.find(name);
  return it != objects_.end() && it->second != nullptr;
}

std::shared_ptr<TextureObject> TextureObjects::object(GLuint name) const {
  const auto it = objects_.find(name);
  return it == objects_.end() ? nullptr : it->second;
}

}  // namespace facet::gl

// --- the entry points ---

namespace facet::gl {
namespace {

void bind_texture(Context& c, GLenum target, GLuint name) {
  const auto t = target_index(target);
  if (!t) return c.invalid_enum("target", target);
  if (!c.textures.bind(*t, name))
    return c.error(GL_INVALID_OPERATION, "the texture was first bound to another target");
  c.texture.active_unit().bound[static_cast<std::size_t>(*t)] = name;
}

void delete_textures(Context& c, GLsizei n, const GLuint* names) {
  if (n < 0) return c.error(GL_INVALID_VALUE, "the count is negative");
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (name == 0) continue;
    // A deleted texture that is bound reverts its bindings to the default (GL 1.5 §3.8.12),
    // and is detached from the bound framebuffer objects (GL 3.0 §4.4.2).
    for (TextureUnitState& unit : c.texture.units)
      for (GLuint& b : unit.bound)
        if (b == name) b = 0;
    c.store_written_target();
    const std::shared_ptr<TextureObject> object = c.textures.object(name);
    auto& fbos = c.framebuffer_objects;
    for (FramebufferObject* fbo : {fbos.draw(), fbos.read()}) {
      if (fbo == nullptr || object == nullptr) continue;
      for (Attachment* a : {&fbo->depth, &fbo->stencil})
        if (a->texture == object) *a = Attachment{};
      for (Attachment& a : fbo->colors)
        if (a.texture == object) a = Attachment{};
    }
    c.textures.remove(name);
  }
}

}  // namespace
}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glGenTextures(GLsizei n, GLuint* textures) {
  entry::immediate("glGenTextures", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "the count is negative");
    c.textures.generate(n, textures);
  });
}

void glDeleteTextures(GLsizei n, const GLuint* textures) {
  entry::immediate("glDeleteTextures", [=](Context& c) { gl::delete_textures(c, n, textures); });
}

void glBindTexture(GLenum target, GLuint texture) {
  entry::command("glBindTexture", [=](Context& c) { gl::bind_texture(c, target, texture); });
}

GLboolean glIsTexture(GLuint texture) {
  return entry::query("glIsTexture", GLboolean{GL_FALSE}, [=](Context& c) {
    return c.textures.exists(texture) ? GLboolean{GL_TRUE} : GLboolean{GL_FALSE};
  });
}

void glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  if (n < 0) {
    entry::command("glPrioritizeTextures",
                   [](Context& c) { c.error(GL_INVALID_VALUE, "the count is negative"); });
    return;
  }
  // The arguments are copied: a display list keeps them.
  const std::vector<GLuint> names(textures, textures + n);
  const std::vector<GLclampf> values(priorities, priorities + n);
  entry::command("glPrioritizeTextures", [=](Context& c) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (const auto object = c.textures.object(names[i]))
        object->parameters.priority = std::clamp(values[i], 0.0f, 1.0f);
  });
}

// Every texture is resident: Facet's textures live in the memory it samples them from.
GLboolean glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  return entry::query("glAreTexturesResident", GLboolean{GL_FALSE}, [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "the count is negative"), GLboolean{GL_FALSE};
    for (GLsizei i = 0; i < n; ++i)
      if (textures[i] == 0 || !c.textures.exists(textures[i]))
        return c.error(GL_INVALID_VALUE, "a name is not a texture"), GLboolean{GL_FALSE};
    (void)residences;  // left as it is when every texture is resident (GL 1.5 §3.8.13)
    return GLboolean{GL_TRUE};
  });
}

}  // extern "C"
