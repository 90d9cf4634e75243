// Writing OBJ (obj_writer.hpp).
#include "facet/geom/obj_writer.hpp"

#include <cstdio>
#include <span>

#include "facet/core/file_io.hpp"

namespace facet::geom {
namespace {

void append(std::string& out, const char* format, auto... values) {
  char buffer[160];
  const int n = std::snprintf(buffer, sizeof buffer, format, values...);
  out.append(buffer, static_cast<std::size_t>(n));
}

void write_text(const std::string& path, const std::string& text) {
  write_file_atomic(path,
                    std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace

std::string format_obj(const Mesh& mesh) {
  mesh.validate();
  std::string out = "# written by Facet\n";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    if (mesh.colors.empty()) {
      append(out, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    } else {
      const glm::vec4 c = mesh.colors[i];
      append(out, "v %.9g %.9g %.9g %.9g %.9g %.9g\n", p.x, p.y, p.z, c.r, c.g, c.b);
    }
  }
  for (const glm::vec2& t : mesh.texcoords) append(out, "vt %.9g %.9g\n", t.x, t.y);
  for (const glm::vec3& n : mesh.normals) append(out, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
  const bool t = !mesh.texcoords.empty(), n = !mesh.normals.empty();
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
    out += "f";
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t i = mesh.indices[k + c] + 1;
      if (t && n) {
        append(out, " %u/%u/%u", i, i, i);
      } else if (t) {
        append(out, " %u/%u", i, i);
      } else if (n) {
        append(out, " %u//%u", i, i);
      } else {
        append(out, " %u", i);
      }
    }
    out += "\n";
  }
  return out;
}

std::string format_obj(const PolygonMesh& mesh) {
  mesh.validate();
  std::string out = "# written by Facet\n";
  for (const glm::dvec3& p : mesh.positions) append(out, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  for (const std::vector<std::uint32_t>& face : mesh.faces) {
    out += "f";
    for (std::uint32_t v : face) append(out, " %u", v + 1);
    out += "\n";
  }
  return out;
}

void write_obj(const std::string& path, const Mesh& mesh) {
  write_text(path, format_obj(mesh));
}

void write_obj(const std::string& path, const PolygonMesh& mesh) {
  write_text(path, format_obj(mesh));
}

}  // namespace facet::geom
