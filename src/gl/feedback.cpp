// Feedback: what a draw writes in GL_FEEDBACK mode (Context::feedback), glFeedbackBuffer and
// glPassThrough. The vertices are processed as a draw processes them — transformed, lit, their
// texture coordinates generated and transformed (unit 0's, which feedback reports) — then each
// primitive is clipped to the view volume and the user planes with its attributes, and
// polygons are culled, before they are written.
#include "facet/gl/feedback.hpp"

#include <vector>

#include <GL/gl.h>

#include "entry.hpp"
#include "facet/clip/homogeneous_clip.hpp"

namespace facet::gl {

void Feedback::vertex(const FeedbackVertex& v) noexcept {
  write(v.window.x);
  write(v.window.y);
  if (type_ == GL_2D) return;
  write(v.window.z);
  if (type_ == GL_4D_COLOR_TEXTURE) write(v.window.w);
  if (type_ == GL_3D) return;
  for (int k = 0; k < 4; ++k) write(v.color[k]);
  if (type_ == GL_3D_COLOR) return;
  for (int k = 0; k < 4; ++k) write(v.tex_coord[k]);
}

namespace {

// A vertex in clip coordinates with the attributes feedback reports, interpolated by clipping.
struct ClipVertex {
  glm::vec4 position{0}, color{1}, tex_coord{0, 0, 0, 1};
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  const auto f = static_cast<float>(t);
  return {a.position + (b.position - a.position) * f, a.color + (b.color - a.color) * f,
          a.tex_coord + (b.tex_coord - a.tex_coord) * f};
}

// Sutherland–Hodgman with each plane's edges taken from (P[0], P[1]) on, as Mesa's draw module
// takes them, so that the polygon left starts where Mesa's does; false when nothing is left.
// `cut`: some plane cut it.
bool clip_in_edge_order(std::vector<ClipVertex>& poly, const clip::UserPlanes& user, bool& cut) {
  std::vector<ClipVertex> out;
  for (int plane = 0; plane < 7 + user.count; ++plane) {
    const auto distance = [&](const ClipVertex& v) {
      return clip::plane_distance(v, v.position, plane, user);
    };
    bool any_outside = false;
    for (const ClipVertex& v : poly) any_outside = any_outside || distance(v) < 0;
    if (!any_outside) continue;
    cut = true;
    out.clear();
    const std::size_t n = poly.size();
    for (std::size_t i = 1; i <= n; ++i) {
      const ClipVertex& prev = poly[i - 1];
      const ClipVertex& cur = poly[i % n];
      const double dp = distance(prev), dc = distance(cur);
      if (dp >= 0) out.push_back(prev);
      if ((dp >= 0) != (dc >= 0)) {
        // From the vertex inside towards the one outside.
        out.push_back(dc < 0 ? lerp(prev, cur, dp / (dp - dc)) : lerp(cur, prev, dc / (dc - dp)));
      }
    }
    poly.swap(out);
    if (poly.size() < 3) return false;
  }
  return true;
}

}  // namespace

void Context::feedback(pipeline::Primitive primitive, std::span<const FixedVertex> vertices,
                       std::span<const std::uint32_t> indices) {
  const std::vector<FeedbackShaded> shaded = feedback_vertices(vertices);
  std::vector<ClipVertex> clip(shaded.size());
  for (std::size_t i = 0; i < shaded.size(); ++i)
    clip[i] = {shaded[i].position, shaded[i].color, shaded[i].tex_coord};
  std::vector<std::uint32_t> order;
  indices = listed_indices(indices, vertices.size(), order);
  const pipeline::RenderState state = render_state();
  const clip::UserPlanes& user = state.clip_planes;
  const auto n = static_cast<float>(viewport.near), f = static_cast<float>(viewport.far);
  const auto window = [&](const ClipVertex& v) {
    const glm::vec3 d = glm::vec3(v.position) / v.position.w;
    FeedbackVertex out;
    out.window = {
        static_cast<float>(viewport.x) + (d.x + 1) * 0.5f * static_cast<float>(viewport.width),
        static_cast<float>(viewport.y) + (d.y + 1) * 0.5f * static_cast<float>(viewport.height),
        (f - n) * 0.5f * d.z + (n + f) * 0.5f, v.position.w};
    out.color = v.color;
    out.tex_coord = v.tex_coord;
    return out;
  };
  const auto position = [](const ClipVertex& v) { return v.position; };
  if (is_point_primitive(primitive)) {
    for (std::uint32_t i : indices) {
      const glm::vec4& p = clip[i].position;
      if (!clip::clip_point_visible(p) || user.outcode(p) != 0) continue;
      feedback_buffer.token(GL_POINT_TOKEN);
      feedback_buffer.vertex(window(clip[i]));
    }
    return;
  }
  if (is_line_primitive(primitive)) {
    std::vector<pipeline::AssembledLine> lines;
    pipeline::assemble_lines(primitive, indices, std::nullopt, pipeline::ProvokingVertex::kLast,
                             lines);
    for (const pipeline::AssembledLine& l : lines) {
      ClipVertex a = clip[l.v[0]], b = clip[l.v[1]];
      if (!clip::clip_line(a, b, clip::kClipAllPlanes, position, lerp, user)) continue;
      // The reset token where the line stipple restarts (each line of GL_LINES, the first of
      // a strip or loop), when it is on, as Mesa has it.
      feedback_buffer.token(l.starts && line.stipple ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN);
      feedback_buffer.vertex(window(a));
      feedback_buffer.vertex(window(b));
    }
    return;
  }
  // Polygons as triangles, as Mesa's draw module hands them on: quads split through their
  // last vertex, a clipped triangle's polygon as the fan (P[i − 1], P[i], P[0]).
  std::vector<pipeline::AssembledTriangle> triangles;
  pipeline::assemble_triangles(primitive, indices, std::nullopt, pipeline::ProvokingVertex::kLast,
                               pipeline::QuadDiagonal::kThroughLast, triangles);
  const auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    const FeedbackVertex w[3] = {window(a), window(b), window(c)};
    const double area = (static_cast<double>(w[1].window.x) - w[0].window.x) *
                            (static_cast<double>(w[2].window.y) - w[0].window.y) -
                        (static_cast<double>(w[2].window.x) - w[0].window.x) *
                            (static_cast<double>(w[1].window.y) - w[0].window.y);
    const bool front = (area > 0) == (polygon.front_face == GL_CCW);
    if (polygon.cull &&
        (polygon.cull_face == GL_FRONT_AND_BACK || (polygon.cull_face == GL_FRONT) == front))
      return;
    feedback_buffer.token(GL_POLYGON_TOKEN);
    feedback_buffer.value(3);
    for (const FeedbackVertex& v : w) feedback_buffer.vertex(v);
  };
  for (const pipeline::AssembledTriangle& t : triangles) {
    std::vector<ClipVertex> poly = {clip[t.v[0]], clip[t.v[1]], clip[t.v[2]]};
    bool cut = false;
    if (!clip_in_edge_order(poly, user, cut)) continue;
    if (!cut) {
      emit(poly[0], poly[1], poly[2]);
      continue;
    }
    for (std::size_t i = 2; i < poly.size(); ++i) emit(poly[i - 1], poly[i], poly[0]);
  }
}

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;

extern "C" {

void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  entry::immediate("glFeedbackBuffer", [=](Context& c) {
    if (c.render_mode == GL_FEEDBACK)
      return c.error(GL_INVALID_OPERATION, "called in feedback mode");
    if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
        type != GL_4D_COLOR_TEXTURE)
      return c.invalid_enum("type", type);
    if (size < 0) return c.error(GL_INVALID_VALUE, "the size is negative");
    c.feedback_buffer.set_buffer(buffer, size, type);
  });
}

void glPassThrough(GLfloat token) {
  entry::command("glPassThrough", [=](Context& c) {
    if (c.render_mode != GL_FEEDBACK) return;
    c.feedback_buffer.token(GL_PASS_THROUGH_TOKEN);
    c.feedback_buffer.value(token);
  });
}

}  // extern "C"
