#include "textures/texture.h"

#include <cmath>

namespace mapray {

void Texture::eval_float(std::span<const TextureQuery> queries, std::span<float> out) const {
  for (size_t i = 0; i < queries.size(); ++i) {
    const glm::vec3 c = eval(queries[i]);
    out[i] = 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
  }
}

glm::vec2 Texture::difference_step(const TextureQuery& query) const {
  glm::vec2 half = 0.5f * (glm::abs(query.duv_dx) + glm::abs(query.duv_dy));
  // NaN (no footprint) or unbounded: the finest step, as for a point lookup.
  for (int k = 0; k < 2; ++k)
    if (!std::isfinite(half[k]) || !(half[k] > kFinestDifferenceStep))
      half[k] = kFinestDifferenceStep;
  return half;
}

}  // namespace mapray
