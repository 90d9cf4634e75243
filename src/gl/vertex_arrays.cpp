// Vertex arrays (GL 1.5 §2.8): the gl*Pointer calls, client state, glInterleavedArrays, and
// the draws that read them — glArrayElement, glDrawArrays, glDrawElements, glDrawRangeElements,
// glMultiDrawArrays and glMultiDrawElements. A draw checks the arrays against their buffers when
// it is called; one compiled into a display list reads them then (the list keeps the vertices,
// as the spec says), one drawn at once reads them in place as the vertex shaders run
// (vertex_source.hpp). Either is drawn as immediate mode's vertices are (Context::draw).
#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "enums.hpp"
#include "facet/gl/vertex_arrays.hpp"
#include "facet/gl/vertex_source.hpp"

namespace facet::gl {

int type_bytes(GLenum type) noexcept {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    case GL_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

std::size_t ArrayPointer::step() const noexcept {
  if (stride != 0) return static_cast<std::size_t>(stride);
  return static_cast<std::size_t>(size) * static_cast<std::size_t>(type_bytes(type));
}

bool fetch_vertex(const ClientArrays& arrays, std::size_t i, const FixedVertex& defaults,
                  FixedVertex& out) {
  if (!arrays_hold(arrays, i, 1)) return false;
  out = VertexSource(arrays, i, 1, defaults)(0);
  return true;
}

namespace {

// A draw's vertices, and the error it raises when it runs (or nothing). A draw compiled into a
// display list reads the arrays when it is called (the list keeps the vertices); one drawn at
// once reads them in place as it is drawn.
struct ArrayDraw {
  pipeline::Primitive primitive = pipeline::Primitive::kPoints;
  std::vector<FixedVertex> vertices;
  std::optional<VertexSource> in_place;
  std::vector<std::uint32_t> indices;  // empty: the vertices in order
  int instances = 1;
  bool restarts = false;  // indices hold kRestart where a primitive restarts
  GLenum error = GL_NO_ERROR;
  std::string why;

  void fail(GLenum code, std::string reason) {
    error = code;
    why = std::move(reason);
  }
};

// The draw's vertices: elements [first, first + count) of the arrays.
void read_range(const Context& c, std::size_t first, std::size_t count, ArrayDraw& d) {
  if (!arrays_hold(c.arrays, first, count))
    return d.fail(GL_INVALID_OPERATION, "an array would be read past the end of its buffer");
  const VertexSource source(c.arrays, first, count, c.current_vertex());
  if (!c.lists().compiling()) {
    d.in_place = source;
    return;
  }
  d.vertices.resize(count);
  for (std::size_t i = 0; i < count; ++i) d.vertices[i] = source(i);
}

// A draw's record: a new one while a list is being compiled (the list keeps it), else this
// thread's, reused, so that its vectors keep their memory from one draw to the next.
std::shared_ptr<ArrayDraw> new_draw(const Context& c) {
  if (c.lists().compiling()) return std::make_shared<ArrayDraw>();
  thread_local std::shared_ptr<ArrayDraw> scratch;
  if (scratch == nullptr || scratch.use_count() > 1) scratch = std::make_shared<ArrayDraw>();
  scratch->vertices.clear();
  scratch->in_place.reset();
  scratch->indices.clear();
  scratch->instances = 1;
  scratch->restarts = false;
  scratch->error = GL_NO_ERROR;
  scratch->why.clear();
  return scratch;
}

// Where an index restarts the primitive, after the indices are made relative (GL 3.1 §2.8).
constexpr std::uint32_t kRestart = 0xFFFFFFFFu;

// The instance count's checks, for a draw of instanced arrays.
bool check_instances(const Context& c, GLsizei instances, ArrayDraw& d) {
  if (instances < 0) {
    d.fail(GL_INVALID_VALUE, "the instance count is negative");
    return false;
  }
  if (!instanced_arrays_hold(c.arrays, static_cast<std::size_t>(instances))) {
    d.fail(GL_INVALID_OPERATION, "an instanced array would be read past the end of its buffer");
    return false;
  }
  d.instances = instances;
  return true;
}

std::shared_ptr<ArrayDraw> draw_arrays(Context& c, GLenum mode, GLint first, GLsizei count,
                                       GLsizei instances = 1) {
  auto d = new_draw(c);
  const auto p = primitive(mode);
  if (!p) {
    d->fail(GL_INVALID_ENUM, "mode is not a primitive");
  } else if (first < 0 || count < 0) {
    d->fail(GL_INVALID_VALUE, "first or count is negative");
  } else if (check_instances(c, instances, *d)) {
    d->primitive = *p;
    // Without the vertex array enabled nothing is drawn (GL 1.5 §2.8), unless a program's
    // inputs take the vertices (from generic arrays, or from gl_VertexID alone).
    if (c.arrays.vertex.enabled || c.current_program != 0)
      read_range(c, static_cast<std::size_t>(first), static_cast<std::size_t>(count), *d);
  }
  return d;
}

std::shared_ptr<ArrayDraw> draw_elements(Context& c, GLenum mode, GLsizei count, GLenum type,
                                         const GLvoid* indices,
                                         std::optional<std::pair<GLuint, GLuint>> range,
                                         GLint base_vertex = 0, GLsizei instances = 1) {
  auto d = new_draw(c);
  const auto p = primitive(mode);
  const int size = type == GL_UNSIGNED_BYTE    ? 1
                   : type == GL_UNSIGNED_SHORT ? 2
                   : type == GL_UNSIGNED_INT   ? 4
                                               : 0;
  if (!p) {
    d->fail(GL_INVALID_ENUM, "mode is not a primitive");
    return d;
  }
  if (size == 0) {
    d->fail(GL_INVALID_ENUM, "type is not an unsigned index type");
    return d;
  }
  if (count < 0) {
    d->fail(GL_INVALID_VALUE, "count is negative");
    return d;
  }
  if (range && range->second < range->first) {
    d->fail(GL_INVALID_VALUE, "end is below start");
    return d;
  }
  if (!check_instances(c, instances, *d)) return d;
  const auto element_buffer =
      c.arrays.element_array_buffer != 0 ? c.buffers.find(c.arrays.element_array_buffer) : nullptr;
  d->primitive = *p;
  if ((!c.arrays.vertex.enabled && c.current_program == 0) || count == 0) return d;
  const unsigned char* base = static_cast<const unsigned char*>(indices);
  const auto bytes = static_cast<std::size_t>(count) * static_cast<std::size_t>(size);
  if (element_buffer != nullptr) {
    const auto offset = reinterpret_cast<std::uintptr_t>(indices);
    if (offset > element_buffer->data.size() || bytes > element_buffer->data.size() - offset) {
      d->fail(GL_INVALID_OPERATION, "the indices would be read past the end of their buffer");
      return d;
    }
    base = reinterpret_cast<const unsigned char*>(element_buffer->data.data()) + offset;
  } else if (base == nullptr) {
    d->fail(GL_INVALID_VALUE, "indices is null");
    return d;
  }
  // The elements the indices name, read once each: [lowest, highest], indices made relative.
  std::vector<std::uint32_t> index(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (size == 1) {
      index[i] = base[i];
    } else if (size == 2) {
      GLushort v;
      std::memcpy(&v, base + 2 * i, 2);
      index[i] = v;
    } else {
      std::memcpy(&index[i], base + 4 * i, 4);
    }
  }
  // The restart index (GL_PRIMITIVE_RESTART) marks where a primitive ends; the others, moved
  // by the base vertex, name elements.
  const bool restart = c.primitive_restart;
  std::uint32_t low = std::numeric_limits<std::uint32_t>::max(), high = 0;
  bool any = false;
  for (std::uint32_t& i : index) {
    if (restart && i == c.primitive_restart_index) {
      i = kRestart;
      d->restarts = true;
      continue;
    }
    const std::int64_t moved = static_cast<std::int64_t>(i) + base_vertex;
    if (moved < 0 || moved >= kRestart) {
      d->fail(GL_INVALID_OPERATION, "an index moved by the base vertex is out of range");
      return d;
    }
    i = static_cast<std::uint32_t>(moved);
    low = std::min(low, i);
    high = std::max(high, i);
    any = true;
  }
  if (!any) {
    d->indices.clear();
    return d;
  }
  read_range(c, low, static_cast<std::size_t>(high - low) + 1, *d);
  if (d->error != GL_NO_ERROR) return d;
  for (std::uint32_t& i : index)
    if (i != kRestart) i -= low;
  d->indices = std::move(index);
  return d;
}

// Draws the vertices of `d` through `indices`: each instance, with a program (whose
// gl_InstanceID and instanced arrays tell them apart) in one draw.
void draw_indices(Context& c, const ArrayDraw& d, std::span<const std::uint32_t> indices) {
  const VertexSource source = d.in_place ? *d.in_place : VertexSource(d.vertices);
  if (c.current_program != 0 && c.render_mode == GL_RENDER) {
    if (source.size() != 0) c.draw_program(d.primitive, source, indices, d.instances);
    return;
  }
  for (int k = 0; k < d.instances; ++k) c.draw(d.primitive, source, indices);
}

// Records or runs a draw whose vertices were read at the call; where indices restart
// primitives, one draw for each run of them between restarts.
void draw_command(const char* name, std::shared_ptr<ArrayDraw> d) {
  entry::command(name, [d](Context& c) {
    if (d->error != GL_NO_ERROR) return c.error(d->error, d->why);
    if (d->instances == 0 || (d->vertices.empty() && !d->in_place)) return;
    if (!d->restarts) return draw_indices(c, *d, d->indices);
    const std::span<const std::uint32_t> all = d->indices;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= all.size(); ++i) {
      if (i < all.size() && all[i] != kRestart) continue;
      if (i > start) draw_indices(c, *d, all.subspan(start, i - start));
      start = i + 1;
    }
  });
}

// The pointer calls: each checks its size, type and stride, then sets the array, keeping the
// buffer bound to GL_ARRAY_BUFFER (its data is then read at an offset of `pointer`).
template <typename TypeOk>
void pointer(const char* name, ArrayPointer& (*array)(Context&), GLint size, bool size_ok,
             GLenum type, TypeOk type_ok, GLsizei stride, const GLvoid* p) {
  entry::immediate(name, [=](Context& c) {
    if (!size_ok) return c.error(GL_INVALID_VALUE, "size is not one the array takes");
    if (!type_ok(type)) return c.invalid_enum("type", type);
    if (stride < 0) return c.error(GL_INVALID_VALUE, "stride is negative");
    ArrayPointer& a = array(c);
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = p;
    a.buffer_name = c.arrays.array_buffer;
    a.buffer = a.buffer_name != 0 ? c.buffers.find(a.buffer_name) : nullptr;
  });
}

bool signed_types(GLenum t) {
  return t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
}
bool normal_types(GLenum t) {
  return t == GL_BYTE || signed_types(t);
}
bool color_types(GLenum t) {
  return type_bytes(t) != 0;
}
bool float_types(GLenum t) {
  return t == GL_FLOAT || t == GL_DOUBLE;
}

// The array a client-state capability names, or null.
ArrayPointer* client_array(Context& c, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &c.arrays.vertex;
    case GL_NORMAL_ARRAY:
      return &c.arrays.normal;
    case GL_COLOR_ARRAY:
      return &c.arrays.color;
    case GL_SECONDARY_COLOR_ARRAY:
      return &c.arrays.secondary_color;
    case GL_FOG_COORD_ARRAY:
      return &c.arrays.fog_coord;
    case GL_EDGE_FLAG_ARRAY:
      return &c.arrays.edge_flag;
    case GL_INDEX_ARRAY:
      return &c.arrays.index;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.arrays.active_tex_coords();
    default:
      return nullptr;
  }
}

ArrayPointer& tex_coord_array(Context& c) {
  return c.arrays.active_tex_coords();
}

}  // namespace

}  // namespace facet::gl

using facet::gl::ArrayPointer;
using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glVertexPointer", [](Context& c) -> ArrayPointer& { return c.arrays.vertex; }, size,
      size >= 2 && size <= 4, type, gl::signed_types, stride, p);
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glNormalPointer", [](Context& c) -> ArrayPointer& { return c.arrays.normal; }, 3, true, type,
      gl::normal_types, stride, p);
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glColorPointer", [](Context& c) -> ArrayPointer& { return c.arrays.color; }, size,
      size == 3 || size == 4, type, gl::color_types, stride, p);
}
void glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glSecondaryColorPointer",
      [](Context& c) -> ArrayPointer& { return c.arrays.secondary_color; }, size, size == 3, type,
      gl::color_types, stride, p);
}
void glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glFogCoordPointer", [](Context& c) -> ArrayPointer& { return c.arrays.fog_coord; }, 1, true,
      type, gl::float_types, stride, p);
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer("glTexCoordPointer", gl::tex_coord_array, size, size >= 1 && size <= 4, type,
              gl::signed_types, stride, p);
}
// Colour indices (GL_UNSIGNED_BYTE, SHORT, INT, FLOAT, DOUBLE): kept, unused in RGBA mode.
void glIndexPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glIndexPointer", [](Context& c) -> ArrayPointer& { return c.arrays.index; }, 1, true, type,
      [](GLenum t) {
        return t == GL_UNSIGNED_BYTE || t == GL_SHORT || t == GL_INT || t == GL_FLOAT ||
               t == GL_DOUBLE;
      },
      stride, p);
}
void glEdgeFlagPointer(GLsizei stride, const GLvoid* p) {
  gl::pointer(
      "glEdgeFlagPointer", [](Context& c) -> ArrayPointer& { return c.arrays.edge_flag; }, 1, true,
      GL_UNSIGNED_BYTE, [](GLenum) { return true; }, stride, p);
}

void glEnableClientState(GLenum array) {
  entry::immediate("glEnableClientState", [=](Context& c) {
    ArrayPointer* a = gl::client_array(c, array);
    if (a == nullptr) return c.invalid_enum("array", array);
    a->enabled = true;
  });
}

void glDisableClientState(GLenum array) {
  entry::immediate("glDisableClientState", [=](Context& c) {
    ArrayPointer* a = gl::client_array(c, array);
    if (a == nullptr) return c.invalid_enum("array", array);
    a->enabled = false;
  });
}

void glClientActiveTexture(GLenum texture) {
  entry::immediate("glClientActiveTexture", [=](Context& c) {
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + facet::gl::kMaxTextureUnits)
      return c.invalid_enum("texture unit", texture);
    c.arrays.client_active_texture = texture;
  });
}

void glGetPointerv(GLenum pname, GLvoid** params) {
  entry::immediate("glGetPointerv", [=](Context& c) {
    const ArrayPointer* a = nullptr;
    switch (pname) {
      case GL_VERTEX_ARRAY_POINTER:
        a = &c.arrays.vertex;
        break;
      case GL_NORMAL_ARRAY_POINTER:
        a = &c.arrays.normal;
        break;
      case GL_COLOR_ARRAY_POINTER:
        a = &c.arrays.color;
        break;
      case GL_SECONDARY_COLOR_ARRAY_POINTER:
        a = &c.arrays.secondary_color;
        break;
      case GL_FOG_COORD_ARRAY_POINTER:
        a = &c.arrays.fog_coord;
        break;
      case GL_EDGE_FLAG_ARRAY_POINTER:
        a = &c.arrays.edge_flag;
        break;
      case GL_INDEX_ARRAY_POINTER:
        a = &c.arrays.index;
        break;
      case GL_TEXTURE_COORD_ARRAY_POINTER:
        a = &c.arrays.active_tex_coords();
        break;
      default:
        return c.invalid_enum("pname", pname);
    }
    *params = const_cast<GLvoid*>(a->pointer);
  });
}

void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  // The layouts of GL 1.5 table 2.5: which arrays, their sizes, the colour's type, and the
  // offsets of the colour, normal and vertex in each element.
  struct Layout {
    GLenum format;
    int tex, color;
    GLenum color_type;
    bool normal;
    int vertex;
    int pc, pn, pv, s;
  };
  constexpr int f = sizeof(GLfloat), cub = 4 * sizeof(GLubyte);
  static const Layout kLayouts[] = {
      {GL_V2F, 0, 0, 0, false, 2, 0, 0, 0, 2 * f},
      {GL_V3F, 0, 0, 0, false, 3, 0, 0, 0, 3 * f},
      {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, cub, cub + 2 * f},
      {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, cub, cub + 3 * f},
      {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 3 * f, 6 * f},
      {GL_N3F_V3F, 0, 0, 0, true, 3, 0, 0, 3 * f, 6 * f},
      {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 4 * f, 7 * f, 10 * f},
      {GL_T2F_V3F, 2, 0, 0, false, 3, 0, 0, 2 * f, 5 * f},
      {GL_T4F_V4F, 4, 0, 0, false, 4, 0, 0, 4 * f, 8 * f},
      {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * f, 0, cub + 2 * f, cub + 5 * f},
      {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 2 * f, 0, 5 * f, 8 * f},
      {GL_T2F_N3F_V3F, 2, 0, 0, true, 3, 0, 2 * f, 5 * f, 8 * f},
      {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 2 * f, 6 * f, 9 * f, 12 * f},
      {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 4 * f, 8 * f, 11 * f, 15 * f},
  };
  entry::immediate("glInterleavedArrays", [=](Context& c) {
    const Layout* l = nullptr;
    for (const Layout& k : kLayouts)
      if (k.format == format) l = &k;
    if (l == nullptr) return c.invalid_enum("format", format);
    if (stride < 0) return c.error(GL_INVALID_VALUE, "stride is negative");
    const GLsizei step = stride != 0 ? stride : l->s;
    const auto* base = static_cast<const unsigned char*>(pointer);
    const GLuint buffer = c.arrays.array_buffer;
    auto set = [&](ArrayPointer& a, bool on, GLint size, GLenum type, int offset) {
      a.enabled = on;
      if (!on) return;
      a.size = size;
      a.type = type;
      a.stride = step;
      a.pointer = base + offset;
      a.buffer_name = buffer;
      a.buffer = buffer != 0 ? c.buffers.find(buffer) : nullptr;
    };
    set(c.arrays.active_tex_coords(), l->tex != 0, l->tex, GL_FLOAT, 0);
    set(c.arrays.color, l->color != 0, l->color, l->color_type, l->pc);
    set(c.arrays.normal, l->normal, 3, GL_FLOAT, l->pn);
    set(c.arrays.vertex, true, l->vertex, GL_FLOAT, l->pv);
    c.arrays.edge_flag.enabled = false;
    c.arrays.secondary_color.enabled = false;
    c.arrays.fog_coord.enabled = false;
  });
}

void glArrayElement(GLint i) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  // Element i now (a display list keeps its values): its attributes become current, then, with
  // the vertex array enabled, it is a vertex.
  auto v = std::make_shared<facet::gl::FixedVertex>();
  const bool ok =
      i >= 0 && gl::fetch_vertex(c->arrays, static_cast<std::size_t>(i), c->current_vertex(), *v);
  const bool vertex = c->arrays.vertex.enabled;
  entry::command(
      "glArrayElement",
      [=](Context& ctx) {
        if (!ok) return ctx.error(GL_INVALID_OPERATION, "the element lies outside its arrays");
        const unsigned changing = gl::differing_attributes(*v, ctx.current);
        for (int a = 0; changing >> a != 0; ++a)
          if ((changing >> a & 1) != 0) ctx.attribute_changes(a);
        ctx.current.color = v->color;
        ctx.current.secondary_color = v->secondary_color;
        ctx.current.normal = v->normal;
        ctx.current.fog_coord = v->fog_coord;
        ctx.current.tex_coords = v->tex_coords;
        ctx.current.edge_flag = v->edge_flag;
        ctx.track_color_material();
        if (vertex && ctx.inside_begin_end()) ctx.vertex(v->position);
      },
      entry::kInside);
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawArrays", gl::draw_arrays(*c, mode, first, count));
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawElements",
                   gl::draw_elements(*c, mode, count, type, indices, std::nullopt));
}

void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                         const GLvoid* indices) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawRangeElements",
                   gl::draw_elements(*c, mode, count, type, indices, std::pair{start, end}));
}

void glDrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei instancecount) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawArraysInstanced", gl::draw_arrays(*c, mode, first, count, instancecount));
}

void glDrawElementsInstanced(GLenum mode, GLsizei count, GLenum type, const void* indices,
                             GLsizei instancecount) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawElementsInstanced", gl::draw_elements(*c, mode, count, type, indices,
                                                                std::nullopt, 0, instancecount));
}

void glDrawElementsBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                              GLint basevertex) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command("glDrawElementsBaseVertex",
                   gl::draw_elements(*c, mode, count, type, indices, std::nullopt, basevertex));
}

void glDrawRangeElementsBaseVertex(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                   GLenum type, const void* indices, GLint basevertex) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command(
      "glDrawRangeElementsBaseVertex",
      gl::draw_elements(*c, mode, count, type, indices, std::pair{start, end}, basevertex));
}

void glDrawElementsInstancedBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                       GLsizei instancecount, GLint basevertex) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  gl::draw_command(
      "glDrawElementsInstancedBaseVertex",
      gl::draw_elements(*c, mode, count, type, indices, std::nullopt, basevertex, instancecount));
}

void glMultiDrawElementsBaseVertex(GLenum mode, const GLsizei* count, GLenum type,
                                   const void* const* indices, GLsizei drawcount,
                                   const GLint* basevertex) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  if (drawcount < 0) {
    entry::command("glMultiDrawElementsBaseVertex",
                   [](Context& ctx) { ctx.error(GL_INVALID_VALUE, "drawcount is negative"); });
    return;
  }
  for (GLsizei i = 0; i < drawcount; ++i)
    gl::draw_command(
        "glMultiDrawElementsBaseVertex",
        gl::draw_elements(*c, mode, count[i], type, indices[i], std::nullopt, basevertex[i]));
}

void glPrimitiveRestartIndex(GLuint index) {
  entry::command("glPrimitiveRestartIndex", [=](Context& c) { c.primitive_restart_index = index; });
}

void glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  if (primcount < 0) {
    entry::command("glMultiDrawArrays",
                   [](Context& ctx) { ctx.error(GL_INVALID_VALUE, "primcount is negative"); });
    return;
  }
  for (GLsizei i = 0; i < primcount; ++i)
    gl::draw_command("glMultiDrawArrays", gl::draw_arrays(*c, mode, first[i], count[i]));
}

void glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                         const GLvoid* const* indices, GLsizei primcount) {
  Context* c = facet::gl::current_context();
  if (c == nullptr) return;
  if (primcount < 0) {
    entry::command("glMultiDrawElements",
                   [](Context& ctx) { ctx.error(GL_INVALID_VALUE, "primcount is negative"); });
    return;
  }
  for (GLsizei i = 0; i < primcount; ++i)
    gl::draw_command("glMultiDrawElements",
                     gl::draw_elements(*c, mode, count[i], type, indices[i], std::nullopt));
}

}  // extern "C"
