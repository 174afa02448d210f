// Point-sampled uv checkerboard; see checkerboard.h for the method and its failure modes.
#include "textures/checkerboard.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace mapray {

namespace {

// The parity of floor(s), in a way that cannot overflow: fmod keeps huge values meaningful
// (all floats beyond 2^24 are even integers, so their parity is 0 as fmod says).
int floor_parity(float s) {
  const double f = std::floor(double(s));
  const double m = std::fmod(f, 2.0);  // -1, 0 or 1
  return m != 0.0 ? 1 : 0;
}

}  // namespace

CheckerboardTexture::CheckerboardTexture(glm::vec3 color_a, glm::vec3 color_b, glm::vec2 uv_scale)
    : color_a_(color_a), color_b_(color_b), uv_scale_(uv_scale) {}

glm::vec3 CheckerboardTexture::eval(const TextureQuery& query) const {
  // The footprint is ignored (point sampling); see the header.
  return lookup(query.uv);
}

glm::vec3 CheckerboardTexture::lookup(glm::vec2 uv) const {
  const glm::vec2 s = uv * uv_scale_;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
    return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  return (floor_parity(s.x) ^ floor_parity(s.y)) == 0 ? color_a_ : color_b_;
}

}  // namespace mapray
