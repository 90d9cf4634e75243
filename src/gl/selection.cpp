// Selection: the hit records, glRenderMode, glSelectBuffer and the name stack; and a draw's
// primitives clipped for their window depths (Context::select).
#include "facet/gl/selection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "entry.hpp"
#include "facet/clip/homogeneous_clip.hpp"

namespace facet::gl {

void Selection::begin() noexcept {
  count_ = 0;
  hits_ = 0;
  hit_ = false;
  overflow_ = false;
  min_z_ = 1;
  max_z_ = 0;
  names_.clear();
}

GLint Selection::end() {
  write_hit();
  const GLint result = overflow_ ? -1 : hits_;
  begin();
  return result;
}

void Selection::hit(float z) noexcept {
  hit_ = true;
  min_z_ = std::min(min_z_, z);
  max_z_ = std::max(max_z_, z);
}

void Selection::write(GLuint value) noexcept {
  if (count_ < size_)
    buffer_[count_] = value;
  else
    overflow_ = true;
  ++count_;
}

// A hit record: the number of names, the depth range scaled to [0, 2³² − 1], the names.
void Selection::write_hit() {
  if (!hit_) return;
  const auto scaled = [](float z) {
    return static_cast<GLuint>(std::clamp(static_cast<double>(z), 0.0, 1.0) * 4294967295.0);
  };
  write(static_cast<GLuint>(names_.size()));
  write(scaled(min_z_));
  write(scaled(max_z_));
  for (GLuint n : names_) write(n);
  ++hits_;
  hit_ = false;
  min_z_ = 1;
  max_z_ = 0;
}

void Selection::init_names() {
  write_hit();
  names_.clear();
}

void Selection::load_name(GLuint name) {
  write_hit();
  names_.back() = name;
}

bool Selection::push_name(GLuint name, std::size_t max_depth) {
  write_hit();
  if (names_.size() >= max_depth) return false;
  names_.push_back(name);
  return true;
}

bool Selection::pop_name() {
  write_hit();
  if (names_.empty()) return false;
  names_.pop_back();
  return true;
}

void Context::select(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                     std::span<const std::uint32_t> indices) {
  // Clip coordinates, then each primitive clipped to the view volume and the user planes: the
  // window depths of what is left are the hit's.
  const glm::mat4 mvp = projection() * modelview();
  std::vector<glm::vec4> clip(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) clip[i] = mvp * vertices[i].position;
  std::vector<std::uint32_t> order;
  indices = listed_indices(indices, vertices.size(), order);
  const pipeline::RenderState state = render_state();
  const clip::UserPlanes& user = state.clip_planes;
  const auto n = static_cast<float>(viewport.near), f = static_cast<float>(viewport.far);
  const auto window_z = [&](const glm::vec4& p) {
    return (f - n) * 0.5f * (p.z / p.w) + (n + f) * 0.5f;
  };
  const auto position = [](const glm::vec4& p) { return p; };
  const auto lerp = [](const glm::vec4& a, const glm::vec4& b, double t) {
    return a + (b - a) * static_cast<float>(t);
  };
  if (is_point_primitive(primitive)) {
    for (std::uint32_t i : indices) {
      const glm::vec4& p = clip[i];
      if (clip::clip_point_visible(p) && user.outcode(p) == 0) selection.hit(window_z(p));
    }
    return;
  }
  if (is_line_primitive(primitive)) {
    std::vector<pipeline::AssembledLine> lines;
    pipeline::assemble_lines(primitive, indices, std::nullopt, pipeline::ProvokingVertex::kLast,
                             lines);
    for (const pipeline::AssembledLine& l : lines) {
      glm::vec4 a = clip[l.v[0]], b = clip[l.v[1]];
      if (!clip::clip_line(a, b, clip::kClipAllPlanes, position, lerp, user)) continue;
      selection.hit(window_z(a));
      selection.hit(window_z(b));
    }
    return;
  }
  std::vector<pipeline::AssembledTriangle> triangles;
  pipeline::assemble_triangles(primitive, indices, std::nullopt, pipeline::ProvokingVertex::kLast,
                               pipeline::QuadDiagonal::kThroughFirst, triangles);
  for (const pipeline::AssembledTriangle& t : triangles) {
    clip::ClipPolygon<glm::vec4, pipeline::kClipCapacity> poly, scratch;
    for (std::uint32_t v : t.v) poly.push(clip[v]);
    const int count = clip::clip_polygon(poly, scratch, clip::kClipAllPlanes, position, lerp, user);
    for (int k = 0; k < count; ++k)
      selection.hit(window_z(poly.vertices[static_cast<std::size_t>(k)]));
  }
}

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

GLint glRenderMode(GLenum mode) {
  return entry::query("glRenderMode", GLint{0}, [=](Context& c) -> GLint {
    if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK)
      return c.invalid_enum("mode", mode), 0;
    if (mode == GL_SELECT && !c.selection.has_buffer())
      return c.error(GL_INVALID_OPERATION, "no selection buffer (glSelectBuffer)"), 0;
    if (mode == GL_FEEDBACK && !c.feedback_buffer.has_buffer())
      return c.error(GL_INVALID_OPERATION, "no feedback buffer (glFeedbackBuffer)"), 0;
    GLint result = 0;
    if (c.render_mode == GL_SELECT) result = c.selection.end();
    if (c.render_mode == GL_FEEDBACK) result = c.feedback_buffer.end();
    c.render_mode = mode;
    if (mode == GL_SELECT) c.selection.begin();
    if (mode == GL_FEEDBACK) c.feedback_buffer.begin();
    return result;
  });
}

void glSelectBuffer(GLsizei size, GLuint* buffer) {
  entry::immediate("glSelectBuffer", [=](Context& c) {
    if (size < 0) return c.error(GL_INVALID_VALUE, "the size is negative");
    if (c.render_mode == GL_SELECT)
      return c.error(GL_INVALID_OPERATION, "called in selection mode");
    c.selection.set_buffer(buffer, size);
  });
}

// The name stack's commands do nothing outside selection mode.
void glInitNames() {
  entry::command("glInitNames", [](Context& c) {
    if (c.render_mode == GL_SELECT) c.selection.init_names();
  });
}

void glLoadName(GLuint name) {
  entry::command("glLoadName", [=](Context& c) {
    if (c.render_mode != GL_SELECT) return;
    if (c.selection.depth() == 0) return c.error(GL_INVALID_OPERATION, "the name stack is empty");
    c.selection.load_name(name);
  });
}

void glPushName(GLuint name) {
  entry::command("glPushName", [=](Context& c) {
    if (c.render_mode != GL_SELECT) return;
    if (!c.selection.push_name(name, facet::gl::kMaxNameStackDepth))
      c.error(GL_STACK_OVERFLOW, "the name stack is full");
  });
}

void glPopName() {
  entry::command("glPopName", [](Context& c) {
    if (c.render_mode != GL_SELECT) return;
    if (!c.selection.pop_name()) c.error(GL_STACK_UNDERFLOW, "the name stack is empty");
  });
}

}  // extern "C"
