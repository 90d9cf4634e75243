// Mesh files: OBJ and PLY (ASCII, binary little- and big-endian) written and read back exactly,
// with every attribute; polygons kept as polygons; files written by hand with extra elements and
// properties; and the errors of broken files, which name the file and leave no output behind.
#include <filesystem>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"
#include "facet/geom/mesh_file.hpp"
#include "facet/geom/obj_reader.hpp"
#include "facet/geom/obj_writer.hpp"
#include "facet/geom/ply_file.hpp"
#include "facet/geom/quadric_meshes.hpp"
#include "facet/geom/teapot.hpp"
#include "support/temp_dir.hpp"

namespace facet::geom {
namespace {

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// A mesh with every attribute; colours on the 8-bit grid so PLY's bytes keep them exactly.
Mesh full_mesh() {
  Mesh m = quadric_sphere(1.5, 9, 5);
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    m.colors.push_back({static_cast<float>(i % 256) / 255, 1, 0, static_cast<float>(i % 7) / 255});
  return m;
}

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.texcoords, b.texcoords);
  EXPECT_EQ(a.indices, b.indices);
  ASSERT_EQ(a.colors.size(), b.colors.size());
  for (std::size_t i = 0; i < a.colors.size(); ++i) {
    EXPECT_FLOAT_EQ(a.colors[i].r, b.colors[i].r);
    EXPECT_FLOAT_EQ(a.colors[i].g, b.colors[i].g);
    EXPECT_FLOAT_EQ(a.colors[i].b, b.colors[i].b);
  }
}

PolygonMesh mixed_polygons() {
  PolygonMesh m;
  m.positions = {{0.1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1.0 / 3}, {2, 0.5, 0}};
  m.faces = {{0, 1, 2, 3}, {1, 4, 2}};
  return m;
}

TEST(ObjFile, RoundTripsEveryAttribute) {
  const Mesh m = full_mesh();
  Mesh back = parse_obj(format_obj(m), "m.obj");
  // OBJ colours carry no alpha: compare r, g, b only (expect_same_mesh does).
  expect_same_mesh(m, back);
  const Mesh teapot = teapot_mesh(3);
  expect_same_mesh(teapot, parse_obj(format_obj(teapot), "teapot.obj"));
  // Texture coordinates alone.
  const Mesh t =
      parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n", "t.obj");
  ASSERT_EQ(t.texcoords.size(), 3u);
  EXPECT_EQ(t.texcoords[2], glm::vec2(0, 1));
  EXPECT_TRUE(t.normals.empty());
}

TEST(ObjFile, PolygonsStayPolygons) {
  const PolygonMesh m = mixed_polygons();
  const PolygonMesh back = parse_obj_polygons(format_obj(m), "p.obj");
  EXPECT_EQ(back.positions, m.positions);  // doubles, written to 17 digits
  EXPECT_EQ(back.faces, m.faces);
  EXPECT_THROW(parse_obj_polygons("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", "bad.obj"), Error);
}

TEST(PlyFile, RoundTripsInEveryEncoding) {
  const Mesh m = full_mesh();
  for (PlyFormat f :
       {PlyFormat::kAscii, PlyFormat::kBinaryLittleEndian, PlyFormat::kBinaryBigEndian}) {
    const std::vector<std::uint8_t> bytes = format_ply(m, f);
    const Mesh back = parse_ply(bytes, "m.ply");
    expect_same_mesh(m, back);
    for (std::size_t i = 0; i < m.colors.size(); ++i)
      EXPECT_FLOAT_EQ(back.colors[i].a, m.colors[i].a);
    const PolygonMesh p = mixed_polygons();
    const PolygonMesh pb = parse_ply_polygons(format_ply(p, f), "p.ply");
    EXPECT_EQ(pb.positions, p.positions);
    EXPECT_EQ(pb.faces, p.faces);
  }
  // The binary encodings differ only in byte order (and the header's name for it).
  const std::vector<std::uint8_t> le = format_ply(m, PlyFormat::kBinaryLittleEndian),
                                  be = format_ply(m, PlyFormat::kBinaryBigEndian);
  EXPECT_EQ(le.size(),
            be.size() + std::string_view("little").size() - std::string_view("big").size());
  EXPECT_NE(std::vector<std::uint8_t>(le.end() - 100, le.end()),
            std::vector<std::uint8_t>(be.end() - 100, be.end()));
}

TEST(PlyFile, ReadsPastWhatItDoesNotUse) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\n"
      "element camera 1\r\nproperty float fov\r\nproperty list uchar float planes\r\n"
      "element vertex 4\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "property int flags\r\nproperty uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
      "element face 1\r\nproperty uchar kind\r\nproperty list uchar uint vertex_index\r\n"
      "end_header\r\n"
      "45 2 0.1 100\r\n"
      "0 0 0 7 255 0 0\r\n1 0 0 7 0 255 0\r\n1 1 0 7 0 0 255\r\n0 1 0 7 255 255 255\r\n"
      "3 4 0 1 2 3\r\n";
  const Mesh m = parse_ply(bytes_of(text), "hand.ply");
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.colors[1], glm::vec4(0, 1, 0, 1));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(parse_ply_polygons(bytes_of(text), "hand.ply").faces[0].size(), 4u);
}

std::string ply_error(std::string_view text) {
  try {
    parse_ply(bytes_of(text), "bad.ply");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(PlyFile, BrokenFilesAreInputErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(ply_error("hello"), "bad.ply: not a PLY file (no 'ply' line)");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\n"), "bad.ply: the header has no 'end_header'");
  EXPECT_EQ(ply_error(head + "0 0 0 1 0 0 0 1 0 3 0 1 5\n"), "bad.ply: face 0 uses vertex 5 of 3");
  EXPECT_EQ(ply_error(head + "0 0 0 1 0 0\n"), "bad.ply: the file ends inside the data");
  EXPECT_EQ(ply_error(head + "0 0 0 1 0 0 0 1 0 3 0 1.5 2\n"), "bad.ply: '1.5' is not an integer");
  EXPECT_NE(ply_error("ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n")
                .find("larger than the file"),
            std::string::npos);
  EXPECT_NE(ply_error("ply\nformat xml 1.0\nend_header\n").find("unknown format"),
            std::string::npos);
  // Truncated binary.
  std::vector<std::uint8_t> bytes = format_ply(full_mesh(), PlyFormat::kBinaryLittleEndian);
  bytes.resize(bytes.size() - 5);
  EXPECT_THROW(parse_ply(bytes, "cut.ply"), Error);
}

TEST(MeshFile, ByExtensionAndAtomically) {
  facet::testing::TempDir dir;
  const Mesh m = full_mesh();
  for (const char* name : {"a.obj", "b.PLY"}) {
    const std::string path = dir.file(name);
    write_mesh(path, m);
    EXPECT_EQ(read_mesh(path).positions, m.positions);
    EXPECT_TRUE(is_mesh_path(path));
  }
  const std::string polygons = dir.file("p.ply");
  write_mesh(polygons, mixed_polygons());
  EXPECT_EQ(read_polygon_mesh(polygons).faces, mixed_polygons().faces);
  EXPECT_THROW(read_mesh(dir.file("x.stl")), Error);
  EXPECT_FALSE(is_mesh_path("x.stl"));
  // A directory that does not exist: an I/O error and no file.
  const std::string nowhere = dir.file("missing/dir/out.ply");
  try {
    write_mesh(nowhere, m);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
  }
  EXPECT_FALSE(std::filesystem::exists(nowhere));
  EXPECT_THROW(read_mesh(dir.file("none.obj")), Error);
}

}  // namespace
}  // namespace facet::geom
