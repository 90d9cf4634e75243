// A line-by-line OBJ reader.
#include "facet/geom/obj_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"

namespace facet::geom {
namespace {

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) w.push_back(line.substr(start, i - start));
  }
  return w;
}

struct Reader {
  const std::string& name;
  int line = 0;

  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ErrorKind::kInput, str_cat(name, ":", line, ": ", why));
  }

  float number(std::string_view s) const {
    const std::string copy(s);
    char* end = nullptr;
    const double v = std::strtod(copy.c_str(), &end);
    if (copy.empty() || end != copy.c_str() + copy.size() || !std::isfinite(v) ||
        std::abs(v) > 3e38) {
      fail(str_cat("'", s, "' is not a finite number"));
    }
    return static_cast<float>(v);
  }

  // A 1-based (or negative, from the end) index into `count` elements, as 0-based.
  std::uint32_t index(std::string_view s, std::size_t count, const char* what) const {
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v == 0)
      fail(str_cat("bad ", what, " index '", s, "'"));
    const long long resolved = v > 0 ? v - 1 : static_cast<long long>(count) + v;
    if (resolved < 0 || resolved >= static_cast<long long>(count))
      fail(str_cat(what, " index ", v, " refers past the ", count, " defined so far"));
    return static_cast<std::uint32_t>(resolved);
  }
};

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& name) {
  Reader r{name};
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> colors;
  bool any_color = false;
  // OBJ indexes positions and normals separately; a mesh vertex is a (position, normal) pair.
  struct Corner {
    std::uint32_t p, n;
  };
  std::vector<Corner> corners;
  std::vector<std::uint32_t> face;
  Mesh mesh;
  bool any_normal = false;
  std::vector<std::int64_t> vertex_of;  // position index → mesh vertex when the normal matches
  auto vertex = [&](Corner c) {
    // Share a mesh vertex between faces when position and normal agree (the common case of
    // files whose v and vn correspond).
    if (static_cast<std::size_t>(c.p) < vertex_of.size() && vertex_of[c.p] >= 0) {
      const auto v = static_cast<std::uint32_t>(vertex_of[c.p]);
      if (corners[v].n == c.n) return v;
    }
    const auto v = static_cast<std::uint32_t>(corners.size());
    corners.push_back(c);
    if (vertex_of.size() <= c.p) vertex_of.resize(c.p + 1, -1);
    vertex_of[c.p] = v;
    return v;
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++r.line;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::vector<std::string_view> w = words_of(line);
    if (w.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (w[0] == "v") {
      if (w.size() != 4 && w.size() != 5 && w.size() != 7)
        r.fail("'v' takes x y z [w] or x y z r g b");
      positions.push_back({r.number(w[1]), r.number(w[2]), r.number(w[3])});
      if (w.size() == 5) {
        const float wv = r.number(w[4]);
        if (wv == 0) r.fail("'v' has w = 0");
        positions.back() /= wv;
      }
      if (w.size() == 7) {
        colors.resize(positions.size() - 1, glm::vec4(1));
        colors.push_back({r.number(w[4]), r.number(w[5]), r.number(w[6]), 1});
        any_color = true;
      } else if (any_color) {
        colors.push_back(glm::vec4(1));
      }
    } else if (w[0] == "vn") {
      if (w.size() != 4) r.fail("'vn' takes x y z");
      normals.push_back({r.number(w[1]), r.number(w[2]), r.number(w[3])});
    } else if (w[0] == "f") {
      if (w.size() < 4) r.fail("a face needs at least 3 vertices");
      face.clear();
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string_view item = w[k];
        const std::size_t s1 = item.find('/');
        const std::uint32_t p = r.index(item.substr(0, s1), positions.size(), "position");
        std::uint32_t n = UINT32_MAX;
        if (s1 != std::string_view::npos) {
          const std::size_t s2 = item.find('/', s1 + 1);
          if (s2 != std::string_view::npos && s2 + 1 < item.size()) {
            n = r.index(item.substr(s2 + 1), normals.size(), "normal");
            any_normal = true;
          }
        }
        face.push_back(vertex({p, n}));
      }
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
      }
    } else if (w[0] == "vt" || w[0] == "vp" || w[0] == "g" || w[0] == "o" || w[0] == "s" ||
               w[0] == "usemtl" || w[0] == "mtllib" || w[0] == "l" || w[0] == "p") {
      // Not used here.
    } else {
      r.fail(str_cat("unknown statement '", w[0], "'"));
    }
    if (end == text.size()) break;
  }
  for (const Corner& c : corners) {
    mesh.positions.push_back(positions[c.p]);
    if (any_color) mesh.colors.push_back(c.p < colors.size() ? colors[c.p] : glm::vec4(1));
    if (any_normal) mesh.normals.push_back(c.n == UINT32_MAX ? glm::vec3(0) : normals[c.n]);
  }
  return mesh;
}

Mesh read_obj(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file(path, 1ULL << 31);
  return parse_obj(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   path);
}

}  // namespace facet::geom
