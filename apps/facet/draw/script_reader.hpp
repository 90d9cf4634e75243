// Reading a draw script: lines split into words (double-quoted strings may hold spaces, with \"
// and \\ escapes; a '#' first on a line or followed by a blank starts a comment, so that #rrggbb
// colours still read as words), and typed access to a command's arguments with errors
// that say which argument was wrong.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "facet/core/pixel_format.hpp"

namespace facet::draw {

struct Word {
  std::string text;
  bool quoted = false;
};

// The words of one line; throws Error (kInput) for an unterminated string.
std::vector<Word> split_words(std::string_view line);

// A colour: a name (black, white, red, green, blue, yellow, cyan, magenta, grey, orange,
// purple, brown, pink, navy, teal, olive, maroon), #rgb, #rrggbb, #rrggbbaa, or r,g,b[,a] in
// 0–255. Throws kInput naming the text.
Rgba8 parse_color(std::string_view text);

// The arguments of one command, consumed front to back.
class Arguments {
 public:
  Arguments(std::string command, std::vector<Word> words, std::size_t first)
      : command_(std::move(command)), words_(std::move(words)), next_(first) {}

  bool empty() const noexcept { return next_ >= words_.size(); }
  std::size_t remaining() const noexcept { return empty() ? 0 : words_.size() - next_; }
  // The next word without consuming it, if any and not quoted.
  std::optional<std::string> peek() const;
  // Consumes the next word if it is `keyword`.
  bool accept(std::string_view keyword);

  std::string word(const char* what);
  std::string string(const char* what);  // a quoted string or a plain word
  double number(const char* what);       // finite, within ±1e15
  int integer(const char* what, int lo, int hi);
  Rgba8 color(const char* what);
  // One of `choices`, returning its index.
  int choice(const char* what, std::initializer_list<std::string_view> choices);
  // The rest as numbers (at least `min_count`, and a multiple of `multiple`).
  std::vector<double> numbers(const char* what, std::size_t min_count, std::size_t multiple);
  // A quoted list of numbers separated by blanks or commas, such as "0 0 0 1 2 2 2".
  std::vector<double> number_list(const char* what);
  // Throws when arguments are left over.
  void finish() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string command_;
  std::vector<Word> words_;
  std::size_t next_;
};

}  // namespace facet::draw
