#include "facet/scene/scene_file.hpp"

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "facet/core/image_file.hpp"
#include "facet/scene/scene_renderer.hpp"
#include "support/temp_dir.hpp"

namespace facet::scene {
namespace {

// The issue's minimal scene: a white triangle given in pixel coordinates.
constexpr const char* kTriangle = R"({"size": [256, 256], "background": [0, 0, 0, 1],
 "camera": {"type": "ortho", "left": 0, "right": 256, "bottom": 0, "top": 256, "near": -1, "far": 1},
 "objects": [{"positions": [[10.5, 20.25, 0], [200, 30, 0], [100, 240.75, 0]],
              "colors": [[1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1]], "shading": "unlit"}]})";

std::string error_of(const std::string& json) {
  try {
    parse_scene(json, "s.json", ".");
  } catch (const Error& e) {
    // Bad contents are input errors; a mesh file that cannot be read is an IO error.
    EXPECT_EQ(e.kind(), std::string(e.what()).find("missing.obj") == std::string::npos
                            ? ErrorKind::kInput
                            : ErrorKind::kIo);
    return e.what();
  }
  return "";
}

// Pixel centres strictly inside the triangle are white, those outside black; the triangle's
// vertices are exact in 8-bit fixed point, and no centre lies on an edge.
TEST(SceneFile, TheMinimalTriangleRendersExactlyAsWritten) {
  const Scene s = parse_scene(kTriangle, "s.json", ".");
  ASSERT_EQ(s.width, 256);
  const ImageRgba8 image = render_scene(s, {2});
  const glm::dvec2 v[3] = {{10.5, 20.25}, {200, 30}, {100, 240.75}};
  int white = 0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const glm::dvec2 c{x + 0.5, y + 0.5};
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = v[k], b = v[(k + 1) % 3];
        inside = inside && (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0;
      }
      white += inside;
      ASSERT_EQ(image(x, y), inside ? (Rgba8{255, 255, 255, 255}) : (Rgba8{0, 0, 0, 255}))
          << x << "," << y;
    }
  }
  EXPECT_GT(white, 18000);
}

TEST(SceneFile, CamerasTransformsAndChildren) {
  const Scene s = parse_scene(R"({"size": [64, 32],
    "camera": {"type": "perspective", "eye": [0, 0, 5], "at": [0, 0, 0], "fovy": 60},
    "objects": [{"mesh": "cube", "transform": [{"translate": [1, 0, 0]}, {"scale": 2}],
                 "children": [{"mesh": "gasket", "transform": [{"rotate": [90, 0, 1, 0]}],
                               "color": [1, 0.5, 0]}]}]})",
                              "s.json", ".");
  ASSERT_EQ(s.objects.size(), 2u);
  // The child's model matrix is the parent's times its own.
  const glm::vec4 p = s.objects[1].model * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1, 1e-5);
  EXPECT_NEAR(p.z, -2, 1e-5);
  EXPECT_EQ(s.objects[1].color, glm::vec4(1, 0.5f, 0, 1));
  const ImageRgba8 image = render_scene(s, {0});
  EXPECT_EQ(image.width(), 64);
}

TEST(SceneFile, ObjMeshesRelativeToTheScene) {
  const facet::testing::TempDir dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path = dir.write("s.json", R"({"objects": [{"mesh": "tri.obj"}]})");
  const Scene s = load_scene(path, {32, 16});
  EXPECT_EQ(s.width, 32);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh->triangle_count(), 1u);
}

TEST(SceneFile, ErrorsNameTheMember) {
  EXPECT_EQ(error_of("{\"size\": [10,\n 10,]}"), "s.json:2: not valid JSON");
  EXPECT_EQ(error_of(R"({"size": [0, 10]})"),
            "s.json: size: sides are whole numbers in [1, 32768]");
  EXPECT_EQ(error_of(R"({"camera": {"type": "fisheye"}})"),
            "s.json: camera.type: must be \"perspective\", \"ortho\" or \"matrix\"");
  EXPECT_EQ(
      error_of(
          R"({"objects": [{"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 5]}]})"),
      "s.json: objects[0].indices[2]: index 5 is past the 3 positions");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "transform": [{"spin": 3}]}]})"),
            "s.json: objects[0].transform[0]: unknown operation 'spin'");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "shading": "toon"}]})"),
            "s.json: objects[0].shading: expected \"unlit\", \"flat\", \"gouraud\" or \"phong\"");
  EXPECT_EQ(error_of(R"({"lights": [{"type": "area"}]})"),
            "s.json: lights[0].type: expected \"directional\", \"point\" or \"spot\"");
  EXPECT_EQ(error_of(R"({"lights": [{"type": "point"}]})"),
            "s.json: lights[0]: a point light needs \"position\"");
  EXPECT_EQ(error_of(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
            "s.json: lights[0].direction: must not be zero");
  EXPECT_EQ(error_of(R"({"lights": [{"type": "directional", "direction": [0, 0, 1],
                                     "attenuation": [1, 0, 0]}]})"),
            "s.json: lights[0].attenuation: directional lights are not attenuated");
  EXPECT_EQ(error_of(R"({"lights": [{"type": "spot", "position": [0, 0, 1],
                                     "spot_direction": [0, 0, -1], "cutoff": 95}]})"),
            "s.json: lights[0].cutoff: must be in [0, 90]");
  EXPECT_EQ(error_of(R"({"lighting": {"model": "cook-torrance"}})"),
            "s.json: lighting.model: expected \"phong\" or \"blinn-phong\"");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "material": {"shininess": 200}}]})"),
            "s.json: objects[0].material.shininess: must be in [0, 128]");
  EXPECT_EQ(error_of(R"({"objects": [{"positions": [[0, 0, 1e999]]}]})"),
            "s.json: not valid JSON (a number is out of range)");
  EXPECT_EQ(error_of(R"({"objects": [{"positions": [[0, 0, 0], [1, 0, 0]]}]})"),
            "s.json: objects[0].positions: needs three positions per triangle (or \"indices\")");
  EXPECT_EQ(error_of(R"({"sizes": [1, 1]})"), "s.json: scene: unknown member 'sizes'");
  EXPECT_NE(error_of(R"({"objects": [{"mesh": "missing.obj"}]})").find("missing.obj"),
            std::string::npos);
}

TEST(SceneFile, LightsMaterialsAndShading) {
  const Scene s = parse_scene(R"({
    "lights": [
      {"type": "directional", "direction": [0, 0, 2], "color": [0.5, 0.5, 0.5]},
      {"type": "point", "position": [1, 2, 3], "attenuation": [1, 0.5, 0.25], "space": "eye"},
      {"type": "spot", "position": [0, 5, 0], "spot_direction": [0, -1, 0], "cutoff": 20,
       "exponent": 4, "ambient": [0.1, 0.1, 0.1]}],
    "lighting": {"ambient": [0, 0, 0], "local_viewer": true, "two_sided": true, "model": "phong"},
    "objects": [
      {"mesh": "cube", "shading": "phong",
       "material": {"diffuse": [1, 0, 0, 0.5], "specular": [1, 1, 1], "shininess": 32}},
      {"mesh": "cube", "color": [0, 1, 0]},
      {"mesh": "cube", "material": {}}]})",
                              "s.json", ".");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].light.position, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(s.lights[0].light.diffuse, glm::vec3(0.5f));
  EXPECT_FALSE(s.lights[0].in_eye_space);
  EXPECT_EQ(s.lights[1].light.position, glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(s.lights[1].light.quadratic_attenuation, 0.25f);
  EXPECT_TRUE(s.lights[1].in_eye_space);
  EXPECT_TRUE(s.lights[2].light.spot());
  EXPECT_EQ(s.lights[2].light.spot_cutoff, 20);
  EXPECT_EQ(s.lights[2].light.ambient, glm::vec3(0.1f));
  EXPECT_EQ(s.lighting.global_ambient, glm::vec3(0));
  EXPECT_TRUE(s.lighting.local_viewer);
  EXPECT_TRUE(s.two_sided);
  EXPECT_EQ(s.lighting.reflection, shading::ReflectionModel::kPhong);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].shading, Shading::kPhong);
  EXPECT_EQ(s.objects[0].material.diffuse, glm::vec3(1, 0, 0));
  EXPECT_EQ(s.objects[0].material.alpha, 0.5f);
  EXPECT_EQ(s.objects[0].material.shininess, 32);
  // No material: unlit, and a lit rendering would take the colour as ambient and diffuse.
  EXPECT_EQ(s.objects[1].shading, Shading::kUnlit);
  EXPECT_EQ(s.objects[1].material.diffuse, glm::vec3(0, 1, 0));
  // A material alone makes an object Gouraud shaded.
  EXPECT_EQ(s.objects[2].shading, Shading::kGouraud);
}

TEST(SceneFile, TheTeapot) {
  const Scene s = parse_scene(R"({"objects": [{"mesh": "teapot", "tessellation": 4},
                                               {"mesh": "teapot"}]})",
                              "s.json", ".");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh->positions.size(), 32u * 25);
  EXPECT_EQ(s.objects[1].mesh->positions.size(), 32u * 169);  // 12 divisions by default
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "teapot", "tessellation": 2.5}]})"),
            "s.json: objects[0].tessellation: must be a whole number");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "teapot", "tessellation": 65}]})"),
            "s.json: objects[0].tessellation: must be in [1, 64]");
  // Adaptive: within a tolerance, fewer triangles where the teapot is flat.
  const Scene adaptive = parse_scene(
      R"({"objects": [{"mesh": "teapot", "tessellation": {"tolerance": 0.01}}]})", "s.json", ".");
  EXPECT_GT(adaptive.objects[0].mesh->triangle_count(), 1000u);
  adaptive.objects[0].mesh->validate();
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "teapot", "tessellation": {"tolerance": 0}}]})"),
            "s.json: objects[0].tessellation.tolerance: must be positive");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "teapot", "tessellation": {"steps": 3}}]})"),
            "s.json: objects[0].tessellation: unknown member 'steps'");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "tessellation": 4}]})"),
            "s.json: objects[0].tessellation: applies to the teapot only");
}

// Quadrics and subdivision surfaces from the scene file: Catmull–Clark starts from the cube's
// quads (26 vertices, 24 quads after one level, 48 triangles), Loop from an OBJ file's triangles
// or a PLY file's; the results carry smooth normals.
TEST(SceneFile, QuadricsAndSubdivisionSurfaces) {
  const facet::testing::TempDir dir;
  dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  dir.write("tri.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string path = dir.write("s.json", R"({"objects": [
      {"mesh": "cube", "subdivide": {"scheme": "catmull-clark"}},
      {"mesh": "cube", "subdivide": {"scheme": "catmull-clark", "levels": 3}},
      {"mesh": "quad.obj", "subdivide": {"scheme": "catmull-clark", "levels": 2}},
      {"mesh": "tri.ply", "subdivide": {"scheme": "loop", "levels": 2}},
      {"mesh": "tri.ply"},
      {"mesh": "torus"}, {"mesh": "cylinder"}, {"mesh": "cone"}, {"mesh": "disk"},
      {"mesh": "geosphere"}]})");
  const Scene s = load_scene(path, {});
  ASSERT_EQ(s.objects.size(), 10u);
  EXPECT_EQ(s.objects[0].mesh->positions.size(), 26u);
  EXPECT_EQ(s.objects[0].mesh->triangle_count(), 48u);
  EXPECT_EQ(s.objects[0].mesh->normals.size(), 26u);
  EXPECT_EQ(s.objects[1].mesh->triangle_count(), 48u * 16);
  EXPECT_EQ(s.objects[2].mesh->triangle_count(), 32u);  // 16 quads
  EXPECT_EQ(s.objects[3].mesh->triangle_count(), 16u);
  EXPECT_EQ(s.objects[4].mesh->triangle_count(), 1u);
  EXPECT_EQ(s.objects[5].mesh->triangle_count(), 2u * 24 * 48);
  EXPECT_EQ(s.objects[9].mesh->triangle_count(), 8u * 256);
  for (const Object& o : s.objects) o.mesh->validate();
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "subdivide": {"scheme": "butterfly"}}]})"),
            "s.json: objects[0].subdivide.scheme: expected \"loop\" or \"catmull-clark\"");
  EXPECT_EQ(
      error_of(R"({"objects": [{"mesh": "cube", "subdivide": {"scheme": "loop", "levels": 7}}]})"),
      "s.json: objects[0].subdivide.levels: must be in [1, 6]");
  EXPECT_EQ(
      error_of(
          R"({"objects": [{"mesh": "teapot", "subdivide": {"scheme": "loop", "levels": 6}}]})"),
      "s.json: objects[0].subdivide.levels: 6 levels would make more than 8 million triangles");
  // The gasket's tetrahedra touch at their corners: not a manifold, so not subdivided.
  EXPECT_NE(error_of(R"({"objects": [{"mesh": "gasket", "subdivide": {"scheme": "loop"}}]})")
                .find("s.json: objects[0].subdivide: half-edge mesh: "),
            std::string::npos);
}

TEST(SceneFile, FogAndNodeLights) {
  const Scene s = parse_scene(R"({
    "fog": {"mode": "exp2", "color": [0.5, 0.6, 0.7], "density": 0.25},
    "objects": [{"transform": [{"translate": [0, 3, 0]}], "mesh": "cube",
                 "lights": [{"type": "point", "position": [1, 0, 0]}]}]})",
                              "s.json", ".");
  ASSERT_TRUE(s.fog.has_value());
  EXPECT_EQ(s.fog->mode, shading::FogMode::kExponentialSquared);
  EXPECT_EQ(s.fog->color, glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_EQ(s.fog->density, 0.25f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].light.position, glm::vec4(1, 3, 0, 1));
  EXPECT_EQ(error_of(R"({"fog": {"mode": "fuzzy"}})"),
            "s.json: fog.mode: expected \"linear\", \"exp\" or \"exp2\"");
  EXPECT_EQ(error_of(R"({"fog": {"mode": "linear", "start": 2, "end": 2}})"),
            "s.json: fog: linear fog needs start ≠ end");
  EXPECT_EQ(error_of(R"({"fog": {"density": -1}})"), "s.json: fog.density: must be in [0, 1e+06]");
  EXPECT_EQ(
      error_of(R"({"objects": [{"lights": [{"type": "point", "position": [0, 0, 0],
                                                   "space": "eye"}]}]})"),
      "s.json: objects[0].lights[0].space: a node's light moves with the node: give no space");
  EXPECT_EQ(error_of(R"({"objects": [{"lights": {}}]})"),
            "s.json: objects[0].lights: expected a list");
}

TEST(SceneFile, EmptyAndDegenerateMeshesDrawNothing) {
  const Scene s = parse_scene(R"({"size": [16, 16], "objects": [{"positions": []},
      {"positions": [[0, 0, 0], [0, 0, 0], [0, 0, 0]]}]})",
                              "s.json", ".");
  const ImageRgba8 image = render_scene(s, {0});
  for (const Rgba8& p : image.pixels()) ASSERT_EQ(p, (Rgba8{0, 0, 0, 255}));
}

}  // namespace
}  // namespace facet::scene

namespace facet::scene {
namespace {

// An image texture on a quad filling an orthographic view: with NEAREST and REPLACE each
// quadrant of the picture is one texel of the 2×2 image, the image's bottom row at the bottom.
TEST(SceneFile, ImageTexturesAndMappings) {
  const facet::testing::TempDir dir;
  ImageRgba8 image(2, 2);
  image.at(0, 0) = {255, 0, 0, 255};
  image.at(1, 0) = {0, 255, 0, 255};
  image.at(0, 1) = {0, 0, 255, 255};
  image.at(1, 1) = {255, 255, 0, 255};
  write_image(dir.path() + "/four.png", image);
  const std::string path = dir.write("s.json", R"({"size": [64, 64],
    "camera": {"type": "ortho", "left": 0, "right": 1, "bottom": 0, "top": 1, "near": -1, "far": 1},
    "objects": [{"positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "indices": [0, 1, 2, 0, 2, 3],
                 "mapping": {"surface": "plane"}, "shading": "unlit",
                 "texture": {"image": "four.png", "filter": "nearest", "function": "replace"}}]})");
  const Scene s = load_scene(path);
  ASSERT_EQ(s.objects[0].textures.size(), 1u);
  const ImageRgba8 out = render_scene(s, {0});
  EXPECT_EQ(out.at(10, 10), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(out.at(50, 10), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(out.at(10, 50), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(out.at(50, 50), (Rgba8{255, 255, 0, 255}));
  // Two units: the picture modulated by a uniform grey checkerboard.
  const std::string two = dir.write("t.json", R"({"size": [64, 64],
    "camera": {"type": "ortho", "left": 0, "right": 1, "bottom": 0, "top": 1, "near": -1, "far": 1},
    "objects": [{"positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "indices": [0, 1, 2, 0, 2, 3],
                 "mapping": {"surface": "plane", "scale": 2}, "shading": "unlit",
                 "texture": [{"image": "four.png", "filter": "nearest", "function": "replace",
                              "wrap": "repeat"},
                             {"checkerboard": {"size": 2, "square": 1, "dark": [0.5, 0.5, 0.5],
                                               "light": [0.5, 0.5, 0.5]}, "filter": "nearest"}]}]})");
  const ImageRgba8 halves = render_scene(load_scene(two), {0});
  EXPECT_EQ(halves.at(5, 5), (Rgba8{128, 0, 0, 255}));  // scale 2: the image four times
  EXPECT_EQ(halves.at(21, 5), (Rgba8{0, 128, 0, 255}));
  EXPECT_EQ(halves.at(37, 5), (Rgba8{128, 0, 0, 255}));
}

TEST(SceneFile, TextureErrorsNameTheMember) {
  const std::string quad =
      R"("positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0]], "mapping": "plane", )";
  auto object = [&](const std::string& members) {
    return R"({"objects": [{)" + quad + members + "}]}";
  };
  EXPECT_EQ(error_of(object(R"("texture": {"checkerboard": true, "filter": "anisotropic"})")),
            "s.json: objects[0].texture.filter: expected \"nearest\", \"bilinear\" or "
            "\"trilinear\"");
  EXPECT_EQ(error_of(object(R"("texture": {"checkerboard": true, "wrap": "clamped"})")),
            "s.json: objects[0].texture.wrap: expected repeat, mirrored-repeat, clamp-to-edge, "
            "clamp-to-border or clamp");
  EXPECT_EQ(error_of(object(
                R"("texture": {"checkerboard": true, "mag_filter": "linear-mipmap-linear"})")),
            "s.json: objects[0].texture: sampler: the magnification filter is NEAREST or LINEAR");
  EXPECT_EQ(error_of(object(R"("texture": {"checkerboard": true, "function": "multiply"})")),
            "s.json: objects[0].texture.function: expected modulate, decal, blend, replace or add");
  EXPECT_EQ(error_of(object(R"("texture": {"checkerboard": true, "image": "a.png"})")),
            "s.json: objects[0].texture: give one of \"image\" (a PNG or PNM file), "
            "\"checkerboard\", \"bumps\" or \"render\"");
  EXPECT_EQ(error_of(object(R"("texture": {"checkerboard": true, "height_to_normals": "x"})")),
            "s.json: objects[0].texture.height_to_normals: expected a number");
  EXPECT_EQ(error_of(object(R"("texture": {"render": {"camera": {"type": "perspective"}},
                                           "height_to_normals": 1})")),
            "s.json: objects[0].texture.height_to_normals: needs a texture, not a rendered view");
  EXPECT_EQ(error_of(object(R"("texture": [{"checkerboard": {"square": 0}}])")),
            "s.json: objects[0].texture[0].checkerboard.square: must be in [1, 4096]");
  EXPECT_NE(error_of(object(R"("texture": {"image": "no-such.png"})")).find("no-such.png"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "texture": {"checkerboard": true}}]})"),
            "s.json: objects[0].texture: the mesh has no texture coordinates (give a \"mapping\": "
            "sphere, cylinder, box or plane)");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "mapping": "torus"}]})"),
            "s.json: objects[0].mapping.surface: expected \"mesh\", \"plane\", \"cylinder\", "
            "\"sphere\" or \"box\"");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "mapping": {"surface": "sphere",
                                      "axis": [0, 1, 0], "seam": [0, 2, 0]}}]})"),
            "s.json: objects[0].mapping.seam: must not be zero or along the axis");
  EXPECT_EQ(error_of(R"({"objects": [{"mesh": "cube", "mapping": {"surface": "mesh"}}]})"),
            "s.json: objects[0].mapping: the mesh has no texture coordinates of its own");
}

}  // namespace
}  // namespace facet::scene
