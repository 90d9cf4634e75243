// Test programs in processes of their own (program_run.hpp).
#include "support/program_run.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>
#include <string_view>

#include "support/paths.hpp"

extern char** environ;

namespace facet::testing {

namespace {

// A sanitizer's options ("NAME=a=1:suppressions=FILE:b=2") without the suppressions.
std::string without_suppressions(std::string_view entry) {
  const std::size_t eq = entry.find('=');
  std::string out(entry.substr(0, eq + 1));
  std::string_view rest = entry.substr(eq + 1);
  bool first = true;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string_view option = rest.substr(0, colon);
    if (!option.starts_with("suppressions=")) {
      if (!first) out += ':';
      out += option;
      first = false;
    }
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return out;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

ProgramRun run_program(const std::string& path, const std::vector<std::string>& args,
                       const std::filesystem::path& dir, const std::string& tag, bool dropin,
                       const std::vector<std::string>& extra) {
  const std::filesystem::path output = dir / (tag + ".txt");
  const std::filesystem::path errors = dir / (tag + ".err");
  // (An entry of `extra` replaces the inherited one of its name: getenv finds the first.)
  const auto replaced = [&](std::string_view entry) {
    const std::string_view name = entry.substr(0, entry.find('=') + 1);
    for (const std::string& x : extra)
      if (std::string_view(x).starts_with(name)) return true;
    return false;
  };
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    if (entry.starts_with("LD_LIBRARY_PATH=") || replaced(entry)) continue;
    // The sanitizers' suppressions name Mesa's libraries, whose leaks and futexes they must
    // overlook; on Facet the libraries of those names are Facet's, which they must not.
    if (dropin && (entry.starts_with("LSAN_OPTIONS=") || entry.starts_with("TSAN_OPTIONS=")))
      env.push_back(without_suppressions(entry));
    else
      env.emplace_back(entry);
  }
  if (dropin) env.push_back("LD_LIBRARY_PATH=" + build_dir() + "/dropin");
  env.insert(env.end(), extra.begin(), extra.end());
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> arguments{path};
  arguments.insert(arguments.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ProgramRun run;
  const int spawned = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return run;
  int status = 0;
  waitpid(pid, &status, 0);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.output = read_text(output);
  run.errors = read_text(errors);
  return run;
}

}  // namespace facet::testing
