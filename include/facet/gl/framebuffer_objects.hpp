// Framebuffer objects (GL 3.0 §4.4, ARB_framebuffer_object): renderbuffers, framebuffers made of
// attached texture images and renderbuffers, and the render targets Facet draws into.
//
// An attached image belongs to its object — a texture's level (TextureImage's texels) or a
// renderbuffer's storage — and GL reads it there: a texture drawn into is sampled afterwards.
// The pipeline draws into a pipeline::Framebuffer, so each framebuffer object keeps two render
// targets: its draw buffers' images with its depth and stencil (what draws write), and its read
// buffer's image with them (what glReadPixels, glCopyTexImage and glBlitFramebuffer read). A
// target loads an image from its object when the object changed since it last did (its
// version), and after a draw writes its images back to their objects before anything else
// reads them (Context::store_written_target): at the next bind, texture call, or read.
//
//   glTexImage2D ──▶ TextureObject ◀── store ── RenderTarget (pipeline::Framebuffer) ◀── draws
//                        │  └── load (version changed) ──▶ ┘
//                        └──▶ sampled by later draws
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>

#include "facet/gl/texture_objects.hpp"
#include "facet/pipeline/framebuffer.hpp"

namespace facet::gl {

inline constexpr int kMaxColorAttachments = pipeline::kMaxColorAttachments;
inline constexpr int kMaxRenderbufferSize = 16384;
inline constexpr int kMaxFramebufferSamples = pipeline::kMaxSamples;

// What an image holds, as a render target keeps it.
struct ImageKind {
  bool color = false;
  bool float_color = false;  // RGBA32F in the target (else RGBA8)
  int depth_bits = 0, stencil_bits = 0;
  // The bits of r, g, b, a of a colour image (glGetRenderbufferParameter's sizes).
  std::array<int, 4> bits{};
};

// A renderbuffer (glRenderbufferStorage): an image only framebuffers draw into, kept as a
// pipeline::Framebuffer of its one colour image, or of its depth and stencil.
struct Renderbuffer {
  GLenum internal_format = GL_RGBA;
  int width = 0, height = 0;
  int samples = 0;  // as GL reports it: 0 single-sampled, else 4 or 8
  ImageKind kind;
  std::unique_ptr<pipeline::Framebuffer> storage;  // null while 0 × 0
  std::uint64_t version = 0;
};

// The kind of image a renderbuffer's internal format makes, or nullopt for one that is not
// colour-, depth- or stencil-renderable.
std::optional<ImageKind> renderbuffer_kind(GLenum internal_format) noexcept;
// The kind of image a texture image makes attached, or nullopt where it is not renderable
// (alpha, luminance and intensity formats).
std::optional<ImageKind> texture_kind(const TextureImage& image) noexcept;

// One attachment point's image (GL 3.0 table 6.26): none, a texture's level (of a cube face, or
// a 3D texture's layer), or a renderbuffer.
struct Attachment {
  GLenum type = GL_NONE;  // GL_NONE, GL_TEXTURE or GL_RENDERBUFFER
  GLuint name = 0;
  std::shared_ptr<TextureObject> texture;
  std::shared_ptr<Renderbuffer> renderbuffer;
  GLint level = 0;
  int face = 0;   // a cube map's face (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face)
  int layer = 0;  // a 3D texture's slice

  bool attached() const noexcept { return type != GL_NONE; }
  bool same_image(const Attachment& o) const noexcept {
    return type == o.type && texture == o.texture && renderbuffer == o.renderbuffer &&
           level == o.level && face == o.face && layer == o.layer;
  }
  // The texture image attached, or null (none yet at that level).
  const TextureImage* texture_image() const noexcept;
  // The image's kind, size and samples (GL's count), or nullopt when it has no image.
  struct Shape {
    ImageKind kind;
    int width = 0, height = 0, samples = 0;
  };
  std::optional<Shape> shape() const noexcept;
  // The version of the object that holds the image.
  std::uint64_t version() const noexcept;
};

// The images a target is made of: colour images in order (an unattached one a scratch image,
// written and thrown away), depth and stencil (unattached: none).
struct TargetImages {
  std::vector<Attachment> colors;
  Attachment depth, stencil;
};

// A pipeline::Framebuffer made of attached images, loaded from their objects and stored back.
class RenderTarget {
 public:
  // The framebuffer of `images` (their common size: the smallest of each dimension), rebuilt
  // when they are other images than last time, and each image loaded again whose object has
  // changed since it was loaded or stored.
  pipeline::Framebuffer& prepare(const TargetImages& images, int width, int height, int samples);
  // Writes the images back to their objects (textures' texels at their precision).
  void store();
  // Forgets the framebuffer, so the next prepare() rebuilds and loads it.
  void reset() noexcept { framebuffer_.reset(); }
  bool has_framebuffer() const noexcept { return framebuffer_ != nullptr; }

 private:
  void load(int index);  // colour image `index`, or −1 depth, −2 stencil
  void store(int index);

  std::unique_ptr<pipeline::Framebuffer> framebuffer_;
  TargetImages images_;
  std::vector<std::uint64_t> color_versions_;
  std::uint64_t depth_version_ = 0, stencil_version_ = 0;
};

// A framebuffer object: its attachment points, draw buffers and read buffer (GL 3.0 table
// 6.26), and its two render targets.
struct FramebufferObject {
  std::array<Attachment, kMaxColorAttachments> colors;
  Attachment depth, stencil;
  std::array<GLenum, kMaxColorAttachments> draw_buffers = [] {
    std::array<GLenum, kMaxColorAttachments> d{};
    d.fill(GL_NONE);
    d[0] = GL_COLOR_ATTACHMENT0;
    return d;
  }();
  int draw_buffer_count = 1;
  GLenum read_buffer = GL_COLOR_ATTACHMENT0;
  RenderTarget draw_target, read_target;

  // The attachment point `point` names (GL_COLOR_ATTACHMENTi, GL_DEPTH_ATTACHMENT,
  // GL_STENCIL_ATTACHMENT), or null.
  Attachment* attachment(GLenum point) noexcept;
  // glCheckFramebufferStatus (GL 3.0 §4.4.4): GL_FRAMEBUFFER_COMPLETE or why not.
  GLenum status() const;
  // The size every attached image has in common, and their samples (GL's count).
  struct Size {
    int width = 0, height = 0, samples = 0;
  };
  Size size() const;
  // The depth and stencil bits of the images attached there, and the samples (1 for one).
  struct Bits {
    int depth = 0, stencil = 0, samples = 1;
  };
  Bits bits() const;
  // The images each target is made of.
  TargetImages draw_images() const;
  TargetImages read_images() const;
};

// The names glGenFramebuffers and glGenRenderbuffers give, their objects (made at the first
// bind), and the bindings.
struct FramebufferObjects {
  std::map<GLuint, std::shared_ptr<FramebufferObject>> framebuffers;  // null: named, unbound
  std::map<GLuint, std::shared_ptr<Renderbuffer>> renderbuffers;
  GLuint draw_binding = 0, read_binding = 0, renderbuffer_binding = 0;

  FramebufferObject* draw() const { return find(draw_binding); }
  FramebufferObject* read() const { return find(read_binding); }
  FramebufferObject* find(GLuint name) const {
    const auto it = framebuffers.find(name);
    return it == framebuffers.end() ? nullptr : it->second.get();
  }
  Renderbuffer* bound_renderbuffer() const {
    const auto it = renderbuffers.find(renderbuffer_binding);
    return it == renderbuffers.end() ? nullptr : it->second.get();
  }
};

}  // namespace facet::gl
