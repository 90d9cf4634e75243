// The `facet` command line as a function, so tests can run it in-process.
//
// Exit statuses: 0 success, 1 bad input or IO failure, 2 usage error. Every error is one line on
// `err`, starting with "facet: ".
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace facet::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInput = 1;
inline constexpr int kExitUsage = 2;

// `args` excludes the program name.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace facet::cli
