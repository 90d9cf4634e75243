// What a shader's texture lookups (kSample) ask of whoever binds textures to units — GL's
// texture units in Facet's GL — lane by lane.
#pragma once

#include <cstdint>

#include "facet/glsl/ir.hpp"

namespace facet::glsl {

// One lookup over the lanes of `lanes` (bit l for lane l): each lane's unit, coordinates,
// derivatives (implicit level of detail), shadow reference and level or bias, as the bits of
// the interpreter's values (floats but the unit, an int); the four results written to out.
struct SampleLanes {
  const Lookup* lookup = nullptr;
  unsigned lanes = 0;
  const std::uint32_t* unit = nullptr;
  const std::uint32_t* coords[3] = {};
  const std::uint32_t* ddx[3] = {};
  const std::uint32_t* ddy[3] = {};
  const std::uint32_t* reference = nullptr;
  const std::uint32_t* lod = nullptr;
  std::uint32_t* out[4] = {};
};

class Textures {
 public:
  // Writes each lane's filtered texel, (0, 0, 0, 1) where the unit has no complete texture of
  // the lookup's kind. Called from several threads at once.
  virtual void sample(const SampleLanes& s) const = 0;

 protected:
  ~Textures() = default;
};

}  // namespace facet::glsl
