// Parsing the JSON scene format into a Scene.
#include "facet/scene/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "facet/core/error.hpp"
#include "facet/core/file_io.hpp"
#include "facet/core/image_file.hpp"
#include "facet/core/image_limits.hpp"
#include "facet/geom/mesh_file.hpp"
#include "facet/geom/teapot.hpp"
#include "facet/scene/mesh_sources.hpp"
#include "facet/shading/bump_mapping.hpp"
#include "facet/shading/procedural_textures.hpp"
#include "facet/shading/texture_mapping.hpp"

namespace facet::scene {
namespace {

using nlohmann::json;

// Reads values out of the JSON tree, naming the member path in every error.
class Reader {
 public:
  Reader(std::string name, std::string base_dir)
      : name_(std::move(name)), base_(std::move(base_dir)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw Error(ErrorKind::kInput, str_cat(name_, ": ", path, ": ", why));
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e30) fail(path, "must be finite");
    return v;
  }

  std::vector<double> numbers(const json& j, const std::string& path, std::size_t lo,
                              std::size_t hi) const {
    if (!j.is_array() || j.size() < lo || j.size() > hi) {
      fail(path, lo == hi ? str_cat("expected an array of ", lo, " numbers")
                          : str_cat("expected an array of ", lo, " to ", hi, " numbers"));
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); ++i)
      v.push_back(number(j[i], str_cat(path, "[", i, "]")));
    return v;
  }

  glm::vec3 vec3(const json& j, const std::string& path) const {
    const auto v = numbers(j, path, 3, 3);
    return {v[0], v[1], v[2]};
  }

  glm::vec4 color(const json& j, const std::string& path) const {
    const auto v = numbers(j, path, 3, 4);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0 || v[i] > 1) fail(str_cat(path, "[", i, "]"), "colour components are in [0, 1]");
    }
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
  }

  glm::vec3 rgb(const json& j, const std::string& path) const { return glm::vec3(color(j, path)); }

  double number_in(const json& j, const std::string& path, double lo, double hi) const {
    const double v = number(j, path);
    if (v < lo || v > hi) fail(path, str_cat("must be in [", lo, ", ", hi, "]"));
    return v;
  }

  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false");
    return j.get<bool>();
  }

  glm::mat4 matrix(const json& j, const std::string& path) const {
    const auto v = numbers(j, path, 16, 16);
    glm::mat4 m;
    float* p = glm::value_ptr(m);
    for (int i = 0; i < 16; ++i) p[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
    return m;  // column-major, as GL
  }

  void only(const json& j, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(path, "expected an object");
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) fail(path, str_cat("unknown member '", key, "'"));
    }
  }

  Camera camera(const json& j, const std::string& path, float aspect) const;
  SceneLight light(const json& j, const std::string& path) const;
  void lighting(const json& j, const std::string& path, Scene& scene) const;
  shading::Fog fog(const json& j, const std::string& path) const;
  void lights(const json& j, const std::string& path, const glm::mat4* node_model,
              Scene& scene) const;
  shading::Material material(const json& j, const std::string& path) const;
  Shadows shadows(const json& j, const std::string& path) const {
    only(j, path, {"light", "size", "bias", "filter"});
    Shadows s;
    auto whole = [&](const char* key, double lo, double hi) {
      const double v = number_in(j[key], path + "." + key, lo, hi);
      if (v != std::floor(v)) fail(path + "." + key, "must be a whole number");
      return static_cast<int>(v);
    };
    if (j.contains("light")) s.light = whole("light", 0, 7);
    if (j.contains("size")) s.size = whole("size", 16, 8192);
    if (j.contains("bias")) s.bias = static_cast<float>(number_in(j["bias"], path + ".bias", 0, 1));
    if (j.contains("filter")) {
      const std::string f = name(j["filter"], path + ".filter", "\"nearest\" or \"pcf\"");
      if (f == "nearest")
        s.filter = shading::ShadowFilter::kNearest;
      else if (f != "pcf")
        fail(path + ".filter", "expected \"nearest\" or \"pcf\"");
    }
    return s;
  }
  SceneProjector projector(const json& j, const std::string& path) {
    only(j, path, {"light", "at", "up", "fovy", "texture"});
    SceneProjector out;
    if (j.contains("light")) {
      const double v = number_in(j["light"], path + ".light", 0, 7);
      if (v != std::floor(v)) fail(path + ".light", "must be a whole number");
      out.light = static_cast<int>(v);
    }
    if (!j.contains("at")) fail(path, "needs \"at\": where it aims");
    out.at = vec3(j["at"], path + ".at");
    if (j.contains("up")) out.up = vec3(j["up"], path + ".up");
    if (j.contains("fovy"))
      out.fovy = static_cast<float>(number_in(j["fovy"], path + ".fovy", 1, 170));
    if (!j.contains("texture")) fail(path, "needs a \"texture\": the slide");
    const json& t = j["texture"];
    if (t.is_object() && t.contains("render"))
      fail(path + ".texture", "a slide cannot be a rendered view");
    out.slide = texture_unit(t, path + ".texture");
    if (!t.contains("wrap")) {
      out.slide.sampler.wrap_s = out.slide.sampler.wrap_t = pipeline::TextureWrap::kClampToBorder;
      out.slide.sampler.border_color = glm::vec4(0);
    }
    return out;
  }
  std::vector<ObjectTexture> textures(const json& j, const std::string& path);
  ObjectTexture texture_unit(const json& j, const std::string& path);
  std::shared_ptr<const geom::Mesh> mapped(std::shared_ptr<const geom::Mesh> mesh, const json& j,
                                           const std::string& path) const;
  std::string name(const json& j, const std::string& path, const std::string& expected) const {
    if (!j.is_string()) fail(path, "expected " + expected);
    return j.get<std::string>();
  }
  glm::mat4 transform(const json& j, const std::string& path) const;
  std::shared_ptr<const geom::Mesh> mesh(const json& j, const std::string& path);
  std::shared_ptr<const geom::Mesh> base_mesh(const json& j, const std::string& path);
  void node(const json& j, const std::string& path, const glm::mat4& parent, Scene& scene);

 private:
  std::string name_, base_;
  std::map<std::string, std::shared_ptr<const geom::Mesh>> files_;
  // Each image file read once, with whether some texel's alpha is below 1.
  struct CachedImage {
    std::shared_ptr<const pipeline::Texture> texture;
    bool translucent = false;
  };
  std::map<std::string, CachedImage> images_;
};

Camera Reader::camera(const json& j, const std::string& path, float aspect) const {
  if (!j.is_object() || !j.contains("type")) fail(path, "expected an object with a \"type\"");
  const json& type = j["type"];
  Camera c;
  auto view = [&] {
    if (!j.contains("eye")) return glm::mat4(1);
    const glm::vec3 eye = vec3(j["eye"], path + ".eye");
    const glm::vec3 at = j.contains("at") ? vec3(j["at"], path + ".at") : glm::vec3(0);
    const glm::vec3 up = j.contains("up") ? vec3(j["up"], path + ".up") : glm::vec3(0, 1, 0);
    if (glm::length(glm::cross(at - eye, up)) < 1e-12f)
      fail(path, "eye, at and up must not be collinear");
    return glm::lookAt(eye, at, up);
  };
  if (type == "perspective") {
    only(j, path, {"type", "eye", "at", "up", "fovy", "near", "far"});
    const double fovy = j.contains("fovy") ? number(j["fovy"], path + ".fovy") : 45;
    const double near = j.contains("near") ? number(j["near"], path + ".near") : 0.1;
    const double far = j.contains("far") ? number(j["far"], path + ".far") : 100;
    if (fovy <= 0 || fovy >= 180) fail(path + ".fovy", "must be in (0, 180) degrees");
    if (near <= 0 || far <= near) fail(path, "needs 0 < near < far");
    c.view = view();
    c.projection = glm::perspective(static_cast<float>(glm::radians(fovy)), aspect,
                                    static_cast<float>(near), static_cast<float>(far));
  } else if (type == "ortho") {
    only(j, path, {"type", "eye", "at", "up", "left", "right", "bottom", "top", "near", "far"});
    double v[6];
    const char* names[6] = {"left", "right", "bottom", "top", "near", "far"};
    for (int i = 0; i < 6; ++i) {
      if (!j.contains(names[i])) fail(path, str_cat("needs \"", names[i], "\""));
      v[i] = number(j[names[i]], str_cat(path, ".", names[i]));
    }
    if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5])
      fail(path, "left/right, bottom/top and near/far must differ");
    c.view = view();
    c.projection =
        glm::ortho(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                   static_cast<float>(v[3]), static_cast<float>(v[4]), static_cast<float>(v[5]));
  } else if (type == "matrix") {
    only(j, path, {"type", "view", "projection"});
    if (j.contains("view")) c.view = matrix(j["view"], path + ".view");
    if (j.contains("projection")) c.projection = matrix(j["projection"], path + ".projection");
  } else {
    fail(path + ".type", "must be \"perspective\", \"ortho\" or \"matrix\"");
  }
  return c;
}

glm::mat4 Reader::transform(const json& j, const std::string& path) const {
  if (!j.is_array()) fail(path, "expected a list of operations");
  glm::mat4 m(1);
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = str_cat(path, "[", i, "]");
    const json& op = j[i];
    if (!op.is_object() || op.size() != 1)
      fail(p, "expected one of {\"translate\": …}, {\"rotate\": …}, {\"scale\": …}");
    const auto it = op.begin();  // an object of one member
    const std::string key = it.key();
    const json& value = it.value();
    if (key == "translate") {
      m = glm::translate(m, vec3(value, p + ".translate"));
    } else if (key == "rotate") {
      const auto v = numbers(value, p + ".rotate", 4, 4);
      const glm::vec3 axis(v[1], v[2], v[3]);
      if (glm::length(axis) == 0) fail(p + ".rotate", "the axis must not be zero");
      m = glm::rotate(m, static_cast<float>(glm::radians(v[0])), axis);
    } else if (key == "scale") {
      m = glm::scale(m, value.is_number()
                            ? glm::vec3(static_cast<float>(number(value, p + ".scale")))
                            : vec3(value, p + ".scale"));
    } else if (key == "matrix") {
      m = m * matrix(value, p + ".matrix");
    } else {
      fail(p, str_cat("unknown operation '", key, "'"));
    }
  }
  return m;
}

std::shared_ptr<const geom::Mesh> Reader::mesh(const json& j, const std::string& path) {
  std::shared_ptr<const geom::Mesh> base = base_mesh(j, path);
  if (!j.contains("subdivide")) return base;
  const std::string p = path + ".subdivide";
  const json& s = j["subdivide"];
  if (!s.is_object())
    fail(p, "expected {\"scheme\": \"loop\" or \"catmull-clark\", \"levels\": N}");
  only(s, p, {"scheme", "levels"});
  const std::optional<SubdivisionScheme> scheme =
      s.contains("scheme") && s["scheme"].is_string()
          ? parse_subdivision_scheme(s["scheme"].get<std::string>())
          : std::nullopt;
  if (!scheme) fail(p + ".scheme", "expected \"loop\" or \"catmull-clark\"");
  int levels = 1;
  if (s.contains("levels")) {
    levels = static_cast<int>(number_in(s["levels"], p + ".levels", 1, 6));
    if (levels != s["levels"].get<double>()) fail(p + ".levels", "must be a whole number");
  }
  const std::string name = j.contains("mesh") ? j["mesh"].get<std::string>() : "";
  const std::string source =
      geom::is_mesh_path(name) ? (std::filesystem::path(base_) / name).string() : name;
  const geom::PolygonMesh polygons = subdivision_polygons(source, *base);
  if (subdivided_triangle_count(polygons, *scheme, levels) > kMaxSubdividedTriangles)
    fail(p + ".levels", str_cat(levels, " levels would make more than 8 million triangles"));
  try {
    return std::make_shared<const geom::Mesh>(smooth_mesh(subdivide(polygons, *scheme, levels)));
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::kInvalidArgument) throw;
    fail(p, e.what());
  }
}

std::shared_ptr<const geom::Mesh> Reader::base_mesh(const json& j, const std::string& path) {
  auto result = std::make_shared<geom::Mesh>();
  geom::Mesh& m = *result;
  if (j.contains("mesh")) {
    if (j.contains("positions")) fail(path, "give either \"mesh\" or \"positions\", not both");
    const json& spec = j["mesh"];
    if (!spec.is_string())
      fail(path + ".mesh",
           "expected a name (cube, gasket, sphere, teapot, torus, cylinder, cone, disk, "
           "geosphere) or an OBJ or PLY file");
    const std::string what = spec.get<std::string>();
    if (j.contains("tessellation") && what != "teapot")
      fail(path + ".tessellation", "applies to the teapot only");
    if (what == "teapot" && j.contains("tessellation") && j["tessellation"].is_object()) {
      const std::string p = path + ".tessellation";
      only(j["tessellation"], p, {"tolerance"});
      if (!j["tessellation"].contains("tolerance")) fail(p, "expected {\"tolerance\": T}");
      const double tolerance = number_in(j["tessellation"]["tolerance"], p + ".tolerance", 0, 1);
      if (!(tolerance > 0)) fail(p + ".tolerance", "must be positive");
      return std::make_shared<const geom::Mesh>(geom::teapot_mesh_adaptive(tolerance));
    }
    if (what == "teapot" && j.contains("tessellation")) {
      const int divisions =
          static_cast<int>(number_in(j["tessellation"], path + ".tessellation", 1, 64));
      if (divisions != j["tessellation"].get<double>())
        fail(path + ".tessellation", "must be a whole number");
      return std::make_shared<const geom::Mesh>(*named_mesh(what, divisions));
    }
    if (std::optional<geom::Mesh> named = named_mesh(what)) {
      return std::make_shared<const geom::Mesh>(std::move(*named));
    }
    const std::filesystem::path file = std::filesystem::path(base_) / what;
    auto& cached = files_[file.string()];
    if (!cached) cached = std::make_shared<const geom::Mesh>(geom::read_mesh(file.string()));
    return cached;
  }
  if (!j.contains("positions")) fail(path, "needs \"mesh\" or \"positions\"");
  if (j.contains("tessellation")) fail(path + ".tessellation", "applies to the teapot only");
  const json& pos = j["positions"];
  if (!pos.is_array()) fail(path + ".positions", "expected a list of [x, y, z]");
  for (std::size_t i = 0; i < pos.size(); ++i)
    m.positions.push_back(vec3(pos[i], str_cat(path, ".positions[", i, "]")));
  if (j.contains("colors")) {
    const json& col = j["colors"];
    if (!col.is_array() || col.size() != pos.size())
      fail(path + ".colors", str_cat("expected ", pos.size(), " colours, one per position"));
    for (std::size_t i = 0; i < col.size(); ++i)
      m.colors.push_back(color(col[i], str_cat(path, ".colors[", i, "]")));
  }
  if (j.contains("indices")) {
    const json& idx = j["indices"];
    if (!idx.is_array()) fail(path + ".indices", "expected a list of indices");
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const std::string p = str_cat(path, ".indices[", i, "]");
      if (!idx[i].is_number_integer() || idx[i].get<long long>() < 0)
        fail(p, "expected a non-negative integer");
      const auto v = idx[i].get<long long>();
      if (v >= static_cast<long long>(pos.size()))
        fail(p, str_cat("index ", v, " is past the ", pos.size(), " positions"));
      m.indices.push_back(static_cast<std::uint32_t>(v));
    }
    if (m.indices.size() % 3 != 0) fail(path + ".indices", "needs three indices per triangle");
  } else {
    if (pos.size() % 3 != 0)
      fail(path + ".positions", "needs three positions per triangle (or \"indices\")");
    for (std::size_t i = 0; i < pos.size(); ++i) m.indices.push_back(static_cast<std::uint32_t>(i));
  }
  return result;
}

SceneLight Reader::light(const json& j, const std::string& path) const {
  only(j, path,
       {"type", "direction", "position", "color", "ambient", "diffuse", "specular", "attenuation",
        "spot_direction", "cutoff", "exponent", "space"});
  if (!j.contains("type") || !j["type"].is_string())
    fail(path + ".type", "expected \"directional\", \"point\" or \"spot\"");
  const std::string type = j["type"];
  SceneLight out;
  shading::Light& l = out.light;
  if (type == "directional") {
    if (!j.contains("direction")) fail(path, "a directional light needs \"direction\"");
    const glm::vec3 d = vec3(j["direction"], path + ".direction");
    if (glm::length(d) == 0) fail(path + ".direction", "must not be zero");
    l.position = glm::vec4(glm::normalize(d), 0);
  } else if (type == "point" || type == "spot") {
    if (!j.contains("position")) fail(path, str_cat("a ", type, " light needs \"position\""));
    l.position = glm::vec4(vec3(j["position"], path + ".position"), 1);
    if (type == "spot") {
      if (!j.contains("spot_direction")) fail(path, "a spot light needs \"spot_direction\"");
      l.spot_direction = vec3(j["spot_direction"], path + ".spot_direction");
      if (glm::length(l.spot_direction) == 0) fail(path + ".spot_direction", "must not be zero");
      l.spot_cutoff = j.contains("cutoff")
                          ? static_cast<float>(number_in(j["cutoff"], path + ".cutoff", 0, 90))
                          : 30.0f;
      if (j.contains("exponent"))
        l.spot_exponent = static_cast<float>(number_in(j["exponent"], path + ".exponent", 0, 128));
    }
  } else {
    fail(path + ".type", "expected \"directional\", \"point\" or \"spot\"");
  }
  if (j.contains("color")) l.diffuse = l.specular = rgb(j["color"], path + ".color");
  if (j.contains("ambient")) l.ambient = rgb(j["ambient"], path + ".ambient");
  if (j.contains("diffuse")) l.diffuse = rgb(j["diffuse"], path + ".diffuse");
  if (j.contains("specular")) l.specular = rgb(j["specular"], path + ".specular");
  if (j.contains("attenuation")) {
    if (l.directional()) fail(path + ".attenuation", "directional lights are not attenuated");
    const glm::vec3 a = vec3(j["attenuation"], path + ".attenuation");
    if (a.x < 0 || a.y < 0 || a.z < 0 || a.x + a.y + a.z == 0)
      fail(path + ".attenuation", "coefficients are ≥ 0, not all zero");
    l.constant_attenuation = a.x;
    l.linear_attenuation = a.y;
    l.quadratic_attenuation = a.z;
  }
  if (j.contains("space")) {
    const json& space = j["space"];
    if (space != "world" && space != "eye") fail(path + ".space", "expected \"world\" or \"eye\"");
    out.in_eye_space = space == "eye";
  }
  return out;
}

void Reader::lighting(const json& j, const std::string& path, Scene& scene) const {
  only(j, path, {"ambient", "local_viewer", "two_sided", "model"});
  if (j.contains("ambient")) scene.lighting.global_ambient = rgb(j["ambient"], path + ".ambient");
  if (j.contains("local_viewer"))
    scene.lighting.local_viewer = boolean(j["local_viewer"], path + ".local_viewer");
  if (j.contains("two_sided")) scene.two_sided = boolean(j["two_sided"], path + ".two_sided");
  if (j.contains("model")) {
    const json& m = j["model"];
    if (m != "phong" && m != "blinn-phong")
      fail(path + ".model", "expected \"phong\" or \"blinn-phong\"");
    scene.lighting.reflection =
        m == "phong" ? shading::ReflectionModel::kPhong : shading::ReflectionModel::kBlinnPhong;
  }
}

shading::Fog Reader::fog(const json& j, const std::string& path) const {
  only(j, path, {"mode", "color", "density", "start", "end"});
  shading::Fog f;
  if (j.contains("mode")) {
    const json& m = j["mode"];
    const std::optional<shading::FogMode> mode =
        m.is_string() ? shading::parse_fog_mode(m.get<std::string>()) : std::nullopt;
    if (!mode) fail(path + ".mode", "expected \"linear\", \"exp\" or \"exp2\"");
    f.mode = *mode;
  }
  if (j.contains("color")) f.color = rgb(j["color"], path + ".color");
  if (j.contains("density"))
    f.density = static_cast<float>(number_in(j["density"], path + ".density", 0, 1e6));
  if (j.contains("start")) f.start = static_cast<float>(number(j["start"], path + ".start"));
  if (j.contains("end")) f.end = static_cast<float>(number(j["end"], path + ".end"));
  if (f.mode == shading::FogMode::kLinear && f.start == f.end)
    fail(path, "linear fog needs start ≠ end");
  return f;
}

// A list of lights: the scene's (world or eye coordinates), or a node's, carried into world
// coordinates by the node's transform so that they move with it.
void Reader::lights(const json& j, const std::string& path, const glm::mat4* node_model,
                    Scene& scene) const {
  if (!j.is_array()) fail(path, "expected a list");
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = str_cat(path, "[", i, "]");
    SceneLight l = light(j[i], p);
    if (node_model) {
      if (l.in_eye_space) fail(p + ".space", "a node's light moves with the node: give no space");
      l.light = shading::to_eye(l.light, *node_model);
    }
    scene.lights.push_back(l);
  }
}

shading::Material Reader::material(const json& j, const std::string& path) const {
  only(j, path, {"ambient", "diffuse", "specular", "emission", "shininess"});
  shading::Material m;
  if (j.contains("ambient")) m.ambient = rgb(j["ambient"], path + ".ambient");
  if (j.contains("diffuse")) {
    const glm::vec4 d = color(j["diffuse"], path + ".diffuse");
    m.diffuse = glm::vec3(d);
    m.alpha = d.a;
  }
  if (j.contains("specular")) m.specular = rgb(j["specular"], path + ".specular");
  if (j.contains("emission")) m.emission = rgb(j["emission"], path + ".emission");
  if (j.contains("shininess"))
    m.shininess = static_cast<float>(number_in(j["shininess"], path + ".shininess", 0, 128));
  return m;
}

std::vector<ObjectTexture> Reader::textures(const json& j, const std::string& path) {
  if (j.is_object()) return {texture_unit(j, path)};
  if (!j.is_array() || j.empty()) fail(path, "expected a texture or a list of textures");
  if (j.size() > 8) fail(path, "at most 8 texture units");
  std::vector<ObjectTexture> out;
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(texture_unit(j[i], str_cat(path, "[", i, "]")));
  return out;
}

ObjectTexture Reader::texture_unit(const json& j, const std::string& path) {
  only(j, path,
       {"image", "checkerboard", "bumps", "render", "filter", "min_filter", "mag_filter", "wrap",
        "border", "lod_bias", "min_lod", "max_lod", "function", "env_color", "height_to_normals"});
  ObjectTexture t;
  if (int(j.contains("image")) + int(j.contains("checkerboard")) + int(j.contains("bumps")) +
          int(j.contains("render")) !=
      1)
    fail(path,
         "give one of \"image\" (a PNG or PNM file), \"checkerboard\", \"bumps\" or \"render\"");
  if (j.contains("render")) {
    const std::string p = path + ".render";
    const json& r = j["render"];
    only(r, p, {"camera", "size"});
    RenderedView v;
    if (r.contains("size")) {
      const auto size = numbers(r["size"], p + ".size", 2, 2);
      for (std::size_t k = 0; k < 2; ++k)
        if (size[k] < 1 || size[k] > 4096 || size[k] != std::floor(size[k]))
          fail(str_cat(p, ".size[", k, "]"), "sides are whole numbers in [1, 4096]");
      v.width = static_cast<int>(size[0]);
      v.height = static_cast<int>(size[1]);
    }
    if (!r.contains("camera")) fail(p, "needs a \"camera\"");
    const Camera c = camera(r["camera"], p + ".camera",
                            static_cast<float>(v.width) / static_cast<float>(v.height));
    v.view = c.view;
    v.projection = c.projection;
    t.rendered = v;
  } else if (j.contains("bumps")) {
    const std::string p = path + ".bumps";
    const json& b = j["bumps"];
    only(b, p, {"size", "count"});
    auto whole = [&](const char* key, double lo, double hi, int fallback) {
      if (!b.contains(key)) return fallback;
      const double v = number_in(b[key], p + "." + key, lo, hi);
      if (v != std::floor(v)) fail(p + "." + key, "must be a whole number");
      return static_cast<int>(v);
    };
    const int size = whole("size", 4, 4096, 128);
    const int count = whole("count", 1, size / 4.0, 8);
    t.texture = std::make_shared<const pipeline::Texture>(shading::bumps_texture(size, count));
  } else if (j.contains("image")) {
    const std::string file =
        (std::filesystem::path(base_) / name(j["image"], path + ".image", "a file name")).string();
    CachedImage& cached = images_[file];
    if (!cached.texture) {
      try {
        cached.texture = std::make_shared<const pipeline::Texture>(
            pipeline::texture_from_image(ByteImageView(read_image(file))));
      } catch (const Error& e) {
        fail(path + ".image", e.what());
      }
      const int channels = pipeline::channels_of(cached.texture->format());
      const std::vector<glm::vec4>& texels = cached.texture->level(0).texels;
      cached.translucent =
          (channels == 2 || channels == 4) &&
          std::any_of(texels.begin(), texels.end(), [](const glm::vec4& c) { return c.a < 1; });
    }
    t.texture = cached.texture;
    t.translucent_texels = cached.translucent;
  } else {
    const std::string p = path + ".checkerboard";
    const json& c = j["checkerboard"];
    shading::Checkerboard board;
    if (!c.is_boolean()) {
      only(c, p, {"size", "square", "dark", "light"});
      auto whole = [&](const char* key, double lo, double hi) {
        const double v = number_in(c[key], p + "." + key, lo, hi);
        if (v != std::floor(v)) fail(p + "." + key, "must be a whole number");
        return static_cast<int>(v);
      };
      if (c.contains("size")) board.size = whole("size", 1, 4096);
      if (c.contains("square")) board.square = whole("square", 1, 4096);
      if (c.contains("dark")) board.dark = rgb(c["dark"], p + ".dark");
      if (c.contains("light")) board.light = rgb(c["light"], p + ".light");
    } else if (!c.get<bool>()) {
      fail(p, "expected true or {size, square, dark, light}");
    }
    t.texture = std::make_shared<const pipeline::Texture>(shading::checkerboard_texture(board));
  }
  if (j.contains("height_to_normals")) {
    if (t.rendered) fail(path + ".height_to_normals", "needs a texture, not a rendered view");
    const auto scale = static_cast<float>(
        number_in(j["height_to_normals"], path + ".height_to_normals", -1000, 1000));
    t.texture = std::make_shared<const pipeline::Texture>(
        shading::normal_map_from_height(*t.texture, scale));
    t.translucent_texels = false;
  }
  pipeline::Sampler& s = t.sampler;
  s.min_filter = pipeline::TextureFilter::kLinearMipmapLinear;  // trilinear unless told
  if (j.contains("filter")) {
    const std::optional<pipeline::Sampler> preset = pipeline::sampler_for_filtering(
        name(j["filter"], path + ".filter", "\"nearest\", \"bilinear\" or \"trilinear\""));
    if (!preset) fail(path + ".filter", "expected \"nearest\", \"bilinear\" or \"trilinear\"");
    s = *preset;
  }
  const char* filters =
      "a GL filter name (nearest, linear, nearest-mipmap-nearest, linear-mipmap-nearest, "
      "nearest-mipmap-linear, linear-mipmap-linear)";
  for (const char* key : {"min_filter", "mag_filter"}) {
    if (!j.contains(key)) continue;
    const std::optional<pipeline::TextureFilter> f =
        pipeline::parse_texture_filter(name(j[key], path + "." + key, filters));
    if (!f) fail(path + "." + key, str_cat("expected ", filters));
    (std::string_view(key) == "min_filter" ? s.min_filter : s.mag_filter) = *f;
  }
  if (j.contains("wrap")) {
    const json& w = j["wrap"];
    const char* wraps = "repeat, mirrored-repeat, clamp-to-edge, clamp-to-border or clamp";
    auto wrap = [&](const json& v, const std::string& p) {
      const std::optional<pipeline::TextureWrap> m =
          pipeline::parse_texture_wrap(name(v, p, wraps));
      if (!m) fail(p, str_cat("expected ", wraps));
      return *m;
    };
    if (w.is_array()) {
      if (w.size() != 2) fail(path + ".wrap", "expected a mode or [s, t]");
      s.wrap_s = wrap(w[0], path + ".wrap[0]");
      s.wrap_t = wrap(w[1], path + ".wrap[1]");
    } else {
      s.wrap_s = s.wrap_t = s.wrap_r = wrap(w, path + ".wrap");
    }
  }
  if (j.contains("border")) s.border_color = color(j["border"], path + ".border");
  if (j.contains("lod_bias"))
    s.lod_bias = static_cast<float>(number_in(j["lod_bias"], path + ".lod_bias", -16, 16));
  if (j.contains("min_lod"))
    s.min_lod = static_cast<float>(number_in(j["min_lod"], path + ".min_lod", -1000, 1000));
  if (j.contains("max_lod"))
    s.max_lod = static_cast<float>(number_in(j["max_lod"], path + ".max_lod", -1000, 1000));
  try {
    s.validate();
  } catch (const Error& e) {
    fail(path, e.what());
  }
  if (j.contains("function")) {
    const std::optional<pipeline::TextureFunction> f = pipeline::parse_texture_function(
        name(j["function"], path + ".function", "modulate, decal, blend, replace or add"));
    if (!f) fail(path + ".function", "expected modulate, decal, blend, replace or add");
    t.function = *f;
  }
  if (j.contains("env_color")) t.env_color = color(j["env_color"], path + ".env_color");
  return t;
}

std::shared_ptr<const geom::Mesh> Reader::mapped(std::shared_ptr<const geom::Mesh> mesh,
                                                 const json& j, const std::string& path) const {
  const char* surfaces = "\"mesh\", \"plane\", \"cylinder\", \"sphere\" or \"box\"";
  const json spec = j.is_string() ? json{{"surface", j}} : j;
  only(spec, path, {"surface", "by", "axis", "seam", "scale"});
  if (!spec.contains("surface")) fail(path, str_cat("expected a surface: ", surfaces));
  const std::string surface = name(spec["surface"], path + ".surface", surfaces);
  geom::Mesh out;
  if (surface == "mesh") {
    if (mesh->texcoords.empty() && !mesh->positions.empty())
      fail(path, "the mesh has no texture coordinates of its own");
    if (spec.contains("by") || spec.contains("axis") || spec.contains("seam"))
      fail(path, "\"mesh\" keeps the mesh's coordinates: only \"scale\" applies");
    out = *mesh;
  } else {
    std::optional<shading::IntermediateSurface> s;
    if (surface == "plane") s = shading::IntermediateSurface::kPlane;
    if (surface == "cylinder") s = shading::IntermediateSurface::kCylinder;
    if (surface == "sphere") s = shading::IntermediateSurface::kSphere;
    if (surface == "box") s = shading::IntermediateSurface::kBox;
    if (!s) fail(path + ".surface", str_cat("expected ", surfaces));
    shading::SecondMapping by = shading::SecondMapping::kIntermediateNormal;
    if (spec.contains("by")) {
      const char* ways = "\"intermediate-normal\", \"object-normal\" or \"centroid\"";
      const std::string b = name(spec["by"], path + ".by", ways);
      if (b == "object-normal")
        by = shading::SecondMapping::kObjectNormal;
      else if (b == "centroid")
        by = shading::SecondMapping::kCentroid;
      else if (b != "intermediate-normal")
        fail(path + ".by", str_cat("expected ", ways));
    }
    const glm::vec3 axis =
        spec.contains("axis") ? vec3(spec["axis"], path + ".axis") : glm::vec3(0, 1, 0);
    const glm::vec3 seam =
        spec.contains("seam") ? vec3(spec["seam"], path + ".seam") : glm::vec3(0, 0, -1);
    if (!(glm::length(axis) > 1e-6f)) fail(path + ".axis", "must not be zero");
    if (!(glm::length(glm::cross(axis, seam)) > 1e-6f * glm::length(axis) * glm::length(seam)))
      fail(path + ".seam", "must not be zero or along the axis");
    out = shading::with_texture_coordinates(
        *mesh, shading::fit_mapping(*s, by, mesh->bounds(), axis, seam));
  }
  if (spec.contains("scale")) {
    const json& k = spec["scale"];
    const auto v = k.is_number() ? std::vector<double>{number(k, path + ".scale")}
                                 : numbers(k, path + ".scale", 2, 2);
    const glm::vec2 scale{v[0], v.size() == 2 ? v[1] : v[0]};
    for (glm::vec2& st : out.texcoords) st *= scale;
  }
  return std::make_shared<const geom::Mesh>(std::move(out));
}

void Reader::node(const json& j, const std::string& path, const glm::mat4& parent, Scene& scene) {
  only(j, path,
       {"name",      "mesh",         "tessellation", "subdivide", "positions", "colors",  "indices",
        "transform", "matrix",       "color",        "shading",   "material",  "texture", "mapping",
        "motion",    "casts_shadow", "environment",  "bump",      "lights",    "children"});
  glm::mat4 model = parent;
  if (j.contains("transform")) model = model * transform(j["transform"], path + ".transform");
  if (j.contains("matrix")) model = model * matrix(j["matrix"], path + ".matrix");
  if (j.contains("lights")) lights(j["lights"], path + ".lights", &model, scene);
  if (j.contains("mesh") || j.contains("positions")) {
    Object o;
    o.mesh = mesh(j, path);
    o.model = model;
    if (j.contains("color")) o.color = color(j["color"], path + ".color");
    // Without a material, a lit object takes its colour as ambient and diffuse reflectance
    // (GL's colour material).
    o.material.ambient = o.material.diffuse = glm::vec3(o.color);
    o.material.alpha = o.color.a;
    if (j.contains("material")) o.material = material(j["material"], path + ".material");
    if (j.contains("shading")) {
      const json& name = j["shading"];
      const std::optional<Shading> s =
          name.is_string() ? parse_shading(name.get<std::string>()) : std::nullopt;
      if (!s) fail(path + ".shading", "expected \"unlit\", \"flat\", \"gouraud\" or \"phong\"");
      o.shading = *s;
    } else if (j.contains("material")) {
      o.shading = Shading::kGouraud;
    }
    if (j.contains("mapping")) o.mesh = mapped(o.mesh, j["mapping"], path + ".mapping");
    if (j.contains("environment")) {
      const std::string p = path + ".environment";
      const json& e = j["environment"];
      only(e, p, {"map", "reflectivity", "refraction", "size", "faces", "image"});
      ObjectEnvironment env;
      if (e.contains("map")) {
        const std::string m = name(e["map"], p + ".map", "\"cube\" or \"sphere\"");
        if (m != "cube" && m != "sphere") fail(p + ".map", "expected \"cube\" or \"sphere\"");
        env.sphere_map = m == "sphere";
      }
      if (e.contains("faces") && env.sphere_map)
        fail(p + ".faces", "a sphere map is one \"image\", not six faces");
      if (e.contains("image")) {
        if (!env.sphere_map) fail(p + ".image", "is a sphere map's: give \"map\": \"sphere\"");
        const std::string file =
            (std::filesystem::path(base_) / name(e["image"], p + ".image", "a file name")).string();
        try {
          env.sphere = std::make_shared<const pipeline::Texture>(
              pipeline::texture_from_image(ByteImageView(read_image(file))));
        } catch (const Error& err) {
          fail(p + ".image", err.what());
        }
      }
      if (e.contains("reflectivity"))
        env.reflectivity =
            static_cast<float>(number_in(e["reflectivity"], p + ".reflectivity", 0, 1));
      if (e.contains("refraction"))
        env.refraction_ratio =
            static_cast<float>(number_in(e["refraction"], p + ".refraction", 0.1, 10));
      if (e.contains("size")) {
        const double v = number_in(e["size"], p + ".size", 4, 2048);
        if (v != std::floor(v)) fail(p + ".size", "must be a whole number");
        env.size = static_cast<int>(v);
      }
      if (e.contains("faces")) {
        const json& faces = e["faces"];
        if (!faces.is_array() || faces.size() != 6)
          fail(p + ".faces", "expected six image files: +x, -x, +y, -y, +z, -z");
        auto cube = std::make_shared<pipeline::Texture>(pipeline::TextureTarget::kCubeMap,
                                                        pipeline::TextureFormat::kRgba8);
        for (std::size_t f = 0; f < 6; ++f) {
          const std::string fp = str_cat(p, ".faces[", f, "]");
          const std::string file =
              (std::filesystem::path(base_) / name(faces[f], fp, "a file name")).string();
          try {
            cube->set_image(0, to_rgba8(ByteImageView(read_image(file))),
                            static_cast<pipeline::CubeFace>(f));
          } catch (const Error& err) {
            fail(fp, err.what());
          }
        }
        try {
          cube->generate_mipmaps();
        } catch (const Error& err) {
          fail(p + ".faces", err.what());
        }
        env.cube = cube;
      }
      o.environment = env;
      o.shading = Shading::kPhong;
    }
    if (j.contains("bump")) {
      const std::string p = path + ".bump";
      const json& b = j["bump"];
      only(b, p, {"texture", "scale", "method"});
      if (!b.contains("texture")) fail(p, "needs a \"texture\" (the heights or normals)");
      const ObjectTexture t = texture_unit(b["texture"], p + ".texture");
      ObjectBump bump{t.texture, t.sampler};
      if (b.contains("scale"))
        bump.scale = static_cast<float>(number_in(b["scale"], p + ".scale", -100, 100));
      if (b.contains("method")) {
        const std::string m = name(b["method"], p + ".method", "\"height\" or \"normal-map\"");
        if (m == "normal-map")
          bump.normal_map = true;
        else if (m != "height")
          fail(p + ".method", "expected \"height\" or \"normal-map\"");
      }
      if (o.mesh->texcoords.empty() && !o.mesh->positions.empty())
        fail(p, "the mesh has no texture coordinates (give a \"mapping\")");
      o.bump = bump;
      o.shading = Shading::kPhong;
    }
    if (j.contains("casts_shadow"))
      o.casts_shadow = boolean(j["casts_shadow"], path + ".casts_shadow");
    if (j.contains("motion")) {
      const std::string p = path + ".motion";
      const json& m = j["motion"];
      only(m, p, {"translate", "rotate"});
      Motion motion;
      if (m.contains("translate")) motion.translate = vec3(m["translate"], p + ".translate");
      if (m.contains("rotate")) {
        const auto r = numbers(m["rotate"], p + ".rotate", 4, 4);
        motion.rotate_degrees = static_cast<float>(r[0]);
        motion.rotate_axis = {r[1], r[2], r[3]};
        if (!(glm::length(motion.rotate_axis) > 1e-12f))
          fail(p + ".rotate", "the axis must not be zero");
      }
      o.motion = motion;
    }
    if (j.contains("texture")) {
      o.textures = textures(j["texture"], path + ".texture");
      if (o.mesh->texcoords.empty() && !o.mesh->positions.empty())
        fail(path + ".texture",
             "the mesh has no texture coordinates (give a \"mapping\": sphere, cylinder, box or "
             "plane)");
    }
    scene.objects.push_back(std::move(o));
  }
  if (j.contains("children")) {
    const json& c = j["children"];
    if (!c.is_array()) fail(path + ".children", "expected a list of objects");
    for (std::size_t i = 0; i < c.size(); ++i)
      node(c[i], str_cat(path, ".children[", i, "]"), model, scene);
  }
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& name, const std::string& base_dir,
                  const SizeOverride& size) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    int line = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(e.byte, text.size()); ++i)
      line += text[i] == '\n';
    throw Error(ErrorKind::kInput, str_cat(name, ":", line, ": not valid JSON"));
  } catch (const json::exception&) {
    // Numbers beyond double's range.
    throw Error(ErrorKind::kInput, str_cat(name, ": not valid JSON (a number is out of range)"));
  }
  Reader r(name, base_dir);
  r.only(root, "scene",
         {"size", "background", "camera", "lights", "lighting", "fog", "shadows", "projector",
          "objects"});
  Scene scene;
  if (root.contains("size")) {
    const auto v = r.numbers(root["size"], "size", 2, 2);
    for (double d : v) {
      if (d != std::floor(d) || d < 1 || d > ImageLimits{}.max_side)
        r.fail("size", str_cat("sides are whole numbers in [1, ", ImageLimits{}.max_side, "]"));
    }
    scene.width = static_cast<int>(v[0]);
    scene.height = static_cast<int>(v[1]);
    try {
      check_image_size(scene.width, scene.height, ImageLimits{}, "scene size");
    } catch (const Error& e) {
      r.fail("size", e.what());
    }
  }
  if (size.width > 0 && size.height > 0) {
    scene.width = size.width;
    scene.height = size.height;
  }
  if (root.contains("background")) scene.background = r.color(root["background"], "background");
  const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
  if (root.contains("camera")) scene.camera = r.camera(root["camera"], "camera", aspect);
  if (root.contains("lights")) r.lights(root["lights"], "lights", nullptr, scene);
  if (root.contains("lighting")) r.lighting(root["lighting"], "lighting", scene);
  if (root.contains("fog")) scene.fog = r.fog(root["fog"], "fog");
  if (root.contains("shadows")) scene.shadows = r.shadows(root["shadows"], "shadows");
  if (root.contains("projector")) scene.projector = r.projector(root["projector"], "projector");
  if (root.contains("objects")) {
    const json& objects = root["objects"];
    if (!objects.is_array()) r.fail("objects", "expected a list");
    for (std::size_t i = 0; i < objects.size(); ++i)
      r.node(objects[i], str_cat("objects[", i, "]"), glm::mat4(1), scene);
  }
  for (const Object& o : scene.objects) o.mesh->validate();
  if (scene.shadows && !scene.lights.empty() &&
      scene.shadows->light >= static_cast<int>(scene.lights.size()))
    r.fail("shadows.light", str_cat("the scene has ", scene.lights.size(), " lights"));
  if (scene.projector) {
    const std::vector<SceneLight> defaults = default_lights();
    const std::vector<SceneLight>& lights = scene.lights.empty() ? defaults : scene.lights;
    const int l = scene.projector->light;
    if (l >= static_cast<int>(lights.size()))
      r.fail("projector.light", str_cat("the scene has ", lights.size(), " lights"));
    const SceneLight& light = lights[static_cast<std::size_t>(l)];
    if (light.light.directional())
      r.fail("projector.light", "must be a point or spot light (a projector has a position)");
    const glm::vec3 position(light.light.position);
    const glm::vec3 d = scene.projector->at - position;
    if (glm::length(d) == 0) r.fail("projector.at", "is the light's position");
    if (glm::length(glm::cross(d, scene.projector->up)) <=
        1e-6f * glm::length(d) * glm::length(scene.projector->up))
      r.fail("projector.up", "must not be along the direction it aims");
  }
  return scene;
}

std::optional<Shading> parse_shading(std::string_view name) {
  if (name == "unlit") return Shading::kUnlit;
  if (name == "flat") return Shading::kFlat;
  if (name == "gouraud") return Shading::kGouraud;
  if (name == "phong") return Shading::kPhong;
  return std::nullopt;
}

Scene load_scene(const std::string& path, const SizeOverride& size) {
  const std::vector<std::uint8_t> bytes = read_file(path, 256ULL << 20);
  const std::string text(bytes.begin(), bytes.end());
  return parse_scene(text, path, std::filesystem::path(path).parent_path().string(), size);
}

}  // namespace facet::scene
