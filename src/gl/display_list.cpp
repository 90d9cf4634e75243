// Display lists: the names, compiling (glNewList, glEndList) and running them (glCallList,
// glCallLists with glListBase), GL 1.5 §5.4.
#include "facet/gl/display_list.hpp"

#include <cstring>
#include <limits>

#include "entry.hpp"

namespace facet::gl {

GLuint DisplayLists::generate(GLsizei range) {
  // The lowest run of `range` free names above 0.
  GLuint first = 1;
  for (const auto& [name, list] : lists_) {
    if (name >= first + static_cast<GLuint>(range)) break;
    if (name >= first) first = name + 1;
  }
  if (first > std::numeric_limits<GLuint>::max() - static_cast<GLuint>(range)) return 0;
  auto empty = std::make_shared<const DisplayList>();
  for (GLuint i = 0; i < static_cast<GLuint>(range); ++i) lists_.emplace(first + i, empty);
  return first;
}

std::shared_ptr<const DisplayList> DisplayLists::find(GLuint name) const {
  const auto it = lists_.find(name);
  return it == lists_.end() ? nullptr : it->second;
}

void DisplayLists::remove(GLuint first, GLsizei range) {
  const GLuint last = first + static_cast<GLuint>(range);  // may wrap: then up to the end
  auto it = lists_.lower_bound(first);
  while (it != lists_.end() && (last < first || it->first < last)) it = lists_.erase(it);
}

void DisplayLists::start(GLuint name, GLenum mode) {
  compiling_ = Compiling{name, mode, {}};
}

void DisplayLists::finish() {
  lists_[compiling_->name] = std::make_shared<const DisplayList>(std::move(compiling_->commands));
  compiling_.reset();
}

namespace entry {

void run_list_command(Context& c, const ListCommand& command) {
  if (!command.inside_begin_end && c.inside_begin_end()) {
    c.set_function(command.function);
    c.error(GL_INVALID_OPERATION, "called between glBegin and glEnd");
    c.set_function("");
    return;
  }
  run(c, command.function, command.run);
}

}  // namespace entry

namespace {

void call_list(Context& c, GLuint name) {
  // Nested calls deeper than GL_MAX_LIST_NESTING are ignored (GL 1.5 §5.4).
  if (c.lists().nesting >= kMaxListNesting) return;
  const auto list = c.lists().find(name);
  if (list == nullptr) return;  // an unused name does nothing
  ++c.lists().nesting;
  for (const ListCommand& command : *list) entry::run_list_command(c, command);
  --c.lists().nesting;
}

// Element i of glCallLists' array as an offset from the list base.
bool list_offset(GLenum type, const void* lists, GLsizei i, GLuint& out) {
  const auto* b = static_cast<const unsigned char*>(lists);
  const auto at = static_cast<std::size_t>(i);
  switch (type) {
    case GL_BYTE:
      out = static_cast<GLuint>(static_cast<GLint>(static_cast<const GLbyte*>(lists)[at]));
      return true;
    case GL_UNSIGNED_BYTE:
      out = b[at];
      return true;
    case GL_SHORT: {
      GLshort v;
      std::memcpy(&v, b + 2 * at, 2);
      out = static_cast<GLuint>(static_cast<GLint>(v));
      return true;
    }
    case GL_UNSIGNED_SHORT: {
      GLushort v;
      std::memcpy(&v, b + 2 * at, 2);
      out = v;
      return true;
    }
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT: {
      if (type == GL_FLOAT) {
        GLfloat v;
        std::memcpy(&v, b + 4 * at, 4);
        out = static_cast<GLuint>(static_cast<GLint>(v));
      } else {
        std::memcpy(&out, b + 4 * at, 4);
      }
      return true;
    }
    // Big-endian byte sequences of 2, 3 or 4 bytes: name = b0·256ⁿ⁻¹ + … (GL 1.5 table 5.7).
    case GL_2_BYTES:
      out = GLuint{b[2 * at]} << 8 | b[2 * at + 1];
      return true;
    case GL_3_BYTES:
      out = GLuint{b[3 * at]} << 16 | GLuint{b[3 * at + 1]} << 8 | b[3 * at + 2];
      return true;
    case GL_4_BYTES:
      out = GLuint{b[4 * at]} << 24 | GLuint{b[4 * at + 1]} << 16 | GLuint{b[4 * at + 2]} << 8 |
            b[4 * at + 3];
      return true;
    default:
      return false;
  }
}

bool list_type(GLenum type) {
  GLuint unused;
  const unsigned char zero[4] = {};
  return list_offset(type, zero, 0, unused);
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

GLuint glGenLists(GLsizei range) {
  return entry::query<GLuint>("glGenLists", 0, [=](Context& c) -> GLuint {
    if (range < 0) {
      c.error(GL_INVALID_VALUE, "range is negative");
      return 0;
    }
    if (range == 0) return 0;
    return c.lists().generate(range);
  });
}

void glDeleteLists(GLuint list, GLsizei range) {
  entry::immediate("glDeleteLists", [=](Context& c) {
    if (range < 0) return c.error(GL_INVALID_VALUE, "range is negative");
    c.lists().remove(list, range);
  });
}

GLboolean glIsList(GLuint list) {
  return entry::query<GLboolean>("glIsList", GL_FALSE, [=](Context& c) -> GLboolean {
    return c.lists().exists(list) ? GL_TRUE : GL_FALSE;
  });
}

void glNewList(GLuint list, GLenum mode) {
  entry::immediate("glNewList", [=](Context& c) {
    if (list == 0) return c.error(GL_INVALID_VALUE, "list 0 is not a name");
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c.invalid_enum("mode", mode);
    if (c.lists().compiling())
      return c.error(GL_INVALID_OPERATION, "a list is already being compiled");
    c.lists().start(list, mode);
  });
}

void glEndList() {
  entry::immediate("glEndList", [](Context& c) {
    if (!c.lists().compiling()) return c.error(GL_INVALID_OPERATION, "no list is being compiled");
    c.lists().finish();
  });
}

void glListBase(GLuint base) {
  entry::command("glListBase", [=](Context& c) { c.list.base = base; });
}

void glCallList(GLuint list) {
  entry::command(
      "glCallList", [=](Context& c) { gl::call_list(c, list); }, entry::Placement::kInsideBeginEnd);
}

void glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  if (n < 0 || !gl::list_type(type) || lists == nullptr || n == 0) {
    entry::command(
        "glCallLists",
        [=](Context& c) {
          if (n < 0) return c.error(GL_INVALID_VALUE, "n is negative");
          if (!gl::list_type(type)) return c.invalid_enum("type", type);
        },
        entry::Placement::kInsideBeginEnd);
    return;
  }
  // A list keeps the names themselves, not the caller's array.
  std::vector<GLuint> offsets(static_cast<std::size_t>(n));
  for (GLsizei i = 0; i < n; ++i)
    gl::list_offset(type, lists, i, offsets[static_cast<std::size_t>(i)]);
  entry::command(
      "glCallLists",
      [offsets = std::move(offsets)](Context& c) {
        const GLuint base = c.list.base;
        for (GLuint offset : offsets) gl::call_list(c, base + offset);
      },
      entry::Placement::kInsideBeginEnd);
}

}  // extern "C"
