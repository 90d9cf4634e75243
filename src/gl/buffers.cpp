// The colour buffers (GL 1.5 §4.2): clearing, the clear colour, the colour write mask, which
// buffers are drawn and read; glFlush and glFinish, which show the surface what was drawn.
#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"

using facet::gl::Context;
namespace entry = facet::gl::entry;

namespace {

// Whether `buffer` names a colour buffer the surface has: front (and back when double
// buffered), left, none; no right (stereo) or auxiliary buffers.
bool has_buffer(const Context& c, GLenum buffer) {
  switch (buffer) {
    case GL_FRONT:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_FRONT_AND_BACK:
      return true;
    case GL_BACK:
    case GL_BACK_LEFT:
      return c.config().double_buffered;
    default:
      return false;
  }
}

bool is_attachment_enum(GLenum buffer) {
  return buffer >= GL_COLOR_ATTACHMENT0 &&
         buffer < GL_COLOR_ATTACHMENT0 + facet::gl::kMaxColorAttachments;
}

bool is_buffer_enum(GLenum buffer) {
  switch (buffer) {
    case GL_NONE:
    case GL_FRONT_LEFT:
    case GL_FRONT_RIGHT:
    case GL_BACK_LEFT:
    case GL_BACK_RIGHT:
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_RIGHT:
    case GL_FRONT_AND_BACK:
      return true;
    default:
      return buffer >= GL_AUX0 && buffer < GL_AUX0 + 4;
  }
}

}  // namespace

extern "C" {

void glClear(GLbitfield mask) {
  entry::command("glClear", [=](Context& c) {
    constexpr GLbitfield kBuffers =
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~kBuffers) return c.error(GL_INVALID_VALUE, "mask has bits other than buffers'");
    if (!c.draws_to_object() && c.color_buffer.draw_buffer == GL_NONE)
      return c.clear(mask & ~GL_COLOR_BUFFER_BIT);
    c.clear(mask);
  });
}

void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  const glm::vec4 color = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f);  // GLclampf
  entry::command("glClearColor", [=](Context& c) { c.color_buffer.clear_color = color; });
}

void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  entry::command("glColorMask", [=](Context& c) {
    c.color_buffer.color_mask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
  });
}

void glDrawBuffer(GLenum buffer) {
  entry::command("glDrawBuffer", [=](Context& c) {
    if (facet::gl::FramebufferObject* fbo = c.framebuffer_objects.draw()) {
      // A framebuffer object's draw buffer is one of its colour attachments, or none.
      if (buffer != GL_NONE && !is_attachment_enum(buffer))
        return c.error(is_buffer_enum(buffer) ? GL_INVALID_OPERATION : GL_INVALID_ENUM,
                       "a framebuffer object draws into a colour attachment or none");
      c.store_written_target();
      fbo->draw_buffers.fill(GL_NONE);
      fbo->draw_buffers[0] = buffer;
      fbo->draw_buffer_count = 1;
      return;
    }
    if (!is_buffer_enum(buffer)) return c.invalid_enum("buffer", buffer);
    if (buffer != GL_NONE && !has_buffer(c, buffer))
      return c.error(GL_INVALID_OPERATION, "the surface has no such buffer");
    c.color_buffer.draw_buffer = buffer;
  });
}

void glReadBuffer(GLenum buffer) {
  entry::command("glReadBuffer", [=](Context& c) {
    if (facet::gl::FramebufferObject* fbo = c.framebuffer_objects.read()) {
      if (buffer != GL_NONE && !is_attachment_enum(buffer))
        return c.error(is_buffer_enum(buffer) ? GL_INVALID_OPERATION : GL_INVALID_ENUM,
                       "a framebuffer object reads a colour attachment or none");
      fbo->read_buffer = buffer;
      return;
    }
    if (!is_buffer_enum(buffer) || buffer == GL_NONE || buffer == GL_FRONT_AND_BACK)
      return c.invalid_enum("buffer", buffer);
    if (!has_buffer(c, buffer))
      return c.error(GL_INVALID_OPERATION, "the surface has no such buffer");
    c.read_buffer = buffer;
  });
}

void glFlush() {
  entry::immediate("glFlush", [](Context& c) { c.present(); });
}

void glFinish() {
  entry::immediate("glFinish", [](Context& c) { c.present(); });
}

}  // extern "C"
