// The triangle workload of `facet bench triangles` through Mesa's OSMesa (llvmpipe) and through
// Facet, in one run, with the same thread count for both; prints both figures, the ratio, and
// how closely the two last frames agree.
//
//   facet_osmesa_bench [--count N] [--size PX] [--width W] [--height H] [--threads T]
//                      [--frames F] [--shading flat|gouraud|phong] [--lights L]
//
// Flat and Gouraud use GL 1.x vertex arrays with colours. Phong runs a GLSL program that
// evaluates the same lighting equation as Facet's Phong shader (Blinn–Phong, point lights with
// attenuation, an infinite viewer) per fragment, with the same normals, lights and material.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/triangle_bench.hpp"
#include "bench/triangle_workload.hpp"
#include "facet/shading/lighting.hpp"

namespace {

using facet::bench::BenchShading;
using facet::bench::TriangleVertex;

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "osmesa: %s\n", why.c_str());
  std::exit(1);
}

// The GL 2.0 entry points the Phong program needs, from OSMesa.
struct Gl20 {
  PFNGLCREATESHADERPROC CreateShader;
  PFNGLSHADERSOURCEPROC ShaderSource;
  PFNGLCOMPILESHADERPROC CompileShader;
  PFNGLGETSHADERIVPROC GetShaderiv;
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
  PFNGLCREATEPROGRAMPROC CreateProgram;
  PFNGLATTACHSHADERPROC AttachShader;
  PFNGLBINDATTRIBLOCATIONPROC BindAttribLocation;
  PFNGLLINKPROGRAMPROC LinkProgram;
  PFNGLGETPROGRAMIVPROC GetProgramiv;
  PFNGLUSEPROGRAMPROC UseProgram;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
  PFNGLUNIFORM1FPROC Uniform1f;
  PFNGLUNIFORM3FVPROC Uniform3fv;
  PFNGLUNIFORM4FVPROC Uniform4fv;
  PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray;

  Gl20() {
    load(CreateShader, "glCreateShader");
    load(ShaderSource, "glShaderSource");
    load(CompileShader, "glCompileShader");
    load(GetShaderiv, "glGetShaderiv");
    load(GetShaderInfoLog, "glGetShaderInfoLog");
    load(CreateProgram, "glCreateProgram");
    load(AttachShader, "glAttachShader");
    load(BindAttribLocation, "glBindAttribLocation");
    load(LinkProgram, "glLinkProgram");
    load(GetProgramiv, "glGetProgramiv");
    load(UseProgram, "glUseProgram");
    load(GetUniformLocation, "glGetUniformLocation");
    load(Uniform1f, "glUniform1f");
    load(Uniform3fv, "glUniform3fv");
    load(Uniform4fv, "glUniform4fv");
    load(UniformMatrix4fv, "glUniformMatrix4fv");
    load(VertexAttribPointer, "glVertexAttribPointer");
    load(EnableVertexAttribArray, "glEnableVertexAttribArray");
  }

  template <typename F>
  static void load(F& f, const char* name) {
    f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
    if (!f) die(std::string("no ") + name);
  }
};

constexpr const char* kVertexShader = R"(#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 projection;
uniform mat4 modelview;
varying vec3 eye_position;
varying vec3 eye_normal;
void main() {
  vec4 eye = modelview * vec4(position, 1.0);
  eye_position = eye.xyz / eye.w;
  eye_normal = mat3(modelview) * normal;
  gl_Position = projection * eye;
}
)";

// LIGHTS is defined in front of this text.
constexpr const char* kFragmentShader = R"(
uniform vec4 light_position[LIGHTS];
uniform vec3 light_ambient[LIGHTS];
uniform vec3 light_diffuse[LIGHTS];
uniform vec3 light_specular[LIGHTS];
uniform vec3 light_attenuation[LIGHTS];
uniform vec3 global_ambient;
uniform vec3 material_ambient;
uniform vec3 material_diffuse;
uniform vec3 material_specular;
uniform vec3 material_emission;
uniform float shininess;
uniform float alpha;
varying vec3 eye_position;
varying vec3 eye_normal;
void main() {
  float length_n = length(eye_normal);
  vec3 n = length_n > 0.0 ? eye_normal / length_n : vec3(0.0, 0.0, 1.0);
  vec3 color = material_emission + material_ambient * global_ambient;
  for (int i = 0; i < LIGHTS; ++i) {
    vec3 to_light = light_position[i].xyz / light_position[i].w - eye_position;
    float d = length(to_light);
    vec3 l = d > 0.0 ? to_light / d : n;
    vec3 a = light_attenuation[i];
    float attenuation = 1.0 / (a.x + a.y * d + a.z * d * d);
    float l_dot_n = dot(l, n);
    vec3 c = material_ambient * light_ambient[i];
    if (l_dot_n > 0.0) {
      c += material_diffuse * light_diffuse[i] * l_dot_n;
      vec3 h = l + vec3(0.0, 0.0, 1.0);
      float length_h = length(h);
      float cosine = length_h > 0.0 ? dot(n, h / length_h) : 0.0;
      c += material_specular * light_specular[i] * pow(max(cosine, 0.0), shininess);
    }
    color += attenuation * c;
  }
  gl_FragColor = vec4(clamp(color, 0.0, 1.0), alpha);
}
)";

GLuint compile(const Gl20& gl, GLenum type, const std::string& source) {
  const GLuint shader = gl.CreateShader(type);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    die(std::string("shader: ") + log);
  }
  return shader;
}

// The Phong program with the workload's lights and material set, and the vertex arrays bound.
void setup_phong(const facet::bench::TriangleWorkload& w, int light_count,
                 const std::vector<TriangleVertex>& v, const std::vector<glm::vec3>& normals) {
  const Gl20 gl;
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, compile(gl, GL_VERTEX_SHADER, kVertexShader));
  gl.AttachShader(program, compile(gl, GL_FRAGMENT_SHADER,
                                   "#version 120\n#define LIGHTS " + std::to_string(light_count) +
                                       "\n" + kFragmentShader));
  gl.BindAttribLocation(program, 0, "position");
  gl.BindAttribLocation(program, 1, "normal");
  gl.LinkProgram(program);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) die("the Phong program does not link");
  gl.UseProgram(program);
  const auto at = [&](const char* name) { return gl.GetUniformLocation(program, name); };
  const auto vec3 = [&](const char* name, glm::vec3 value) {
    gl.Uniform3fv(at(name), 1, &value[0]);
  };
  const float w_ = float(w.width), h_ = float(w.height);
  const float ortho[16] = {2 / w_, 0, 0, 0, 0, 2 / h_, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1};
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  gl.UniformMatrix4fv(at("projection"), 1, GL_FALSE, ortho);
  gl.UniformMatrix4fv(at("modelview"), 1, GL_FALSE, identity);
  const std::vector<facet::shading::Light> lights = facet::bench::bench_lights(w, light_count);
  std::vector<glm::vec4> position;
  std::vector<glm::vec3> ambient, diffuse, specular, attenuation;
  for (const facet::shading::Light& l : lights) {
    position.push_back(l.position);
    ambient.push_back(l.ambient);
    diffuse.push_back(l.diffuse);
    specular.push_back(l.specular);
    attenuation.push_back({l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation});
  }
  const GLsizei n = light_count;
  gl.Uniform4fv(at("light_position"), n, &position[0][0]);
  gl.Uniform3fv(at("light_ambient"), n, &ambient[0][0]);
  gl.Uniform3fv(at("light_diffuse"), n, &diffuse[0][0]);
  gl.Uniform3fv(at("light_specular"), n, &specular[0][0]);
  gl.Uniform3fv(at("light_attenuation"), n, &attenuation[0][0]);
  const facet::shading::Material m = facet::bench::bench_material();
  const facet::shading::LightingModel model;
  vec3("global_ambient", model.global_ambient);
  vec3("material_ambient", m.ambient);
  vec3("material_diffuse", m.diffuse);
  vec3("material_specular", m.specular);
  vec3("material_emission", m.emission);
  gl.Uniform1f(at("shininess"), m.shininess);
  gl.Uniform1f(at("alpha"), m.alpha);
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(TriangleVertex), &v[0].position);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), normals.data());
}

double time_osmesa(const facet::bench::TriangleWorkload& w, int frames,
                   const facet::bench::BenchShader& shader, std::string& renderer,
                   std::vector<unsigned char>& buffer) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) die("cannot create a context");
  buffer.assign(static_cast<std::size_t>(w.width) * w.height * 4, 0);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w.width, w.height))
    die("cannot make the context current");
  renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::vector<TriangleVertex> v = facet::bench::make_triangles(w);
  const std::vector<glm::vec3> normals = facet::bench::make_normals(w);
  glViewport(0, 0, w.width, w.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  if (shader.shading == BenchShading::kPhong) {
    setup_phong(w, shader.lights, v, normals);
  } else {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w.width, 0, w.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(shader.shading == BenchShading::kFlat ? GL_FLAT : GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(TriangleVertex), &v[0].position);
    glColorPointer(4, GL_FLOAT, sizeof(TriangleVertex), &v[0].color);
  }
  glClearColor(0, 0, 0, 1);
  auto frame = [&] {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    glFinish();
  };
  frame();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) frame();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  OSMesaDestroyContext(ctx);
  return seconds / frames;
}

}  // namespace

int main(int argc, char** argv) {
  facet::bench::TriangleWorkload w;
  int threads = 2, frames = 10;
  std::string shading = "gouraud";
  facet::bench::BenchShader shader;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--count")
      w.count = std::atoi(v.c_str());
    else if (k == "--size")
      w.leg = std::atof(v.c_str());
    else if (k == "--width")
      w.width = std::atoi(v.c_str());
    else if (k == "--height")
      w.height = std::atoi(v.c_str());
    else if (k == "--threads")
      threads = std::atoi(v.c_str());
    else if (k == "--frames")
      frames = std::atoi(v.c_str());
    else if (k == "--shading")
      shading = v;
    else if (k == "--lights")
      shader.lights = std::atoi(v.c_str());
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::optional<BenchShading> s = facet::bench::parse_bench_shading(shading);
  if (w.count < 1 || frames < 1 || threads < 0 || w.width < 1 || w.height < 1 || w.leg <= 0 || !s ||
      shader.lights < 1 || shader.lights > 8) {
    std::fprintf(stderr, "bad arguments\n");
    return 2;
  }
  shader.shading = *s;
  // llvmpipe reads its thread count when the first context is created (0 = no worker threads).
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  std::string renderer;
  std::vector<unsigned char> mesa_frame;
  const double mesa = time_osmesa(w, frames, shader, renderer, mesa_frame);
  facet::ImageRgba8 facet_frame;
  const facet::bench::TriangleTiming facet =
      facet::bench::time_facet_triangles(w, threads, frames, shader, &facet_frame);
  // Both frames have row 0 at the bottom.
  std::size_t close = 0;
  for (std::size_t i = 0; i < facet_frame.pixel_count(); ++i) {
    const facet::Rgba8 p = facet_frame.pixels()[i];
    const unsigned char* q = &mesa_frame[4 * i];
    close += std::max({std::abs(p.r - q[0]), std::abs(p.g - q[1]), std::abs(p.b - q[2])}) <= 2;
  }
  std::printf("workload: %d triangles, legs %g px, %dx%d, %d threads, %s", w.count, w.leg, w.width,
              w.height, threads, shading.c_str());
  if (shader.shading == BenchShading::kPhong) std::printf(" with %d lights", shader.lights);
  std::printf(", %d frames\n", frames);
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s  (%s)\n", "osmesa", mesa * 1e3,
              w.count / mesa / 1e6, renderer.c_str());
  std::printf("%-10s %10.3f ms/frame %10.3f Mtri/s\n", "facet", facet.seconds_per_frame * 1e3,
              facet.mtris_per_second);
  std::printf("facet speed / osmesa speed: %.3f\n", mesa / facet.seconds_per_frame);
  std::printf("last frames agree within 2/255 on %.2f%% of pixels\n",
              100.0 * double(close) / double(facet_frame.pixel_count()));
  return 0;
}
