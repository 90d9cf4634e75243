// Running a test program in a process of its own, on the system's libraries or, with
// LD_LIBRARY_PATH at the build's drop-in libraries, on Facet's: what the GL and GLUT program
// tests compare.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace facet::testing {

struct ProgramRun {
  int status = -1;     // the exit status (128 + the signal for a killed one; −1: not started)
  std::string output;  // stdout
  std::string errors;  // stderr
};

// Runs `path` with `args`, stdout and stderr kept in `dir`/TAG.txt and TAG.err; on Facet when
// `dropin` is set, else on the system's libraries; `extra` adds NAME=VALUE entries to the
// environment, each in place of an inherited one of its name.
ProgramRun run_program(const std::string& path, const std::vector<std::string>& args,
                       const std::filesystem::path& dir, const std::string& tag, bool dropin,
                       const std::vector<std::string>& extra = {});

}  // namespace facet::testing
