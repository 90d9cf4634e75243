// The slide projector's matrix and lookup.
#include "facet/shading/projector.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/core/error.hpp"
#include "facet/pipeline/texture_environment.hpp"

namespace facet::shading {

glm::mat4 projector_matrix(glm::vec3 position, glm::vec3 at, glm::vec3 up, float fovy_degrees,
                           float aspect) {
  if (!(fovy_degrees > 0 && fovy_degrees < 180))
    throw_invalid_argument("projector field of view", fovy_degrees, "must be in (0, 180) degrees");
  if (!(aspect > 0 && std::isfinite(aspect)))
    throw_invalid_argument("projector aspect", aspect, "must be positive");
  const glm::vec3 d = at - position;
  if (!(glm::length(d) > 0)) throw Error(ErrorKind::kInvalidArgument, "projector: aims at itself");
  if (!(glm::length(glm::cross(d, up)) > 1e-6f * glm::length(d) * glm::length(up)))
    throw Error(ErrorKind::kInvalidArgument, "projector: up is along the direction it aims");
  // Near and far only shape r, which a 2D slide does not read: s, t and q are P's first, second
  // and fourth rows, independent of them.
  const glm::mat4 bias(glm::vec4(0.5f, 0, 0, 0), glm::vec4(0, 0.5f, 0, 0), glm::vec4(0, 0, 1, 0),
                       glm::vec4(0.5f, 0.5f, 0, 1));
  return bias * glm::perspective(glm::radians(fovy_degrees), aspect, 1.0f, 2.0f) *
         glm::lookAt(position, at, up);
}

glm::vec3 projected_color(const Projector& projector, glm::vec4 strq, glm::vec4 ddx,
                          glm::vec4 ddy) noexcept {
  if (!(strq.q > 0)) return glm::vec3(0);
  // r is left out: the slide is a 2D texture, and r/q would only add work.
  strq.p = ddx.p = ddy.p = 0;
  const pipeline::TextureUnit unit{projector.slide.get(), projector.sampler};
  return glm::vec3(pipeline::unit_texel(unit, strq, ddx, ddy));
}

}  // namespace facet::shading
