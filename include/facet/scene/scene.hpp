// Scene — what `facet render` draws: an image size and background, a camera (view and
// projection matrices), lights and a lighting model, fog, and objects, each a mesh with a model
// matrix, a colour, a material and a shading mode. A scene file's node hierarchy arrives here
// flattened, every object carrying the product of its ancestors' transforms and every light
// attached to a node carried into world coordinates by them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "facet/geom/mesh.hpp"
#include "facet/pipeline/sampler.hpp"
#include "facet/pipeline/texture.hpp"
#include "facet/pipeline/texture_environment.hpp"
#include "facet/shading/fog.hpp"
#include "facet/shading/light.hpp"
#include "facet/shading/lighting.hpp"
#include "facet/shading/material.hpp"
#include "facet/shading/shadow_map.hpp"

namespace facet::scene {

// Unlit: the vertex colours times the object's colour. Lit: the object's material under the
// scene's lights — flat (one colour per face, from its face normal), Gouraud or Phong.
enum class Shading { kUnlit, kFlat, kGouraud, kPhong };

struct Camera {
  glm::mat4 view{1};
  glm::mat4 projection{1};
};

// One texture unit of an object: its texture (shared between objects that use the same image),
// how it is sampled and how it combines with the colour before it.
// Render to texture: the scene seen by another camera, drawn into a texture each time the scene
// is drawn (a picture in the picture: a screen, a security monitor). Objects textured this way
// are left out of those views.
struct RenderedView {
  glm::mat4 view{1}, projection{1};
  int width = 256, height = 256;
};

struct ObjectTexture {
  std::shared_ptr<const pipeline::Texture> texture;  // null for a rendered view
  std::optional<RenderedView> rendered;
  pipeline::Sampler sampler;
  pipeline::TextureFunction function = pipeline::TextureFunction::kModulate;
  glm::vec4 env_color{0, 0, 0, 0};
  bool translucent_texels = false;  // the texture has alpha and some texel's is below 1
};

// How an object moves while the shutter is open (motion blur): at shutter time τ in [0, 1] its
// model matrix is model · T(τ·translate) · R(τ·rotate_degrees about rotate_axis).
struct Motion {
  glm::vec3 translate{0};
  float rotate_degrees = 0;
  glm::vec3 rotate_axis{0, 1, 0};
};

// A mirror or a glass: the object Phong-lit and mixed with its environment
// (shading/environment_mapping.hpp) — a given cube map, or one rendered from the object's centre
// (six 90° views of the rest of the scene, the texts' six cameras) each time the scene is drawn.
// With `sphere_map`, a sphere map (GL's SPHERE_MAP) is looked up instead: a given picture of a
// mirror ball, or one made from the rendered cube for the camera's view each time.
struct ObjectEnvironment {
  std::shared_ptr<const pipeline::Texture> cube;  // null: rendered from the scene
  int size = 128;                                 // a rendered cube's side
  bool sphere_map = false;
  std::shared_ptr<const pipeline::Texture> sphere;  // a given sphere map; null: made
  float reflectivity = 0.8f;
  float refraction_ratio = 0;  // η = n₁/n₂; 0: a mirror
};

// Bump or normal mapping (shading/bump_mapping.hpp): the object Phong-lit with its normals
// perturbed by a height map or a tangent-space normal map, read with the mesh's coordinates.
struct ObjectBump {
  std::shared_ptr<const pipeline::Texture> texture;
  pipeline::Sampler sampler;
  bool normal_map = false;
  float scale = 0.05f;
};

struct Object {
  std::shared_ptr<const geom::Mesh> mesh;
  glm::mat4 model{1};
  glm::vec4 color{1, 1, 1, 1};  // multiplies the vertex colours (white when the mesh has none)
  Shading shading = Shading::kUnlit;
  shading::Material material;  // for lit shading
  bool keep_shading = false;   // overrides of every object's shading leave it (a shadow)
  // Applied in order to the lit (or unlit) colour, before fog, all from the mesh's texture
  // coordinates (which the mesh must then have).
  std::vector<ObjectTexture> textures;
  std::optional<Motion> motion;
  std::optional<ObjectEnvironment> environment;
  std::optional<ObjectBump> bump;
  bool casts_shadow = true;  // with the scene's shadows (a ground need not: the map then fits
                             // the objects above it)

  // Drawn after the opaque objects, blended, without depth writes: a lit object whose material's
  // alpha is below 1, an unlit one whose colour's or vertex colours' alpha is, and either with a
  // texture unit whose texels' alpha is below 1 where its function passes that alpha on (all but
  // DECAL).
  bool translucent() const noexcept;
};

// A light of the scene: fixed in the world (set under the camera's view), or in eye
// coordinates, moving with the camera.
struct SceneLight {
  shading::Light light;
  bool in_eye_space = false;
};

// Shadow mapping from one light (shading/shadow_map.hpp): every opaque object casts; Phong-shaded
// objects receive (the test is per fragment).
struct Shadows {
  int light = 0;  // index into the scene's lights (or the default rig when it has none)
  int size = 1024;
  float bias = 0.002f;
  shading::ShadowFilter filter = shading::ShadowFilter::kPercentageCloser;
};

// A slide projector on one of the lights (shading/projector.hpp): the slide's colour scales that
// light's diffuse and specular terms on Phong-shaded objects, and only inside its frustum when
// the slide clamps to a black border (the default).
struct SceneProjector {
  int light = 0;                 // a point or spot light of the scene's
  glm::vec3 at{0}, up{0, 1, 0};  // where it aims, in the light's space (world or eye)
  float fovy = 30;               // the frustum's height in degrees; its width from the slide's
  ObjectTexture slide;
};

struct Scene {
  int width = 640, height = 480;
  glm::vec4 background{0, 0, 0, 1};
  Camera camera;
  std::vector<SceneLight> lights;  // none: lit objects get default_lights()
  shading::LightingModel lighting;
  bool two_sided = false;
  std::optional<shading::Fog> fog;  // for every object, lit or not
  std::optional<Shadows> shadows;
  std::optional<SceneProjector> projector;
  std::vector<Object> objects;
};

// The light rig lit objects get when a scene has no lights: a white key light from the upper
// left front, a dimmer fill from the right and a rim light from behind, all fixed to the camera.
std::vector<SceneLight> default_lights();

// The default scene of `facet render` and `make run`: the Utah teapot, Phong shaded in a glazed
// red, on a grey ground plane that fades into the background with distance (linear fog), under
// a key, a fill and a rim light, with the key light's projected shadow; the teapot tessellated with
// `teapot_divisions` per patch side (geom::teapot_mesh).
Scene default_scene(int width = 960, int height = 540, int teapot_divisions = 12);

// A scene that frames a model: a perspective camera looking at its bounding box's centre from
// the front and a little above, at a distance that fits the box in view; the model Gouraud
// shaded under the default lights.
Scene scene_for_mesh(std::shared_ptr<const geom::Mesh> mesh, int width, int height);

}  // namespace facet::scene
