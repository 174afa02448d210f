// A texture with one colour everywhere: the "texture" behind a constant material parameter.
// Exact by construction; no filtering, no failure modes.
#pragma once

#include <glm/glm.hpp>

#include "textures/texture.h"

namespace mapray {

class ConstantTexture : public Texture {
 public:
  explicit ConstantTexture(glm::vec3 value) : value_(value) {}

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = value_;
  }
  size_t memory_bytes() const override { return 0; }

 private:
  glm::vec3 value_;
};

}  // namespace mapray
