// Running the CLI in-process from a test: the exit status, or the parsed JSON it printed.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"

namespace facet::cli::testing {

inline int status_of(const std::vector<std::string>& args, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int status = run(args, out, err);
  if (err_text) *err_text = err.str();
  return status;
}

// Runs `args` with --json inserted after the first two words (the command and subcommand, so it
// precedes any "--" separator) and expects success.
inline nlohmann::json run_json(std::vector<std::string> args) {
  args.insert(args.begin() + std::min<std::ptrdiff_t>(2, std::ssize(args)), "--json");
  std::ostringstream out, err;
  const int status = run(args, out, err);
  EXPECT_EQ(status, kExitOk) << err.str();
  return status == kExitOk ? nlohmann::json::parse(out.str()) : nlohmann::json();
}

}  // namespace facet::cli::testing
