// Linking: the fragment shader's inputs matched to the vertex shader's outputs by name (the
// fixed-function ones by the pairs GLSL 1.10 gives: gl_FrontColor to gl_Color …), the varyings
// laid out one after another, the attributes and the fragment outputs given their locations,
// and the uniforms of both stages given GL's.
#include "facet/glsl/program.hpp"

#include <algorithm>
#include <charconv>
#include <set>

namespace facet::glsl {

namespace {

// The vertex output that feeds a fragment input of the fixed-function interface.
std::string_view vertex_output_for(std::string_view fragment_input) {
  if (fragment_input == "gl_Color") return "gl_FrontColor";
  if (fragment_input == "gl_SecondaryColor") return "gl_FrontSecondaryColor";
  return fragment_input;  // gl_TexCoord, gl_FogFragCoord, gl_ClipDistance and the user's own
}

// The vertex output back faces take for a fragment input with GL_VERTEX_PROGRAM_TWO_SIDE, or
// none.
std::string_view back_output_for(std::string_view fragment_input) {
  if (fragment_input == "gl_Color") return "gl_BackColor";
  if (fragment_input == "gl_SecondaryColor") return "gl_BackSecondaryColor";
  return {};
}

// The fragment inputs the rasterizer gives, not the vertex stage.
bool rasterizer_input(std::string_view name) {
  return name == "gl_FragCoord" || name == "gl_FrontFacing" || name == "gl_PointCoord";
}

bool same_type(const Variable& a, const Variable& b) {
  return a.scalar == b.scalar && a.rows == b.rows && a.columns == b.columns &&
         a.array_size == b.array_size && a.sampler == b.sampler;
}

std::string type_name(const Variable& v) {
  static const char* const kScalars[] = {"float", "int", "uint", "bool"};
  std::string s = kScalars[static_cast<int>(v.scalar)];
  if (v.columns > 1)
    s = "mat" + std::to_string(v.columns) +
        (v.rows != v.columns ? "x" + std::to_string(v.rows) : "");
  else if (v.rows > 1)
    s = (v.scalar == Scalar::kFloat ? "" : s.substr(0, 1)) + "vec" + std::to_string(v.rows);
  if (v.array_size > 0) s += "[" + std::to_string(v.array_size) + "]";
  return s;
}

}  // namespace

Program::Program(std::shared_ptr<const Shader> vertex, std::shared_ptr<const Shader> fragment)
    : vertex_(std::move(vertex)),
      fragment_(std::move(fragment)),
      vertex_code_(*vertex_),
      fragment_code_(*fragment_) {}

const Uniform* Program::uniform_at(int location, int* element) const noexcept {
  for (const Uniform& u : uniforms_) {
    const int n = std::max(u.variable.array_size, 1);
    if (location >= u.location && location < u.location + n) {
      *element = location - u.location;
      return &u;
    }
  }
  return nullptr;
}

int Program::uniform_location(std::string_view name) const {
  // A trailing "[k]" names element k of an array.
  int element = 0;
  std::string_view base = name;
  if (name.ends_with(']')) {
    const std::size_t open = name.rfind('[');
    if (open == std::string_view::npos) return -1;
    const std::string_view digits = name.substr(open + 1, name.size() - open - 2);
    const auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), element);
    if (error != std::errc() || end != digits.data() + digits.size() || element < 0) return -1;
    base = name.substr(0, open);
  }
  for (const Uniform& u : uniforms_) {
    if (u.variable.name != base) continue;
    if (element > 0 && element >= u.variable.array_size) return -1;
    if (name.ends_with(']') && u.variable.array_size == 0) return -1;
    return u.location + element;
  }
  return -1;
}

int Program::attribute_location(std::string_view name) const {
  for (const Attribute& a : attributes_)
    if (a.variable.name == name) return a.location;
  return -1;
}

struct Linker {
  static LinkResult link(std::shared_ptr<const Shader> vs, std::shared_ptr<const Shader> fs,
                         const LinkOptions& options) {
    LinkResult result;
    const auto fail = [&](std::string message) {
      result.program.reset();
      result.log += "error: " + message + "\n";
      return result;
    };
    if (!vs || !fs) return fail("a program needs a vertex and a fragment shader");
    if (vs->stage != Stage::kVertex) return fail("the vertex shader is not one");
    if (fs->stage != Stage::kFragment) return fail("the fragment shader is not one");
    std::shared_ptr<Program> p(new Program(vs, fs));

    // Varyings, in the order of the fragment shader's inputs.
    for (const Variable& in : fs->inputs) {
      if (rasterizer_input(in.name)) continue;
      const Variable* out = vs->output(vertex_output_for(in.name));
      if (out == nullptr) {
        if (in.builtin()) continue;  // a fixed-function input no vertex output writes: 0
        return fail("fragment shader input '" + in.name + "' is not written by the vertex shader");
      }
      if (in.scalar != out->scalar || in.rows != out->rows || in.columns != out->columns ||
          (in.array_size != out->array_size && !in.builtin()))
        return fail("'" + in.name + "' is " + type_name(*out) + " in the vertex shader and " +
                    type_name(in) + " in the fragment shader");
      if (in.scalar != Scalar::kFloat && out->interpolation != Interpolation::kFlat &&
          in.interpolation != Interpolation::kFlat)
        return fail("integer varying '" + in.name + "' must be flat");
      Varying v;
      v.name = in.name;
      v.vertex_slot = out->slot;
      v.fragment_slot = in.slot;
      v.components = std::min(in.slots(), out->slots());
      v.varying = p->varying_floats_;
      v.interpolation =
          in.interpolation != Interpolation::kSmooth ? in.interpolation : out->interpolation;
      p->varying_floats_ += v.components;
      p->varyings_.push_back(v);
    }
    // The back colours, after the rest.
    for (Varying& v : p->varyings_) {
      const std::string_view back = back_output_for(v.name);
      const Variable* out = back.empty() ? nullptr : vs->output(back);
      if (out == nullptr) continue;
      v.back_vertex_slot = out->slot;
      v.back_varying = p->varying_floats_;
      p->varying_floats_ += v.components;
    }
    if (p->varying_floats_ > kMaxVaryingFloats)
      return fail("the varyings take " + std::to_string(p->varying_floats_) +
                  " floats, more than " + std::to_string(kMaxVaryingFloats));

    // Attributes: layout(location), then glBindAttribLocation, then the lowest free ones (0
    // left to gl_Vertex where the shader reads it, as generic attribute 0 is the vertex).
    std::set<int> taken;
    if (vs->input("gl_Vertex") != nullptr) taken.insert(0);
    std::vector<const Variable*> unplaced;
    for (const Variable& in : vs->inputs) {
      if (in.builtin()) continue;
      int location = in.location;
      if (const auto bound = options.attribute_locations.find(in.name);
          location < 0 && bound != options.attribute_locations.end())
        location = bound->second;
      if (location < 0) {
        unplaced.push_back(&in);
        continue;
      }
      const int span = in.columns * std::max(in.array_size, 1);
      if (location + span > kMaxVertexAttribs)
        return fail("attribute '" + in.name + "' does not fit at location " +
                    std::to_string(location));
      for (int k = 0; k < span; ++k) taken.insert(location + k);
      p->attributes_.push_back({in, location});
    }
    for (const Variable* in : unplaced) {
      const int span = in->columns * std::max(in->array_size, 1);
      int location = 0;
      const auto free = [&](int at) {
        for (int k = 0; k < span; ++k)
          if (taken.count(at + k) != 0) return false;
        return true;
      };
      while (location + span <= kMaxVertexAttribs && !free(location)) ++location;
      if (location + span > kMaxVertexAttribs) return fail("too many attributes");
      for (int k = 0; k < span; ++k) taken.insert(location + k);
      p->attributes_.push_back({*in, location});
    }

    // Colours: gl_FragColor to every draw buffer, gl_FragData[k] to buffer k, the user's
    // outputs by layout(location), glBindFragDataLocation, or (one alone) to buffer 0.
    std::vector<const Variable*> user_outputs;
    for (const Variable& out : fs->outputs)
      if (!out.builtin()) user_outputs.push_back(&out);
    const Variable* frag_color = fs->output("gl_FragColor");
    const Variable* frag_data = fs->output("gl_FragData");
    if ((frag_color != nullptr || frag_data != nullptr) && !user_outputs.empty())
      return fail(
          "the fragment shader writes both gl_FragColor or gl_FragData and its own outputs");
    if (frag_color != nullptr && frag_data != nullptr)
      return fail("the fragment shader writes both gl_FragColor and gl_FragData");
    if (frag_color != nullptr)
      for (auto& c : p->colors_) c = ColorOutput{frag_color->slot, 4};
    if (frag_data != nullptr)
      for (int k = 0; k < std::min(std::max(frag_data->array_size, 1), kMaxDrawBuffers); ++k)
        p->colors_[static_cast<std::size_t>(k)] =
            ColorOutput{frag_data->slot + 4u * static_cast<std::uint32_t>(k), 4};
    for (const Variable* out : user_outputs) {
      int location = out->location;
      if (const auto bound = options.fragment_data_locations.find(out->name);
          location < 0 && bound != options.fragment_data_locations.end())
        location = bound->second;
      if (location < 0 && user_outputs.size() == 1) location = 0;
      if (location < 0) return fail("fragment output '" + out->name + "' has no location");
      for (int k = 0; k < std::max(out->array_size, 1); ++k) {
        const int at = location + k;
        if (at >= kMaxDrawBuffers)
          return fail("fragment output '" + out->name + "' has no draw buffer");
        if (p->colors_[static_cast<std::size_t>(at)])
          return fail("two fragment outputs at location " + std::to_string(at));
        p->colors_[static_cast<std::size_t>(at)] =
            ColorOutput{out->slot + static_cast<std::uint32_t>(k * out->rows), out->rows};
      }
    }

    // Uniforms: the vertex stage's, then the fragment stage's not in it; one location for each
    // array element.
    int next = 0;
    const auto add_uniforms = [&](const Shader& s, bool vertex) -> std::optional<std::string> {
      for (const Variable& u : s.uniforms) {
        if (u.builtin()) {
          (vertex ? p->vertex_builtins_ : p->fragment_builtins_).push_back(&u);
          continue;
        }
        auto found = std::find_if(p->uniforms_.begin(), p->uniforms_.end(),
                                  [&](const Uniform& x) { return x.variable.name == u.name; });
        if (found != p->uniforms_.end()) {
          if (!same_type(found->variable, u))
            return "uniform '" + u.name + "' is " + type_name(found->variable) +
                   " in one shader and " + type_name(u) + " in the other";
          (vertex ? found->vertex_slot : found->fragment_slot) = static_cast<int>(u.slot);
          continue;
        }
        Uniform x;
        x.variable = u;
        x.location = next;
        (vertex ? x.vertex_slot : x.fragment_slot) = static_cast<int>(u.slot);
        next += std::max(u.array_size, 1);
        p->uniforms_.push_back(x);
      }
      return std::nullopt;
    };
    if (const auto error = add_uniforms(*vs, true)) return fail(*error);
    if (const auto error = add_uniforms(*fs, false)) return fail(*error);
    result.program = std::move(p);
    return result;
  }
};

LinkResult link(std::shared_ptr<const Shader> vertex, std::shared_ptr<const Shader> fragment,
                const LinkOptions& options) {
  return Linker::link(std::move(vertex), std::move(fragment), options);
}

}  // namespace facet::glsl
