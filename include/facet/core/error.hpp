// facet::Error — the one exception type Facet's public functions throw.
//
// Public functions validate their arguments and throw an Error whose message names the argument
// and its value; inner loops assume validated input. The kind tells the CLI which exit status to
// use: invalid arguments are usage errors (2), bad input files and IO failures are 1.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace facet {

enum class ErrorKind {
  kInvalidArgument,  // a caller passed a value outside the function's domain
  kInput,            // a file or stream could not be parsed, or is too large
  kIo,               // the operating system refused to open, read or write a file
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

// Concatenates values with operator<< into one string: str_cat("width ", w, " is too large").
template <typename... Args>
std::string str_cat(Args&&... args) {
  std::ostringstream out;
  (out << ... << std::forward<Args>(args));
  return out.str();
}

// Throws kInvalidArgument with the message "NAME = VALUE: WHY".
template <typename T>
[[noreturn]] void throw_invalid_argument(const char* name, const T& value, const std::string& why) {
  throw Error(ErrorKind::kInvalidArgument, str_cat(name, " = ", value, ": ", why));
}

}  // namespace facet
