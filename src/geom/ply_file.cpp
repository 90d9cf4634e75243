// Reading and writing PLY (ply_file.hpp).
#include "facet/geom/ply_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"

namespace facet::geom {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::size_t size_of(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 0;
}

std::optional<Type> type_named(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kInt8;
  if (s == "uchar" || s == "uint8") return Type::kUint8;
  if (s == "short" || s == "int16") return Type::kInt16;
  if (s == "ushort" || s == "uint16") return Type::kUint16;
  if (s == "int" || s == "int32") return Type::kInt32;
  if (s == "uint" || s == "uint32") return Type::kUint32;
  if (s == "float" || s == "float32") return Type::kFloat32;
  if (s == "double" || s == "float64") return Type::kFloat64;
  return std::nullopt;
}

struct Property {
  std::string name;
  Type type = Type::kFloat32;
  bool list = false;
  Type count_type = Type::kUint8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

// The values of the body, one at a time, in either encoding.
class Body {
 public:
  Body(std::span<const std::uint8_t> bytes, PlyFormat format, const std::string& name)
      : bytes_(bytes), format_(format), name_(name) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ErrorKind::kInput, str_cat(name_, ": ", why));
  }

  std::size_t remaining() const { return bytes_.size() - at_; }

  double read(Type t) {
    if (format_ == PlyFormat::kAscii) return read_text(t);
    const std::size_t n = size_of(t);
    if (remaining() < n) fail("the file ends inside the data");
    std::uint8_t b[8];
    std::memcpy(b, bytes_.data() + at_, n);
    at_ += n;
    const bool swap =
        (format_ == PlyFormat::kBinaryBigEndian) != (std::endian::native == std::endian::big);
    if (swap) std::reverse(b, b + n);
    switch (t) {
      case Type::kInt8:
        return static_cast<std::int8_t>(b[0]);
      case Type::kUint8:
        return b[0];
      case Type::kInt16:
        return load<std::int16_t>(b);
      case Type::kUint16:
        return load<std::uint16_t>(b);
      case Type::kInt32:
        return load<std::int32_t>(b);
      case Type::kUint32:
        return load<std::uint32_t>(b);
      case Type::kFloat32:
        return load<float>(b);
      case Type::kFloat64:
        return load<double>(b);
    }
    return 0;
  }

 private:
  template <typename T>
  static double load(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }

  double read_text(Type t) {
    while (at_ < bytes_.size() && std::isspace(bytes_[at_])) ++at_;
    const std::size_t start = at_;
    while (at_ < bytes_.size() && !std::isspace(bytes_[at_])) ++at_;
    if (at_ == start) fail("the file ends inside the data");
    const std::string word(reinterpret_cast<const char*>(bytes_.data()) + start, at_ - start);
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(v))
      fail(str_cat("'", word, "' is not a number"));
    if (t != Type::kFloat32 && t != Type::kFloat64 && v != std::floor(v))
      fail(str_cat("'", word, "' is not an integer"));
    return v;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  PlyFormat format_;
  const std::string& name_;

 public:
  void seek(std::size_t at) { at_ = at; }
};

struct PlyData {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::dvec2> texcoords;
  std::vector<glm::dvec4> colors;
  std::vector<std::vector<std::uint32_t>> faces;
};

PlyData parse(std::span<const std::uint8_t> bytes, const std::string& name) {
  const auto fail = [&](const std::string& why) -> void {
    throw Error(ErrorKind::kInput, str_cat(name, ": ", why));
  };
  // The header: lines up to "end_header".
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!text.starts_with("ply\n") && !text.starts_with("ply\r\n"))
    fail("not a PLY file (no 'ply' line)");
  std::optional<PlyFormat> format;
  std::vector<Element> elements;
  std::size_t at = 0, body = 0;
  int line_number = 0;
  while (body == 0) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) fail("the header has no 'end_header'");
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (line.ends_with('\r')) line.remove_suffix(1);
    std::vector<std::string_view> w;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && line[i] == ' ') ++i;
      const std::size_t s = i;
      while (i < line.size() && line[i] != ' ') ++i;
      if (i > s) w.push_back(line.substr(s, i - s));
    }
    const auto bad = [&](const std::string& why) {
      fail(str_cat("header line ", line_number, ": ", why));
    };
    if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3) bad("'format' takes a name and a version");
      if (w[1] == "ascii")
        format = PlyFormat::kAscii;
      else if (w[1] == "binary_little_endian")
        format = PlyFormat::kBinaryLittleEndian;
      else if (w[1] == "binary_big_endian")
        format = PlyFormat::kBinaryBigEndian;
      else
        bad(str_cat("unknown format '", w[1], "'"));
    } else if (w[0] == "element") {
      if (w.size() != 3) bad("'element' takes a name and a count");
      Element e;
      e.name = std::string(w[1]);
      char* end_ptr = nullptr;
      const std::string count(w[2]);
      const unsigned long long n = std::strtoull(count.c_str(), &end_ptr, 10);
      if (end_ptr != count.c_str() + count.size() || count[0] == '-')
        bad(str_cat("bad count '", w[2], "'"));
      // Every element takes at least a byte: a count beyond the file is a lie.
      if (n > bytes.size()) bad(str_cat("the count ", n, " is larger than the file"));
      e.count = static_cast<std::size_t>(n);
      elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (elements.empty()) bad("a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        const auto count = type_named(w[2]), item = type_named(w[3]);
        if (!count || !item) bad("unknown list type");
        if (*count == Type::kFloat32 || *count == Type::kFloat64)
          bad("a list count must be an integer");
        p.list = true;
        p.count_type = *count;
        p.type = *item;
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        const auto t = type_named(w[1]);
        if (!t) bad(str_cat("unknown type '", w[1], "'"));
        p.type = *t;
        p.name = std::string(w[2]);
      } else {
        bad("'property' takes a type and a name, or 'list', two types and a name");
      }
      elements.back().properties.push_back(std::move(p));
    } else if (w[0] == "end_header") {
      body = at;
    } else {
      bad(str_cat("unknown keyword '", w[0], "'"));
    }
  }
  if (!format) fail("the header has no 'format' line");
  Body in(bytes, *format, name);
  in.seek(body);
  PlyData d;
  bool have_vertices = false;
  for (const Element& e : elements) {
    const auto index_of = [&](std::initializer_list<const char*> names) -> int {
      for (const char* n : names) {
        for (std::size_t k = 0; k < e.properties.size(); ++k)
          if (!e.properties[k].list && e.properties[k].name == n) return static_cast<int>(k);
      }
      return -1;
    };
    std::vector<double> values(e.properties.size());
    if (e.name == "vertex") {
      have_vertices = true;
      const int x = index_of({"x"}), y = index_of({"y"}), z = index_of({"z"});
      if (x < 0 || y < 0 || z < 0) fail("the vertex element needs x, y and z");
      const int nx = index_of({"nx"}), ny = index_of({"ny"}), nz = index_of({"nz"});
      const int s = index_of({"s", "u", "texture_u", "texture_s"}),
                t = index_of({"t", "v", "texture_v", "texture_t"});
      const int r = index_of({"red", "r"}), g = index_of({"green", "g"}),
                b = index_of({"blue", "b"}), a = index_of({"alpha", "a"});
      const bool normals = nx >= 0 && ny >= 0 && nz >= 0, texcoords = s >= 0 && t >= 0,
                 colors = r >= 0 && g >= 0 && b >= 0;
      const auto unit = [&](int k) {
        if (k < 0) return 1.0;
        const Type type = e.properties[static_cast<std::size_t>(k)].type;
        const double v = values[static_cast<std::size_t>(k)];
        return type == Type::kFloat32 || type == Type::kFloat64 ? v : v / 255;
      };
      for (std::size_t i = 0; i < e.count; ++i) {
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          if (p.list) {
            const double n = in.read(p.count_type);
            if (n < 0 || n > 65536) in.fail(str_cat("a list of ", n, " items"));
            for (int j = 0; j < static_cast<int>(n); ++j) in.read(p.type);
          } else {
            values[k] = in.read(p.type);
          }
        }
        const auto v = [&](int k) { return values[static_cast<std::size_t>(k)]; };
        d.positions.push_back({v(x), v(y), v(z)});
        if (!std::isfinite(v(x)) || !std::isfinite(v(y)) || !std::isfinite(v(z)))
          fail(str_cat("vertex ", i, " is not finite"));
        if (normals) d.normals.push_back({v(nx), v(ny), v(nz)});
        if (texcoords) d.texcoords.push_back({v(s), v(t)});
        if (colors) d.colors.push_back({unit(r), unit(g), unit(b), unit(a)});
      }
      continue;
    }
    int indices = -1;
    if (e.name == "face") {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
          indices = static_cast<int>(k);
      }
      if (indices < 0) fail("the face element has no vertex_indices list");
      if (!have_vertices) fail("the face element comes before the vertices");
    }
    for (std::size_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.list) {
          in.read(p.type);
          continue;
        }
        const double n = in.read(p.count_type);
        if (n < 0 || n > 65536) in.fail(str_cat("a list of ", n, " items"));
        std::vector<std::uint32_t>* face =
            static_cast<int>(k) == indices ? &d.faces.emplace_back() : nullptr;
        for (int j = 0; j < static_cast<int>(n); ++j) {
          const double v = in.read(p.type);
          if (!face) continue;
          if (v < 0 || v >= static_cast<double>(d.positions.size()))
            in.fail(str_cat("face ", i, " uses vertex ", v, " of ", d.positions.size()));
          face->push_back(static_cast<std::uint32_t>(v));
        }
        if (face && face->size() < 3)
          in.fail(str_cat("face ", i, " has ", face->size(), " vertices"));
      }
    }
  }
  if (!have_vertices) fail("no vertex element");
  return d;
}

PolygonMesh polygons_of(PlyData&& d, const std::string& name) {
  PolygonMesh m{std::move(d.positions), std::move(d.faces)};
  try {
    m.validate();
  } catch (const Error& e) {
    throw Error(ErrorKind::kInput, str_cat(name, ": ", e.what()));
  }
  return m;
}

// The body's values in either encoding.
class Writer {
 public:
  explicit Writer(PlyFormat format) : format_(format) {}
  void text(const std::string& s) { out_.insert(out_.end(), s.begin(), s.end()); }
  template <typename T>
  void value(T v) {
    if (format_ == PlyFormat::kAscii) {
      char buffer[40];
      int n;
      if constexpr (std::is_same_v<T, float>) {
        n = std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(v));
      } else if constexpr (std::is_same_v<T, double>) {
        n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
      } else {
        n = std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(v));
      }
      if (!first_) out_.push_back(' ');
      out_.insert(out_.end(), buffer, buffer + n);
      first_ = false;
      return;
    }
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    const bool swap =
        (format_ == PlyFormat::kBinaryBigEndian) != (std::endian::native == std::endian::big);
    if (swap) std::reverse(b, b + sizeof v);
    out_.insert(out_.end(), b, b + sizeof v);
  }
  void end_item() {
    if (format_ == PlyFormat::kAscii) out_.push_back('\n');
    first_ = true;
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  PlyFormat format_;
  std::vector<std::uint8_t> out_;
  bool first_ = true;
};

std::string header(PlyFormat format, std::size_t vertices, const std::string& vertex_properties,
                   std::size_t faces) {
  const char* name = format == PlyFormat::kAscii                ? "ascii"
                     : format == PlyFormat::kBinaryLittleEndian ? "binary_little_endian"
                                                                : "binary_big_endian";
  return str_cat("ply\nformat ", name, " 1.0\ncomment written by Facet\nelement vertex ", vertices,
                 "\n", vertex_properties, "element face ", faces,
                 "\nproperty list uchar int vertex_indices\nend_header\n");
}

void write_face(Writer& w, std::span<const std::uint32_t> face) {
  w.value(static_cast<std::uint8_t>(face.size()));
  for (std::uint32_t v : face) w.value(static_cast<std::int32_t>(v));
  w.end_item();
}

}  // namespace

Mesh parse_ply(std::span<const std::uint8_t> bytes, const std::string& name) {
  PlyData d = parse(bytes, name);
  Mesh m;
  for (const glm::dvec3& p : d.positions) m.positions.emplace_back(p);
  for (const glm::dvec3& n : d.normals) m.normals.emplace_back(n);
  for (const glm::dvec2& t : d.texcoords) m.texcoords.emplace_back(t);
  for (const glm::dvec4& c : d.colors) m.colors.emplace_back(c);
  for (const std::vector<std::uint32_t>& f : d.faces) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      m.indices.insert(m.indices.end(), {f[0], f[k], f[k + 1]});
  }
  for (const glm::vec3& p : m.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::kInput, str_cat(name, ": a position is too large for a float"));
  }
  return m;
}

Mesh read_ply(const std::string& path) {
  return parse_ply(read_file(path, 1ULL << 31), path);
}

PolygonMesh parse_ply_polygons(std::span<const std::uint8_t> bytes, const std::string& name) {
  return polygons_of(parse(bytes, name), name);
}

PolygonMesh read_ply_polygons(const std::string& path) {
  return parse_ply_polygons(read_file(path, 1ULL << 31), path);
}

std::vector<std::uint8_t> format_ply(const Mesh& mesh, PlyFormat format) {
  mesh.validate();
  std::string properties = "property float x\nproperty float y\nproperty float z\n";
  if (!mesh.normals.empty())
    properties += "property float nx\nproperty float ny\nproperty float nz\n";
  if (!mesh.texcoords.empty()) properties += "property float s\nproperty float t\n";
  if (!mesh.colors.empty())
    properties +=
        "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  Writer w(format);
  w.text(header(format, mesh.positions.size(), properties, mesh.triangle_count()));
  const auto byte = [](float c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255));
  };
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (float v : {mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z}) w.value(v);
    if (!mesh.normals.empty())
      for (float v : {mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z}) w.value(v);
    if (!mesh.texcoords.empty())
      for (float v : {mesh.texcoords[i].x, mesh.texcoords[i].y}) w.value(v);
    if (!mesh.colors.empty())
      for (float v : {mesh.colors[i].r, mesh.colors[i].g, mesh.colors[i].b, mesh.colors[i].a})
        w.value(byte(v));
    w.end_item();
  }
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3)
    write_face(w, std::span(mesh.indices).subspan(k, 3));
  return w.take();
}

std::vector<std::uint8_t> format_ply(const PolygonMesh& mesh, PlyFormat format) {
  mesh.validate();
  for (const auto& face : mesh.faces) {
    if (face.size() > 255)
      throw_invalid_argument("ply face", face.size(), "has more than 255 vertices");
  }
  Writer w(format);
  w.text(header(format, mesh.positions.size(),
                "property double x\nproperty double y\nproperty double z\n", mesh.faces.size()));
  for (const glm::dvec3& p : mesh.positions) {
    for (double v : {p.x, p.y, p.z}) w.value(v);
    w.end_item();
  }
  for (const std::vector<std::uint32_t>& face : mesh.faces) write_face(w, face);
  return w.take();
}

void write_ply(const std::string& path, const Mesh& mesh, PlyFormat format) {
  write_file_atomic(path, format_ply(mesh, format));
}

void write_ply(const std::string& path, const PolygonMesh& mesh, PlyFormat format) {
  write_file_atomic(path, format_ply(mesh, format));
}

}  // namespace facet::geom
