// Framebuffer objects' images and render targets (framebuffer_objects.hpp): the formats that
// can be drawn into, completeness, and the copies between objects and targets.
#include "facet/gl/framebuffer_objects.hpp"

#include <algorithm>
#include <cmath>

#include <GL/glext.h>

namespace facet::gl {

namespace {

ImageKind color_kind(int r, int g, int b, int a, bool floats = false) {
  ImageKind k;
  k.color = true;
  k.float_color = floats;
  k.bits = {r, g, b, a};
  return k;
}

ImageKind depth_stencil_kind(int depth, int stencil) {
  ImageKind k;
  k.depth_bits = depth;
  k.stencil_bits = stencil;
  return k;
}

}  // namespace

std::optional<ImageKind> renderbuffer_kind(GLenum f) noexcept {
  switch (f) {
    case GL_RGBA:
    case GL_RGBA8:
    case GL_RGBA12:
    case GL_RGBA16:
      return color_kind(8, 8, 8, 8);
    case GL_RGBA2:
    case GL_RGBA4:
      return color_kind(4, 4, 4, 4);
    case GL_RGB5_A1:
      return color_kind(5, 5, 5, 1);
    case GL_RGB10_A2:
      return color_kind(10, 10, 10, 2);
    case GL_RGB:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      return color_kind(8, 8, 8, 0);
    case GL_RGB565:
      return color_kind(5, 6, 5, 0);
    case GL_RGB4:
    case GL_RGB5:
    case GL_R3_G3_B2:
      return color_kind(5, 5, 5, 0);
    case GL_RED:
    case GL_R8:
    case GL_R16:
      return color_kind(8, 0, 0, 0);
    case GL_RG:
    case GL_RG8:
    case GL_RG16:
      return color_kind(8, 8, 0, 0);
    case GL_RGBA32F:
      return color_kind(32, 32, 32, 32, true);
    case GL_RGB32F:
      return color_kind(32, 32, 32, 0, true);
    case GL_RG32F:
      return color_kind(32, 32, 0, 0, true);
    case GL_R32F:
      return color_kind(32, 0, 0, 0, true);
    case GL_RGBA16F:
      return color_kind(16, 16, 16, 16, true);
    case GL_RGB16F:
      return color_kind(16, 16, 16, 0, true);
    case GL_RG16F:
      return color_kind(16, 16, 0, 0, true);
    case GL_R16F:
      return color_kind(16, 0, 0, 0, true);
    case GL_DEPTH_COMPONENT16:
      return depth_stencil_kind(16, 0);
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24:
      return depth_stencil_kind(24, 0);
    case GL_DEPTH_COMPONENT32:
    case GL_DEPTH_COMPONENT32F:
      return depth_stencil_kind(32, 0);
    case GL_STENCIL_INDEX:
    case GL_STENCIL_INDEX1:
    case GL_STENCIL_INDEX4:
    case GL_STENCIL_INDEX8:
    case GL_STENCIL_INDEX16:
      return depth_stencil_kind(0, 8);
    case GL_DEPTH_STENCIL:
    case GL_DEPTH24_STENCIL8:
      return depth_stencil_kind(24, 8);
    case GL_DEPTH32F_STENCIL8:
      return depth_stencil_kind(32, 8);
    default:
      return std::nullopt;
  }
}

std::optional<ImageKind> texture_kind(const TextureImage& image) noexcept {
  if (image.depth_bits != 0) return depth_stencil_kind(image.depth_bits, 0);
  if (image.float_bits != 0)
    return color_kind(image.bits[0], image.bits[1], image.bits[2], image.bits[3], true);
  if (image.format != pipeline::TextureFormat::kRgba8 &&
      image.format != pipeline::TextureFormat::kRgb8)
    return std::nullopt;  // alpha, luminance and intensity are not colour-renderable
  return color_kind(image.bits[0], image.bits[1], image.bits[2], image.bits[3]);
}

const TextureImage* Attachment::texture_image() const noexcept {
  if (type != GL_TEXTURE || texture == nullptr) return nullptr;
  return texture->image(level, face);
}

std::optional<Attachment::Shape> Attachment::shape() const noexcept {
  if (type == GL_RENDERBUFFER) {
    if (renderbuffer == nullptr || renderbuffer->storage == nullptr) return std::nullopt;
    return Shape{renderbuffer->kind, renderbuffer->width, renderbuffer->height,
                 renderbuffer->samples};
  }
  const TextureImage* image = texture_image();
  if (image == nullptr || image->texels.width == 0 || image->texels.height == 0 ||
      layer >= std::max(image->texels.depth, 1))
    return std::nullopt;
  const auto kind = texture_kind(*image);
  if (!kind) return std::nullopt;
  return Shape{*kind, image->texels.width, image->texels.height, 0};
}

std::uint64_t Attachment::version() const noexcept {
  if (type == GL_RENDERBUFFER && renderbuffer != nullptr) return renderbuffer->version;
  if (type == GL_TEXTURE && texture != nullptr) return texture->version();
  return 0;
}

// --- render targets ---

pipeline::Framebuffer& RenderTarget::prepare(const TargetImages& images, int width, int height,
                                             int samples) {
  const int s = samples == 0 ? 1 : samples;
  bool same = framebuffer_ != nullptr && framebuffer_->width() == width &&
              framebuffer_->height() == height && framebuffer_->samples() == s &&
              images.colors.size() == images_.colors.size() &&
              images.depth.same_image(images_.depth) && images.stencil.same_image(images_.stencil);
  for (std::size_t k = 0; same && k < images.colors.size(); ++k)
    same = images.colors[k].same_image(images_.colors[k]);
  if (same) {
    // The same images; those whose objects changed since are loaded again (their formats
    // may have too: then everything is rebuilt).
    for (std::size_t k = 0; k < images.colors.size(); ++k) {
      const auto shape = images.colors[k].shape();
      const pipeline::ColorFormat want = shape && shape->kind.float_color
                                             ? pipeline::ColorFormat::kRgba32F
                                             : pipeline::ColorFormat::kRgba8;
      if (framebuffer_->color_format(static_cast<int>(k)) != want) same = false;
    }
  }
  if (!same) {
    images_ = images;
    pipeline::FramebufferFormat format;
    format.colors.clear();
    for (const Attachment& a : images.colors) {
      const auto shape = a.shape();
      format.colors.push_back(shape && shape->kind.float_color ? pipeline::ColorFormat::kRgba32F
                                                               : pipeline::ColorFormat::kRgba8);
    }
    const auto depth = images.depth.shape();
    format.depth = depth && depth->kind.depth_bits <= 24 ? pipeline::DepthFormat::kD24
                                                         : pipeline::DepthFormat::kD32F;
    format.samples = s;
    framebuffer_ = std::make_unique<pipeline::Framebuffer>(width, height, format);
    color_versions_.assign(images.colors.size(), 0);
    for (int k = 0; k < static_cast<int>(images.colors.size()); ++k) load(k);
    load(-1);
    load(-2);
    return *framebuffer_;
  }
  for (int k = 0; k < static_cast<int>(images_.colors.size()); ++k)
    if (images_.colors[static_cast<std::size_t>(k)].version() !=
        color_versions_[static_cast<std::size_t>(k)])
      load(k);
  if (images_.depth.version() != depth_version_) load(-1);
  if (images_.stencil.version() != stencil_version_) load(-2);
  return *framebuffer_;
}

void RenderTarget::store() {
  if (framebuffer_ == nullptr) return;
  for (int k = 0; k < static_cast<int>(images_.colors.size()); ++k) store(k);
  store(-1);
  store(-2);
}

namespace {

// Copies the w × h corner of each sample of one framebuffer's buffer to another's: a colour
// attachment (`from_index`, `to_index` ≥ 0), the depth (−1) or the stencil (−2).
void copy_samples(pipeline::Framebuffer& from, int from_index, pipeline::Framebuffer& to,
                  int to_index, int w, int h) {
  for (int s = 0; s < to.samples(); ++s) {
    const auto rows = [&](auto& src, auto& dst) {
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) dst(x, y) = src(x, y);
    };
    if (to_index == -1)
      rows(from.depth_sample(s), to.depth_sample(s));
    else if (to_index == -2)
      rows(from.stencil_sample(s), to.stencil_sample(s));
    else if (to.color_format(to_index) == pipeline::ColorFormat::kRgba8)
      rows(from.color_sample(s, from_index), to.color_sample(s, to_index));
    else
      rows(from.color_sample_f32(s, from_index), to.color_sample_f32(s, to_index));
  }
}

}  // namespace

void RenderTarget::load(int index) {
  pipeline::Framebuffer& fb = *framebuffer_;
  const Attachment& a = index >= 0    ? images_.colors[static_cast<std::size_t>(index)]
                        : index == -1 ? images_.depth
                                      : images_.stencil;
  const std::uint64_t version = a.version();
  if (index >= 0)
    color_versions_[static_cast<std::size_t>(index)] = version;
  else
    (index == -1 ? depth_version_ : stencil_version_) = version;
  const int w = fb.width(), h = fb.height();
  if (a.type == GL_RENDERBUFFER && a.renderbuffer != nullptr && a.renderbuffer->storage) {
    copy_samples(*a.renderbuffer->storage, 0, fb, index, w, h);
    return;
  }
  const TextureImage* image = a.texture_image();
  if (image == nullptr) return;
  const pipeline::TextureLevel& t = image->texels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec4& texel = t.at(x, y, a.layer);
      if (index == -1)
        fb.depth()(x, y) = texel.r;
      else if (index >= 0 && fb.color_format(index) == pipeline::ColorFormat::kRgba8)
        fb.color(index)(x, y) = pipeline::to_rgba8(texel);
      else if (index >= 0)
        fb.color_f32(index)(x, y) = texel;
    }
}

void RenderTarget::store(int index) {
  pipeline::Framebuffer& fb = *framebuffer_;
  Attachment& a = index >= 0    ? images_.colors[static_cast<std::size_t>(index)]
                  : index == -1 ? images_.depth
                                : images_.stencil;
  std::uint64_t& version = index >= 0    ? color_versions_[static_cast<std::size_t>(index)]
                           : index == -1 ? depth_version_
                                         : stencil_version_;
  const int w = fb.width(), h = fb.height();
  if (a.type == GL_RENDERBUFFER && a.renderbuffer != nullptr && a.renderbuffer->storage) {
    copy_samples(fb, index, *a.renderbuffer->storage, index >= 0 ? 0 : index, w, h);
    version = ++a.renderbuffer->version;
    return;
  }
  if (a.type != GL_TEXTURE || a.texture == nullptr || index == -2) return;
  TextureImage* image = a.texture->image_for_update(a.level, a.face);
  if (image == nullptr) return;
  pipeline::TextureLevel& t = image->texels;
  const int tw = std::min(w, t.width), th = std::min(h, t.height);
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      glm::vec4 c;
      if (index == -1) {
        c = glm::vec4(fb.depth()(x, y));
      } else if (fb.color_format(index) == pipeline::ColorFormat::kRgba8) {
        const Rgba8 p = fb.color(index)(x, y);
        c = glm::vec4(p.r, p.g, p.b, p.a) / 255.0f;
      } else {
        c = fb.color_f32(index)(x, y);
      }
      t.at(x, y, a.layer) = texel_of(*image, c);
    }
  version = a.texture->version();
}

// --- framebuffer objects ---

Attachment* FramebufferObject::attachment(GLenum point) noexcept {
  if (point >= GL_COLOR_ATTACHMENT0 && point < GL_COLOR_ATTACHMENT0 + kMaxColorAttachments)
    return &colors[point - GL_COLOR_ATTACHMENT0];
  if (point == GL_DEPTH_ATTACHMENT) return &depth;
  if (point == GL_STENCIL_ATTACHMENT) return &stencil;
  return nullptr;
}

GLenum FramebufferObject::status() const {
  bool any = false;
  std::optional<int> samples;
  const auto check = [&](const Attachment& a, int wants) -> bool {
    if (!a.attached()) return true;
    const auto shape = a.shape();
    if (!shape || shape->width == 0 || shape->height == 0) return false;
    const ImageKind& k = shape->kind;
    if ((wants == 0 && !k.color) || (wants == 1 && k.depth_bits == 0) ||
        (wants == 2 && k.stencil_bits == 0))
      return false;
    any = true;
    if (!samples) samples = shape->samples;
    return true;
  };
  for (const Attachment& a : colors)
    if (!check(a, 0)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
  if (!check(depth, 1) || !check(stencil, 2)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
  if (!any) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
  // (GL 3.0's draw and read buffer rules, that each names an image attached, went in GL 4.1,
  // and Mesa keeps them out: a draw buffer without an image is drawn into nothing.)
  const auto differs = [&](const Attachment& a) {
    const auto shape = a.shape();
    return shape && shape->samples != *samples;
  };
  if (std::any_of(colors.begin(), colors.end(), differs) || differs(depth) || differs(stencil))
    return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
  return GL_FRAMEBUFFER_COMPLETE;
}

FramebufferObject::Size FramebufferObject::size() const {
  Size s{kMaxRenderbufferSize, kMaxRenderbufferSize, 0};
  bool any = false;
  const auto take = [&](const Attachment& a) {
    const auto shape = a.shape();
    if (!shape) return;
    any = true;
    s.width = std::min(s.width, shape->width);
    s.height = std::min(s.height, shape->height);
    s.samples = shape->samples;
  };
  for (const Attachment& a : colors) take(a);
  take(depth);
  take(stencil);
  return any ? s : Size{};
}

FramebufferObject::Bits FramebufferObject::bits() const {
  Bits b;
  if (const auto shape = depth.shape()) b.depth = shape->kind.depth_bits;
  if (const auto shape = stencil.shape()) b.stencil = shape->kind.stencil_bits;
  b.samples = std::max(size().samples, 1);
  return b;
}

TargetImages FramebufferObject::draw_images() const {
  TargetImages images;
  int n = draw_buffer_count;
  while (n > 0 && draw_buffers[static_cast<std::size_t>(n - 1)] == GL_NONE) --n;
  for (int k = 0; k < n; ++k) {
    const GLenum b = draw_buffers[static_cast<std::size_t>(k)];
    images.colors.push_back(b == GL_NONE ? Attachment{} : colors[b - GL_COLOR_ATTACHMENT0]);
  }
  images.depth = depth;
  images.stencil = stencil;
  return images;
}

TargetImages FramebufferObject::read_images() const {
  TargetImages images;
  // (A read buffer without an image reads as none: glReadPixels refuses it.)
  if (read_buffer != GL_NONE && colors[read_buffer - GL_COLOR_ATTACHMENT0].attached())
    images.colors.push_back(colors[read_buffer - GL_COLOR_ATTACHMENT0]);
  images.depth = depth;
  images.stencil = stencil;
  return images;
}

}  // namespace facet::gl
