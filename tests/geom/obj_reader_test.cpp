#include "facet/geom/obj_reader.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "facet/core/error.hpp"
#include "facet/geom/builtin_meshes.hpp"

namespace facet::geom {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_obj(text, "m.obj");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ObjReader, PolygonsAreFanTriangulated) {
  const Mesh m = parse_obj(
      "# a square and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "f 1 2 3 4\n"
      "f -4 -3 -1\n",
      "m.obj");
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 1, 3}));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.colors.empty());
}

TEST(ObjReader, NormalsTextureIndicesAndColours) {
  const Mesh m = parse_obj(
      "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\n"
      "vt 0 0\nvn 0 0 1\nvn 0 0 -1\n"
      "f 1/1/1 2/1/1 3//1\n"
      "f 1//2 3//2 2//2\n",
      "m.obj");
  // The same positions with another normal become separate vertices.
  EXPECT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[3], glm::vec3(0, 0, -1));
  EXPECT_EQ(m.colors[1], glm::vec4(0, 1, 0, 1));
  m.validate();
}

TEST(ObjReader, ErrorsNameTheLine) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0\n"), "m.obj:2: 'v' takes x y z [w] or x y z r g b");
  EXPECT_EQ(error_of("v 0 0 0\nf 1 2 3\n"),
            "m.obj:2: position index 2 refers past the 1 defined so far");
  EXPECT_EQ(error_of("v 0 0 nan\n"), "m.obj:1: 'nan' is not a finite number");
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nf 1 2\n"), "m.obj:3: a face needs at least 3 vertices");
  EXPECT_EQ(error_of("bogus 1\n"), "m.obj:1: unknown statement 'bogus'");
  EXPECT_EQ(error_of("v 0 0 0\nf 0 1 1\n"), "m.obj:2: bad position index '0'");
  EXPECT_THROW(read_obj("no/such/file.obj"), Error);
}

TEST(ColorCube, EightCornersTwelveOutwardTriangles) {
  const Mesh cube = color_cube();
  cube.validate();
  EXPECT_EQ(cube.positions.size(), 8u);
  EXPECT_EQ(cube.triangle_count(), 12u);
  for (std::size_t i = 0; i < cube.positions.size(); ++i) {
    EXPECT_EQ(glm::vec3(cube.colors[i]), cube.positions[i] + glm::vec3(0.5f));
  }
  // Counter-clockwise from outside: each face normal points away from the centre.
  for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
    const glm::vec3 a = cube.positions[cube.indices[3 * t]],
                    b = cube.positions[cube.indices[3 * t + 1]],
                    c = cube.positions[cube.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f), 0) << t;
  }
}

}  // namespace
}  // namespace facet::geom
