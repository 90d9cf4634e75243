// A line-by-line OBJ reader.
#include "facet/geom/obj_reader.hpp"

#include <algorithm>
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

  double number(std::string_view s) const {
    const std::string copy(s);
    char* end = nullptr;
    const double v = std::strtod(copy.c_str(), &end);
    if (copy.empty() || end != copy.c_str() + copy.size() || !std::isfinite(v) ||
        std::abs(v) > 3e38) {
      fail(str_cat("'", s, "' is not a finite number"));
    }
    return v;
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

namespace {

constexpr std::uint32_t kAbsent = UINT32_MAX;

// What an OBJ file holds, as written: the attribute lists and each face's corners, a corner being
// indices into them (kAbsent where a face gives no texture coordinate or normal).
struct ObjData {
  struct Corner {
    std::uint32_t p, t, n;
    friend bool operator==(const Corner&, const Corner&) = default;
  };
  std::vector<glm::dvec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec4> colors;  // empty, or one per position
  std::vector<Corner> corners;
  std::vector<std::size_t> face_start;  // face f's corners: [face_start[f], face_start[f + 1])
};

ObjData parse(std::string_view text, const std::string& name) {
  Reader r{name};
  ObjData d;
  bool any_color = false;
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
      d.positions.push_back({r.number(w[1]), r.number(w[2]), r.number(w[3])});
      if (w.size() == 5) {
        const double wv = r.number(w[4]);
        if (wv == 0) r.fail("'v' has w = 0");
        d.positions.back() /= wv;
      }
      if (w.size() == 7) {
        d.colors.resize(d.positions.size() - 1, glm::vec4(1));
        d.colors.emplace_back(r.number(w[4]), r.number(w[5]), r.number(w[6]), 1);
        any_color = true;
      } else if (any_color) {
        d.colors.push_back(glm::vec4(1));
      }
    } else if (w[0] == "vn") {
      if (w.size() != 4) r.fail("'vn' takes x y z");
      d.normals.emplace_back(r.number(w[1]), r.number(w[2]), r.number(w[3]));
    } else if (w[0] == "vt") {
      if (w.size() < 2 || w.size() > 4) r.fail("'vt' takes u [v [w]]");
      d.texcoords.emplace_back(r.number(w[1]), w.size() > 2 ? r.number(w[2]) : 0.0);
    } else if (w[0] == "f") {
      if (w.size() < 4) r.fail("a face needs at least 3 vertices");
      d.face_start.push_back(d.corners.size());
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string_view item = w[k];
        const std::size_t s1 = item.find('/');
        ObjData::Corner c{r.index(item.substr(0, s1), d.positions.size(), "position"), kAbsent,
                          kAbsent};
        if (s1 != std::string_view::npos) {
          const std::size_t s2 = item.find('/', s1 + 1);
          const std::string_view t =
              item.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
          if (!t.empty()) c.t = r.index(t, d.texcoords.size(), "texture coordinate");
          if (s2 != std::string_view::npos && s2 + 1 < item.size())
            c.n = r.index(item.substr(s2 + 1), d.normals.size(), "normal");
        }
        d.corners.push_back(c);
      }
    } else if (w[0] == "vp" || w[0] == "g" || w[0] == "o" || w[0] == "s" || w[0] == "usemtl" ||
               w[0] == "mtllib" || w[0] == "l" || w[0] == "p") {
      // Not used here.
    } else {
      r.fail(str_cat("unknown statement '", w[0], "'"));
    }
    if (end == text.size()) break;
  }
  d.face_start.push_back(d.corners.size());
  return d;
}

}  // namespace

// True when every corner names its position's index for each attribute it gives, and every
// corner gives the same attributes — as Facet writes files: then the vertices are the file's.
bool aligned(const ObjData& d) {
  if (d.corners.empty()) return true;
  const bool t = d.corners[0].t != kAbsent, n = d.corners[0].n != kAbsent;
  if ((t && d.texcoords.size() != d.positions.size()) ||
      (n && d.normals.size() != d.positions.size()))
    return false;
  return std::all_of(d.corners.begin(), d.corners.end(), [&](const ObjData::Corner& c) {
    return (t ? c.t == c.p : c.t == kAbsent) && (n ? c.n == c.p : c.n == kAbsent);
  });
}

Mesh parse_obj(std::string_view text, const std::string& name) {
  const ObjData d = parse(text, name);
  // OBJ indexes each attribute separately; a mesh vertex is one (position, texture coordinate,
  // normal) combination. Faces share a vertex when the whole combination agrees (the common case
  // of files whose v, vt and vn correspond).
  std::vector<ObjData::Corner> vertices;
  std::vector<std::int64_t> vertex_of(d.positions.size(), -1);  // the last vertex at a position
  const bool keep_order = aligned(d);
  if (keep_order) {
    const bool t = !d.corners.empty() && d.corners[0].t != kAbsent,
               n = !d.corners.empty() && d.corners[0].n != kAbsent;
    for (std::uint32_t i = 0; i < d.positions.size(); ++i) {
      vertices.push_back({i, t ? i : kAbsent, n ? i : kAbsent});
      vertex_of[i] = i;
    }
  }
  bool any_normal = false, any_texcoord = false;
  const auto vertex = [&](const ObjData::Corner& c) {
    any_normal = any_normal || c.n != kAbsent;
    any_texcoord = any_texcoord || c.t != kAbsent;
    if (vertex_of[c.p] >= 0 && vertices[static_cast<std::size_t>(vertex_of[c.p])] == c)
      return static_cast<std::uint32_t>(vertex_of[c.p]);
    vertex_of[c.p] = static_cast<std::int64_t>(vertices.size());
    vertices.push_back(c);
    return static_cast<std::uint32_t>(vertices.size() - 1);
  };
  Mesh mesh;
  std::vector<std::uint32_t> face;
  for (std::size_t f = 0; f + 1 < d.face_start.size(); ++f) {
    face.clear();
    for (std::size_t k = d.face_start[f]; k < d.face_start[f + 1]; ++k)
      face.push_back(vertex(d.corners[k]));
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
  }
  for (const ObjData::Corner& c : vertices) {
    mesh.positions.emplace_back(d.positions[c.p]);
    if (!d.colors.empty()) mesh.colors.push_back(d.colors[c.p]);
    if (any_normal) mesh.normals.push_back(c.n == kAbsent ? glm::vec3(0) : d.normals[c.n]);
    if (any_texcoord) mesh.texcoords.push_back(c.t == kAbsent ? glm::vec2(0) : d.texcoords[c.t]);
  }
  return mesh;
}

PolygonMesh parse_obj_polygons(std::string_view text, const std::string& name) {
  const ObjData d = parse(text, name);
  PolygonMesh m;
  m.positions = d.positions;
  for (std::size_t f = 0; f + 1 < d.face_start.size(); ++f) {
    std::vector<std::uint32_t>& face = m.faces.emplace_back();
    for (std::size_t k = d.face_start[f]; k < d.face_start[f + 1]; ++k)
      face.push_back(d.corners[k].p);
  }
  try {
    m.validate();
  } catch (const Error& e) {
    throw Error(ErrorKind::kInput, str_cat(name, ": ", e.what()));
  }
  return m;
}

Mesh read_obj(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file(path, 1ULL << 31);
  return parse_obj(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   path);
}

PolygonMesh read_obj_polygons(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file(path, 1ULL << 31);
  return parse_obj_polygons(
      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace facet::geom
