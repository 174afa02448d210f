#include "textures/texture.h"

namespace mapray {

void Texture::eval_float(std::span<const TextureQuery> queries, std::span<float> out) const {
  for (size_t i = 0; i < queries.size(); ++i) {
    const glm::vec3 c = eval(queries[i]);
    out[i] = 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
  }
}

}  // namespace mapray
