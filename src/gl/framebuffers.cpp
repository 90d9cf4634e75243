// Framebuffer and renderbuffer objects (GL 3.0 §4.4): their names, bindings, storage and
// attachments, completeness, queries, glDrawBuffers, glClearBuffer, glBlitFramebuffer and
// glGenerateMipmap; and the context's choice of what draws write and reads read.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "object_names.hpp"

namespace facet::gl {

// --- what draws write and reads read ---

pipeline::Framebuffer* Context::draw_framebuffer() {
  FramebufferObject* fbo = framebuffer_objects.draw();
  if (fbo == nullptr) return framebuffer_.get();
  if (fbo->status() != GL_FRAMEBUFFER_COMPLETE) {
    error(GL_INVALID_FRAMEBUFFER_OPERATION, "the draw framebuffer is not complete");
    return nullptr;
  }
  if (written_target_ != &fbo->draw_target) store_written_target();
  const FramebufferObject::Size size = fbo->size();
  pipeline::Framebuffer& fb =
      fbo->draw_target.prepare(fbo->draw_images(), size.width, size.height, size.samples);
  written_target_ = &fbo->draw_target;
  return &fb;
}

pipeline::Framebuffer* Context::read_framebuffer() {
  FramebufferObject* fbo = framebuffer_objects.read();
  if (fbo == nullptr) return framebuffer_.get();
  if (fbo->status() != GL_FRAMEBUFFER_COMPLETE) {
    error(GL_INVALID_FRAMEBUFFER_OPERATION, "the read framebuffer is not complete");
    return nullptr;
  }
  store_written_target();
  const FramebufferObject::Size size = fbo->size();
  return &fbo->read_target.prepare(fbo->read_images(), size.width, size.height, size.samples);
}

void Context::store_written_target() {
  if (written_target_ == nullptr) return;
  RenderTarget* const t = written_target_;
  written_target_ = nullptr;
  t->store();
}

FramebufferObject::Bits Context::draw_bits() const {
  if (const FramebufferObject* fbo = framebuffer_objects.draw()) return fbo->bits();
  return {config_.depth_bits, config_.stencil_bits, config_.samples};
}

FramebufferObject::Bits Context::read_bits() const {
  if (const FramebufferObject* fbo = framebuffer_objects.read()) return fbo->bits();
  return {config_.depth_bits, config_.stencil_bits, config_.samples};
}

namespace {

// The framebuffer object a target enum names for changing it (GL_FRAMEBUFFER is the draw
// binding), null for the default framebuffer; nullopt after GL_INVALID_ENUM.
std::optional<FramebufferObject*> bound_for(Context& c, GLenum target) {
  switch (target) {
    case GL_FRAMEBUFFER:
    case GL_DRAW_FRAMEBUFFER:
      return c.framebuffer_objects.draw();
    case GL_READ_FRAMEBUFFER:
      return c.framebuffer_objects.read();
    default:
      c.invalid_enum("target", target);
      return std::nullopt;
  }
}

// The framebuffer object bound to `target` for attaching to it: null after the error (the
// default framebuffer takes no attachments).
FramebufferObject* attach_target(Context& c, GLenum target) {
  const auto fbo = bound_for(c, target);
  if (!fbo) return nullptr;
  if (*fbo == nullptr) {
    c.error(GL_INVALID_OPERATION, "the default framebuffer takes no attachments");
    return nullptr;
  }
  // Whatever was drawn goes to the images before the attachments change.
  c.store_written_target();
  return *fbo;
}

// Sets `a` (or, for GL_DEPTH_STENCIL_ATTACHMENT, both depth and stencil) on `fbo`; false after
// GL_INVALID_ENUM for an attachment point there is not.
bool set_attachment(Context& c, FramebufferObject& fbo, GLenum point, const Attachment& a) {
  if (point == GL_DEPTH_STENCIL_ATTACHMENT) {
    fbo.depth = a;
    fbo.stencil = a;
    return true;
  }
  Attachment* slot = fbo.attachment(point);
  if (slot == nullptr) {
    c.invalid_enum("attachment", point);
    return false;
  }
  *slot = a;
  return true;
}

// A texture attachment of `texture` at `level`, checked against the target the call names:
// nullopt after the error. texture 0 detaches.
std::optional<Attachment> texture_attachment(Context& c, GLenum textarget, GLuint texture,
                                             GLint level, int layer, int dims) {
  Attachment a;
  if (texture == 0) return a;
  const std::shared_ptr<TextureObject> object = c.textures.object(texture);
  if (object == nullptr) {
    c.error(GL_INVALID_OPERATION, "no texture has that name");
    return std::nullopt;
  }
  const TextureTargetIndex t = object->target();
  int face = 0;
  bool fits = false;
  if (dims == 0) {  // glFramebufferTextureLayer: a 3D texture's layer, or a 1D or 2D texture
    fits = t != TextureTargetIndex::kCubeMap;
  } else if (textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X &&
             textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
    fits = dims == 2 && t == TextureTargetIndex::kCubeMap;
    face = static_cast<int>(textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  } else {
    const auto index = target_index(textarget);
    if (!index || *index == TextureTargetIndex::kCubeMap) {
      c.invalid_enum("textarget", textarget);
      return std::nullopt;
    }
    fits = *index == t && ((dims == 1) == (t == TextureTargetIndex::k1d)) &&
           ((dims == 3) == (t == TextureTargetIndex::k3d));
  }
  if (!fits) {
    c.error(GL_INVALID_OPERATION, "the texture's target is not the one named");
    return std::nullopt;
  }
  if (level < 0 || level >= 15 || layer < 0 || layer >= kMax3dTextureSize) {
    c.error(GL_INVALID_VALUE, "the level or layer is out of range");
    return std::nullopt;
  }
  a.type = GL_TEXTURE;
  a.name = texture;
  a.texture = object;
  a.level = level;
  a.face = face;
  a.layer = layer;
  return a;
}

void framebuffer_texture(const char* name, GLenum target, GLenum attachment, GLenum textarget,
                         GLuint texture, GLint level, int layer, int dims) {
  entry::immediate(name, [=](Context& c) {
    FramebufferObject* fbo = attach_target(c, target);
    if (fbo == nullptr) return;
    const auto a = texture_attachment(c, textarget, texture, level, layer, dims);
    if (a) set_attachment(c, *fbo, attachment, *a);
  });
}

Renderbuffer* renderbuffer_target(Context& c, GLenum target) {
  if (target != GL_RENDERBUFFER) {
    c.invalid_enum("target", target);
    return nullptr;
  }
  Renderbuffer* rb = c.framebuffer_objects.bound_renderbuffer();
  if (rb == nullptr) c.error(GL_INVALID_OPERATION, "no renderbuffer is bound");
  return rb;
}

void renderbuffer_storage(Context& c, GLenum target, GLsizei samples, GLenum internal, GLsizei w,
                          GLsizei h) {
  Renderbuffer* rb = renderbuffer_target(c, target);
  if (rb == nullptr) return;
  const auto kind = renderbuffer_kind(internal);
  if (!kind) return c.invalid_enum("internalformat", internal);
  if (w < 0 || h < 0 || w > kMaxRenderbufferSize || h > kMaxRenderbufferSize)
    return c.error(GL_INVALID_VALUE, "a size is negative or past GL_MAX_RENDERBUFFER_SIZE");
  if (samples < 0 || samples > kMaxFramebufferSamples)
    return c.error(GL_INVALID_VALUE, "samples is negative or past GL_MAX_SAMPLES");
  c.store_written_target();
  // Facet keeps 1, 4 or 8 samples: a count asked for is rounded up to the next of them.
  const int kept = samples == 0 ? 0 : samples <= 4 ? 4 : 8;
  std::unique_ptr<pipeline::Framebuffer> storage;
  if (w > 0 && h > 0) {
    pipeline::FramebufferFormat f;
    f.colors.clear();
    if (kind->color)
      f.colors.push_back(kind->float_color ? pipeline::ColorFormat::kRgba32F
                                           : pipeline::ColorFormat::kRgba8);
    f.depth = kind->depth_bits > 24 ? pipeline::DepthFormat::kD32F : pipeline::DepthFormat::kD24;
    f.samples = std::max(kept, 1);
    storage = std::make_unique<pipeline::Framebuffer>(w, h, f);
    storage->clear_color({0, 0, 0, 0});
  }
  rb->internal_format = internal;
  rb->width = w;
  rb->height = h;
  rb->samples = kept;
  rb->kind = *kind;
  rb->storage = std::move(storage);
  ++rb->version;
}

// Colour `c` into pixel (x, y) of colour attachment k of `fb`, every sample.
void put_color(pipeline::Framebuffer& fb, int k, int x, int y, const glm::vec4& c) {
  for (int s = 0; s < fb.samples(); ++s) {
    if (fb.color_format(k) == pipeline::ColorFormat::kRgba8)
      fb.color_sample(s, k)(x, y) = pipeline::to_rgba8(c);
    else
      fb.color_sample_f32(s, k)(x, y) = c;
  }
}

// glBlitFramebuffer's work (GL 3.0 §4.3.3), after its checks.
void blit(Context& c, GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1,
          GLint dy1, GLbitfield mask, GLenum filter) {
  pipeline::Framebuffer* const read = c.read_framebuffer();
  if (read == nullptr) return;
  // The source as floats, read from the read buffer (a multisampled one resolved), and its depth
  // and stencil (sample 0).
  const int rw = read->width(), rh = read->height();
  std::optional<ImageRgbaF32> colors;
  std::optional<DepthImage> depths;
  std::optional<StencilImage> stencils;
  if ((mask & GL_COLOR_BUFFER_BIT) && read->color_attachments() > 0)
    c.from_read_buffer([&] { colors = read->read_pixels_f32(0, 0, rw, rh); });
  if (mask & GL_DEPTH_BUFFER_BIT) depths = read->read_depth(0, 0, rw, rh);
  if (mask & GL_STENCIL_BUFFER_BIT) stencils = read->read_stencil(0, 0, rw, rh);
  pipeline::Framebuffer* const draw = c.draw_framebuffer();
  if (draw == nullptr) return;
  const double sx = static_cast<double>(sx1 - sx0) / (dx1 - dx0);
  const double sy = static_cast<double>(sy1 - sy0) / (dy1 - dy0);
  const int x_lo = std::max(std::min(dx0, dx1), 0),
            x_hi = std::min(std::max(dx0, dx1), draw->width());
  const int y_lo = std::max(std::min(dy0, dy1), 0),
            y_hi = std::min(std::max(dy0, dy1), draw->height());
  const bool scissor = c.scissor.test;
  const bool linear = filter == GL_LINEAR && (sx != 1 || sy != 1 || sx < 0 || sy < 0);
  const auto texel = [&](int x, int y) {
    return (*colors)(std::clamp(x, 0, rw - 1), std::clamp(y, 0, rh - 1));
  };
  const auto& mask4 = c.color_buffer.color_mask;
  const FramebufferObject::Bits bits = c.draw_bits();
  const bool write_depth = depths && bits.depth > 0 && c.depth.write_mask;
  const bool write_stencil = stencils && bits.stencil > 0;
  c.each_draw_buffer([&] {
    for (int y = y_lo; y < y_hi; ++y)
      for (int x = x_lo; x < x_hi; ++x) {
        if (scissor && (x < c.scissor.x || x >= c.scissor.x + c.scissor.width || y < c.scissor.y ||
                        y >= c.scissor.y + c.scissor.height))
          continue;
        // Where the pixel's centre falls in the source rectangle.
        const double u = sx0 + (x + 0.5 - dx0) * sx, v = sy0 + (y + 0.5 - dy0) * sy;
        const int ix = static_cast<int>(std::floor(u)), iy = static_cast<int>(std::floor(v));
        const bool inside = ix >= 0 && ix < rw && iy >= 0 && iy < rh;
        if (colors && (inside || linear)) {
          glm::vec4 value;
          if (linear) {
            const double fu = u - 0.5, fv = v - 0.5;
            const int x0 = static_cast<int>(std::floor(fu)), y0 = static_cast<int>(std::floor(fv));
            const float a = static_cast<float>(fu - x0), b = static_cast<float>(fv - y0);
            value = (texel(x0, y0) * (1 - a) + texel(x0 + 1, y0) * a) * (1 - b) +
                    (texel(x0, y0 + 1) * (1 - a) + texel(x0 + 1, y0 + 1) * a) * b;
          } else {
            value = (*colors)(ix, iy);
          }
          for (int k = 0; k < draw->color_attachments(); ++k) {
            glm::vec4 out = value;
            // Masked channels keep what the destination has.
            if (!(mask4[0] && mask4[1] && mask4[2] && mask4[3])) {
              const glm::vec4 old = draw->color_format(k) == pipeline::ColorFormat::kRgba8
                                        ? pipeline::to_vec4(draw->color_sample(0, k)(x, y))
                                        : draw->color_sample_f32(0, k)(x, y);
              for (int ch = 0; ch < 4; ++ch)
                if (!mask4[static_cast<std::size_t>(ch)]) out[ch] = old[ch];
            }
            put_color(*draw, k, x, y, out);
          }
        }
        if (!inside) continue;
        for (int s = 0; s < draw->samples(); ++s) {
          if (write_depth) draw->depth_sample(s)(x, y) = (*depths)(ix, iy);
          if (write_stencil) {
            const std::uint8_t m = static_cast<std::uint8_t>(c.stencil.front.write_mask);
            std::uint8_t& d = draw->stencil_sample(s)(x, y);
            d = static_cast<std::uint8_t>(((*stencils)(ix, iy) & m) | (d & ~m));
          }
        }
      }
  });
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Attachment;
using facet::gl::Context;
using facet::gl::FramebufferObject;
using facet::gl::Renderbuffer;
namespace entry = facet::gl::entry;

extern "C" {

// --- framebuffer objects ---

void glGenFramebuffers(GLsizei n, GLuint* framebuffers) {
  entry::immediate("glGenFramebuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    // (Each object is made at its name's first bind.)
    facet::gl::generate_names(c.framebuffer_objects.framebuffers, n, framebuffers,
                              [] { return nullptr; });
  });
}

void glDeleteFramebuffers(GLsizei n, const GLuint* framebuffers) {
  entry::immediate("glDeleteFramebuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    auto& objects = c.framebuffer_objects;
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = framebuffers[i];
      if (name == 0 || !objects.framebuffers.contains(name)) continue;
      c.store_written_target();
      // A deleted framebuffer that is bound leaves the default one bound in its place.
      if (objects.draw_binding == name) objects.draw_binding = 0;
      if (objects.read_binding == name) objects.read_binding = 0;
      objects.framebuffers.erase(name);
    }
  });
}

GLboolean glIsFramebuffer(GLuint framebuffer) {
  return entry::query<GLboolean>("glIsFramebuffer", GL_FALSE, [=](Context& c) -> GLboolean {
    const auto& f = c.framebuffer_objects.framebuffers;
    const auto it = f.find(framebuffer);
    return it != f.end() && it->second != nullptr ? GL_TRUE : GL_FALSE;
  });
}

void glBindFramebuffer(GLenum target, GLuint framebuffer) {
  entry::immediate("glBindFramebuffer", [=](Context& c) {
    if (target != GL_FRAMEBUFFER && target != GL_DRAW_FRAMEBUFFER && target != GL_READ_FRAMEBUFFER)
      return c.invalid_enum("target", target);
    auto& objects = c.framebuffer_objects;
    c.store_written_target();
    // A name not yet bound becomes an object at its first bind (GL 3.0 §4.4.1).
    if (framebuffer != 0) {
      auto& slot = objects.framebuffers[framebuffer];
      if (slot == nullptr) slot = std::make_shared<FramebufferObject>();
    }
    if (target != GL_READ_FRAMEBUFFER) objects.draw_binding = framebuffer;
    if (target != GL_DRAW_FRAMEBUFFER) objects.read_binding = framebuffer;
  });
}

GLenum glCheckFramebufferStatus(GLenum target) {
  return entry::query<GLenum>("glCheckFramebufferStatus", 0, [=](Context& c) -> GLenum {
    const auto fbo = facet::gl::bound_for(c, target);
    if (!fbo) return 0;
    return *fbo == nullptr ? GL_FRAMEBUFFER_COMPLETE : (*fbo)->status();
  });
}

void glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                            GLint level) {
  facet::gl::framebuffer_texture("glFramebufferTexture1D", target, attachment, textarget, texture,
                                 level, 0, 1);
}

void glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                            GLint level) {
  facet::gl::framebuffer_texture("glFramebufferTexture2D", target, attachment, textarget, texture,
                                 level, 0, 2);
}

void glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                            GLint level, GLint zoffset) {
  facet::gl::framebuffer_texture("glFramebufferTexture3D", target, attachment, textarget, texture,
                                 level, zoffset, 3);
}

void glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level,
                               GLint layer) {
  facet::gl::framebuffer_texture("glFramebufferTextureLayer", target, attachment, 0, texture, level,
                                 layer, 0);
}

void glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                               GLuint renderbuffer) {
  entry::immediate("glFramebufferRenderbuffer", [=](Context& c) {
    FramebufferObject* fbo = facet::gl::attach_target(c, target);
    if (fbo == nullptr) return;
    if (renderbuffertarget != GL_RENDERBUFFER)
      return c.invalid_enum("renderbuffertarget", renderbuffertarget);
    Attachment a;
    if (renderbuffer != 0) {
      const auto& rbs = c.framebuffer_objects.renderbuffers;
      const auto it = rbs.find(renderbuffer);
      if (it == rbs.end() || it->second == nullptr)
        return c.error(GL_INVALID_OPERATION, "no renderbuffer has that name");
      a.type = GL_RENDERBUFFER;
      a.name = renderbuffer;
      a.renderbuffer = it->second;
    }
    facet::gl::set_attachment(c, *fbo, attachment, a);
  });
}

void glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname,
                                           GLint* params) {
  entry::immediate("glGetFramebufferAttachmentParameteriv", [=](Context& c) {
    const auto fbo = facet::gl::bound_for(c, target);
    if (!fbo) return;
    // What is attached there: its type, name and kind; for the default framebuffer, its
    // buffers (GL 3.0 table 6.26's FRAMEBUFFER_DEFAULT).
    GLenum type = GL_NONE;
    GLuint name = 0;
    facet::gl::ImageKind kind;
    const Attachment* a = nullptr;
    if (*fbo == nullptr) {
      const bool color = attachment == GL_FRONT_LEFT || attachment == GL_BACK_LEFT;
      const bool depth = attachment == GL_DEPTH, stencil = attachment == GL_STENCIL;
      if (!color && !depth && !stencil) return c.invalid_enum("attachment", attachment);
      const facet::gl::SurfaceConfig& s = c.config();
      kind.color = color;
      if (color) kind.bits = {8, 8, 8, 8};
      kind.depth_bits = depth ? s.depth_bits : 0;
      kind.stencil_bits = stencil ? s.stencil_bits : 0;
      if (color || kind.depth_bits > 0 || kind.stencil_bits > 0) type = GL_FRAMEBUFFER_DEFAULT;
    } else {
      a = attachment == GL_DEPTH_STENCIL_ATTACHMENT ? &(*fbo)->depth
                                                    : (*fbo)->attachment(attachment);
      if (a == nullptr) return c.invalid_enum("attachment", attachment);
      if (attachment == GL_DEPTH_STENCIL_ATTACHMENT && !(*fbo)->depth.same_image((*fbo)->stencil))
        return c.error(GL_INVALID_OPERATION, "depth and stencil have different images");
      type = a->type;
      name = a->name;
      if (const auto shape = a->shape()) kind = shape->kind;
    }
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) {
      *params = static_cast<GLint>(type);
      return;
    }
    if (type == GL_NONE) {
      if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) {
        *params = 0;
        return;
      }
      return c.error(GL_INVALID_OPERATION, "nothing is attached there");
    }
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
        *params = static_cast<GLint>(name);
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE:
      case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
      case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE:
      case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
        *params = kind.bits[pname - GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE];
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE:
        *params = kind.depth_bits;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE:
        *params = kind.stencil_bits;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        *params = kind.float_color ? GL_FLOAT : GL_UNSIGNED_NORMALIZED;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
        *params = GL_LINEAR;
        return;
      default:
        break;
    }
    if (a == nullptr || a->type != GL_TEXTURE) return c.invalid_enum("pname", pname);
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
        *params = a->level;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
        *params = a->texture->target() == facet::gl::TextureTargetIndex::kCubeMap
                      ? static_cast<GLint>(GL_TEXTURE_CUBE_MAP_POSITIVE_X) + a->face
                      : 0;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
        *params = a->layer;
        return;
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

// --- renderbuffers ---

void glGenRenderbuffers(GLsizei n, GLuint* renderbuffers) {
  entry::immediate("glGenRenderbuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    facet::gl::generate_names(c.framebuffer_objects.renderbuffers, n, renderbuffers,
                              [] { return nullptr; });
  });
}

void glDeleteRenderbuffers(GLsizei n, const GLuint* renderbuffers) {
  entry::immediate("glDeleteRenderbuffers", [=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
    auto& objects = c.framebuffer_objects;
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = renderbuffers[i];
      const auto it = objects.renderbuffers.find(name);
      if (name == 0 || it == objects.renderbuffers.end()) continue;
      c.store_written_target();
      // Detached from the bound framebuffers (GL 3.0 §4.4.2); others keep it until detached.
      if (it->second != nullptr)
        for (FramebufferObject* fbo : {objects.draw(), objects.read()}) {
          if (fbo == nullptr) continue;
          for (Attachment* a : {&fbo->depth, &fbo->stencil})
            if (a->renderbuffer == it->second) *a = Attachment{};
          for (Attachment& a : fbo->colors)
            if (a.renderbuffer == it->second) a = Attachment{};
        }
      if (objects.renderbuffer_binding == name) objects.renderbuffer_binding = 0;
      objects.renderbuffers.erase(it);
    }
  });
}

GLboolean glIsRenderbuffer(GLuint renderbuffer) {
  return entry::query<GLboolean>("glIsRenderbuffer", GL_FALSE, [=](Context& c) -> GLboolean {
    const auto& r = c.framebuffer_objects.renderbuffers;
    const auto it = r.find(renderbuffer);
    return it != r.end() && it->second != nullptr ? GL_TRUE : GL_FALSE;
  });
}

void glBindRenderbuffer(GLenum target, GLuint renderbuffer) {
  entry::immediate("glBindRenderbuffer", [=](Context& c) {
    if (target != GL_RENDERBUFFER) return c.invalid_enum("target", target);
    auto& objects = c.framebuffer_objects;
    if (renderbuffer != 0) {
      auto& slot = objects.renderbuffers[renderbuffer];
      if (slot == nullptr) slot = std::make_shared<Renderbuffer>();
    }
    objects.renderbuffer_binding = renderbuffer;
  });
}

void glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) {
  entry::immediate("glRenderbufferStorage", [=](Context& c) {
    facet::gl::renderbuffer_storage(c, target, 0, internalformat, width, height);
  });
}

void glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalformat,
                                      GLsizei width, GLsizei height) {
  entry::immediate("glRenderbufferStorageMultisample", [=](Context& c) {
    facet::gl::renderbuffer_storage(c, target, samples, internalformat, width, height);
  });
}

void glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetRenderbufferParameteriv", [=](Context& c) {
    const Renderbuffer* rb = facet::gl::renderbuffer_target(c, target);
    if (rb == nullptr) return;
    switch (pname) {
      case GL_RENDERBUFFER_WIDTH:
        *params = rb->width;
        return;
      case GL_RENDERBUFFER_HEIGHT:
        *params = rb->height;
        return;
      case GL_RENDERBUFFER_INTERNAL_FORMAT:
        *params = static_cast<GLint>(rb->internal_format);
        return;
      case GL_RENDERBUFFER_SAMPLES:
        *params = rb->samples;
        return;
      case GL_RENDERBUFFER_RED_SIZE:
      case GL_RENDERBUFFER_GREEN_SIZE:
      case GL_RENDERBUFFER_BLUE_SIZE:
      case GL_RENDERBUFFER_ALPHA_SIZE:
        *params = rb->kind.bits[pname - GL_RENDERBUFFER_RED_SIZE];
        return;
      case GL_RENDERBUFFER_DEPTH_SIZE:
        *params = rb->kind.depth_bits;
        return;
      case GL_RENDERBUFFER_STENCIL_SIZE:
        *params = rb->kind.stencil_bits;
        return;
      default:
        return c.invalid_enum("pname", pname);
    }
  });
}

// --- draw buffers, clears, blits, mipmaps ---

void glDrawBuffers(GLsizei n, const GLenum* bufs) {
  if (n < 0 || n > facet::gl::kMaxColorAttachments || (bufs == nullptr && n > 0)) {
    entry::command("glDrawBuffers", [=](Context& c) {
      c.error(GL_INVALID_VALUE, "n is negative or past GL_MAX_DRAW_BUFFERS");
    });
    return;
  }
  std::array<GLenum, facet::gl::kMaxColorAttachments> list{};
  std::copy(bufs, bufs + n, list.begin());
  entry::command("glDrawBuffers", [=](Context& c) {
    FramebufferObject* fbo = c.framebuffer_objects.draw();
    if (fbo == nullptr) {
      // The default framebuffer: one buffer as glDrawBuffer takes it, the rest none.
      for (GLsizei k = 1; k < n; ++k)
        if (list[static_cast<std::size_t>(k)] != GL_NONE)
          return c.error(GL_INVALID_OPERATION, "the surface has one colour buffer to draw");
      return glDrawBuffer(n == 0 ? GL_NONE : list[0]);
    }
    for (GLsizei k = 0; k < n; ++k) {
      const GLenum b = list[static_cast<std::size_t>(k)];
      if (b == GL_NONE) continue;
      if (b < GL_COLOR_ATTACHMENT0 || b >= GL_COLOR_ATTACHMENT0 + facet::gl::kMaxColorAttachments)
        return c.error(b == GL_BACK || b == GL_FRONT || b == GL_BACK_LEFT || b == GL_FRONT_LEFT
                           ? GL_INVALID_OPERATION
                           : GL_INVALID_ENUM,
                       "a framebuffer object draws into its colour attachments");
      for (GLsizei j = 0; j < k; ++j)
        if (list[static_cast<std::size_t>(j)] == b)
          return c.error(GL_INVALID_OPERATION, "a buffer is named twice");
    }
    c.store_written_target();
    fbo->draw_buffers = list;
    for (GLsizei k = n; k < facet::gl::kMaxColorAttachments; ++k)
      fbo->draw_buffers[static_cast<std::size_t>(k)] = GL_NONE;
    fbo->draw_buffer_count = n;
  });
}

void glClearBufferfv(GLenum buffer, GLint drawbuffer, const GLfloat* value) {
  const glm::vec4 v =
      buffer == GL_COLOR ? glm::vec4(value[0], value[1], value[2], value[3]) : glm::vec4(value[0]);
  entry::command("glClearBufferfv", [=](Context& c) {
    if (buffer != GL_COLOR && buffer != GL_DEPTH) return c.invalid_enum("buffer", buffer);
    const int limit = buffer == GL_COLOR ? facet::gl::kMaxColorAttachments : 1;
    if (drawbuffer < 0 || drawbuffer >= limit)
      return c.error(GL_INVALID_VALUE, "drawbuffer is out of range");
    if (buffer == GL_DEPTH) return c.clear_buffer(-1, std::nullopt, v.r, std::nullopt);
    c.clear_buffer(drawbuffer, v, std::nullopt, std::nullopt);
  });
}

void glClearBufferiv(GLenum buffer, GLint drawbuffer, const GLint* value) {
  const glm::vec4 v = buffer == GL_COLOR ? glm::vec4(value[0], value[1], value[2], value[3])
                                         : glm::vec4(static_cast<float>(value[0]));
  entry::command("glClearBufferiv", [=](Context& c) {
    if (buffer != GL_COLOR && buffer != GL_STENCIL) return c.invalid_enum("buffer", buffer);
    const int limit = buffer == GL_COLOR ? facet::gl::kMaxColorAttachments : 1;
    if (drawbuffer < 0 || drawbuffer >= limit)
      return c.error(GL_INVALID_VALUE, "drawbuffer is out of range");
    if (buffer == GL_STENCIL)
      return c.clear_buffer(-1, std::nullopt, std::nullopt,
                            static_cast<std::uint8_t>(static_cast<int>(v.r) & 0xFF));
    c.clear_buffer(drawbuffer, v, std::nullopt, std::nullopt);
  });
}

void glClearBufferuiv(GLenum buffer, GLint drawbuffer, const GLuint* value) {
  const glm::vec4 v(static_cast<float>(value[0]), static_cast<float>(value[1]),
                    static_cast<float>(value[2]), static_cast<float>(value[3]));
  entry::command("glClearBufferuiv", [=](Context& c) {
    if (buffer != GL_COLOR) return c.invalid_enum("buffer", buffer);
    if (drawbuffer < 0 || drawbuffer >= facet::gl::kMaxColorAttachments)
      return c.error(GL_INVALID_VALUE, "drawbuffer is out of range");
    c.clear_buffer(drawbuffer, v, std::nullopt, std::nullopt);
  });
}

void glClearBufferfi(GLenum buffer, GLint drawbuffer, GLfloat depth, GLint stencil) {
  entry::command("glClearBufferfi", [=](Context& c) {
    if (buffer != GL_DEPTH_STENCIL) return c.invalid_enum("buffer", buffer);
    if (drawbuffer != 0) return c.error(GL_INVALID_VALUE, "drawbuffer is not 0");
    c.clear_buffer(-1, std::nullopt, depth, static_cast<std::uint8_t>(stencil & 0xFF));
  });
}

void glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0,
                       GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) {
  entry::immediate("glBlitFramebuffer", [=](Context& c) {
    constexpr GLbitfield kBuffers =
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
    if (mask & ~kBuffers) return c.error(GL_INVALID_VALUE, "mask has bits other than buffers'");
    if (filter != GL_NEAREST && filter != GL_LINEAR) return c.invalid_enum("filter", filter);
    if (filter == GL_LINEAR && (mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)))
      return c.error(GL_INVALID_OPERATION, "depth and stencil blit with GL_NEAREST only");
    const auto draw = c.draw_bits(), read = c.read_bits();
    if ((mask & GL_DEPTH_BUFFER_BIT) && (draw.depth != read.depth))
      return c.error(GL_INVALID_OPERATION, "the depth buffers' formats differ");
    if ((mask & GL_STENCIL_BUFFER_BIT) && (draw.stencil != read.stencil))
      return c.error(GL_INVALID_OPERATION, "the stencil buffers' formats differ");
    if (draw.samples > 1 && read.samples > 1 && draw.samples != read.samples)
      return c.error(GL_INVALID_OPERATION, "both are multisampled, with different counts");
    if (read.samples > 1 && (srcX1 - srcX0 != dstX1 - dstX0 || srcY1 - srcY0 != dstY1 - dstY0))
      return c.error(GL_INVALID_OPERATION, "a multisampled source is blitted without scaling");
    if (srcX0 == srcX1 || srcY0 == srcY1 || dstX0 == dstX1 || dstY0 == dstY1) return;
    facet::gl::blit(c, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter);
  });
}

void glGenerateMipmap(GLenum target) {
  entry::immediate("glGenerateMipmap", [=](Context& c) {
    const auto index = facet::gl::target_index(target);
    if (!index) return c.invalid_enum("target", target);
    c.store_written_target();
    facet::gl::TextureObject* t = c.bound_texture(*index);
    if (t == nullptr) return;
    const int base = t->parameters.base_level;
    const facet::gl::TextureImage* first = t->image(base, 0);
    if (first == nullptr) return c.error(GL_INVALID_OPERATION, "the base level has no image");
    if (*index == facet::gl::TextureTargetIndex::kCubeMap)
      for (int f = 1; f < 6; ++f) {
        const facet::gl::TextureImage* face = t->image(base, f);
        if (face == nullptr || face->texels.width != first->texels.width ||
            face->internal_format != first->internal_format)
          return c.error(GL_INVALID_OPERATION, "the cube map's faces are not alike");
      }
    t->generate_mipmaps();
  });
}

}  // extern "C"
