// A procedural height field in uv (sine_texture.h, bump_grid_texture.h): one height per query,
// grey when read as a colour (the scene loader refuses one as an albedo). Holds no memory.
#pragma once

#include "textures/texture.h"

namespace mapray {

class HeightField : public Texture {
 public:
  // One query, with the field's filter.
  virtual float height(const TextureQuery& query) const = 0;

  void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const final {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = height(queries[i]);
  }
  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const final {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = glm::vec3(height(queries[i]));
  }
  size_t memory_bytes() const final { return 0; }
};

}  // namespace mapray
