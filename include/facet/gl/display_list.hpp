// Display lists (GL 1.5 §5.4): the names in use, the lists' commands, and the list being
// compiled between glNewList and glEndList. A command is the entry point's work with its
// arguments bound (the entry-point helpers record it instead of running it); glCallList runs
// the commands in order, as if they were called, errors included. A list being compiled
// replaces the list of its name only at glEndList.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>

namespace facet::gl {

class Context;

struct ListCommand {
  const char* function;   // the entry point, for errors
  bool inside_begin_end;  // may run between glBegin and glEnd
  std::function<void(Context&)> run;
};

using DisplayList = std::vector<ListCommand>;

class DisplayLists {
 public:
  // glGenLists: the first of `range` consecutive unused names, each now an empty list; 0 when
  // there are not so many.
  GLuint generate(GLsizei range);
  bool exists(GLuint name) const { return lists_.count(name) != 0; }
  // Held by the caller while it runs, so a list that deletes itself runs to its end.
  std::shared_ptr<const DisplayList> find(GLuint name) const;
  void remove(GLuint first, GLsizei range);

  bool compiling() const noexcept { return compiling_.has_value(); }
  GLuint compiling_name() const noexcept { return compiling_ ? compiling_->name : 0; }
  GLenum compile_mode() const noexcept { return compiling_ ? compiling_->mode : 0; }
  void start(GLuint name, GLenum mode);
  void record(ListCommand command) { compiling_->commands.push_back(std::move(command)); }
  void finish();

  // How deeply glCallList calls nest now (bounded by GL_MAX_LIST_NESTING).
  int nesting = 0;

 private:
  struct Compiling {
    GLuint name;
    GLenum mode;
    DisplayList commands;
  };
  std::map<GLuint, std::shared_ptr<const DisplayList>> lists_;
  std::optional<Compiling> compiling_;
};

}  // namespace facet::gl
