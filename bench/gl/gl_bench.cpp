// The GL benchmark: one OSMesa client binary (gl_triangles.c, built against Debian's Mesa) run
// on Mesa's llvmpipe and, with LD_LIBRARY_PATH at the drop-in libraries, on Facet, in turn, for
// each submission path (a vertex buffer object, glBegin/glEnd, the vertex buffer with a texture,
// and GLSL programs: a passthrough one and per-fragment Blinn–Phong from four lights), triangle
// size and thread count, `rounds` times each (Mesa and Facet alternating, so that a
// machine whose speed drifts slows both alike); prints the median of each one's frame times
// and Facet's speed over Mesa's, and for the GLSL modes the median time of compiling and linking
// the program, and the passthrough program's time over the vertex buffer's fixed function (the
// same work through Facet's C++ shaders).
//
//   facet_gl_bench [--count N] [--frames F] [--rounds R] [--sizes 10,50] [--threads 1,2]
//                  [--modes vbo,immediate,textured,glsl,phong]
//
// The client and the libraries are found beside this program: bench/gl_triangles and dropin/
// of the same build folder. Mesa's threads are set with LP_NUM_THREADS, Facet's with
// FACET_THREADS.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

std::vector<std::string> items(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::vector<int> numbers(const std::string& list) {
  std::vector<int> out;
  for (const std::string& item : items(list)) out.push_back(std::atoi(item.c_str()));
  return out;
}

// The compile and link time a GLSL mode's line ends with, 0 where it has none.
double compile_ms(const std::string& line) {
  const std::string key = "compile and link ";
  const std::size_t at = line.find(key);
  return at == std::string::npos ? 0.0 : std::atof(line.c_str() + at + key.size());
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Runs the client with `env` before it and returns its line ("12.345 ms/frame  renderer").
std::string run(const std::string& env, const std::string& client, const std::string& args) {
  const std::string command = env + " '" + client + "' " + args;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return "";
  char line[256] = {};
  const bool got = std::fgets(line, sizeof line, p) != nullptr;
  const int status = pclose(p);
  if (!got || status != 0) {
    std::fprintf(stderr, "facet_gl_bench: %s failed\n", command.c_str());
    std::exit(1);
  }
  std::string s(line);
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 100000, frames = 9, rounds = 3;
  std::vector<int> sizes{10, 50}, threads{1, 2};
  std::vector<std::string> modes{"vbo", "immediate", "textured", "glsl", "phong"};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--count")
      count = std::atoi(v.c_str());
    else if (a == "--frames")
      frames = std::atoi(v.c_str());
    else if (a == "--rounds")
      rounds = std::max(1, std::atoi(v.c_str()));
    else if (a == "--sizes")
      sizes = numbers(v);
    else if (a == "--threads")
      threads = numbers(v);
    else if (a == "--modes")
      modes = items(v);
    else {
      std::fprintf(stderr, "facet_gl_bench: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::map<std::tuple<std::string, int, int>, double> facet_times;  // by mode, size, threads
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string client = (self.parent_path() / "gl_triangles").string();
  const std::string dropin = (self.parent_path().parent_path() / "dropin").string();
  for (const std::string& mode : modes) {
    for (int size : sizes) {
      for (int t : threads) {
        const std::string args = "--count " + std::to_string(count) + " --size " +
                                 std::to_string(size) + " --frames " + std::to_string(frames) +
                                 " --mode " + mode;
        std::vector<double> mesa, facet, mesa_compile, facet_compile;
        for (int r = 0; r < rounds; ++r) {
          const std::string on_mesa = run("LP_NUM_THREADS=" + std::to_string(t), client, args);
          const std::string on_facet =
              run("FACET_THREADS=" + std::to_string(t) + " LD_LIBRARY_PATH='" + dropin + "'",
                  client, args);
          mesa.push_back(std::atof(on_mesa.c_str()));
          facet.push_back(std::atof(on_facet.c_str()));
          mesa_compile.push_back(compile_ms(on_mesa));
          facet_compile.push_back(compile_ms(on_facet));
        }
        const double m = median(mesa), f = median(facet);
        facet_times[{mode, size, t}] = f;
        std::printf(
            "%-9s %3d px, %d thread%s: mesa %8.3f ms, facet %8.3f ms, facet speed / mesa "
            "speed %.2f",
            mode.c_str(), size, t, t == 1 ? " " : "s", m, f, f > 0 ? m / f : 0.0);
        if (median(facet_compile) > 0)
          std::printf("; compile and link: mesa %.2f ms, facet %.2f ms", median(mesa_compile),
                      median(facet_compile));
        // The passthrough program does what the vertex buffer's fixed function does (smooth
        // colours, depth test): Facet's GLSL against its own C++ shaders on the same work.
        if (const auto fixed = facet_times.find({"vbo", size, t});
            mode == "glsl" && fixed != facet_times.end())
          std::printf("; facet glsl time / fixed-function time %.2f", f / fixed->second);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
