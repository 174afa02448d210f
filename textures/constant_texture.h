// A texture with one colour everywhere: the "texture" behind a constant material parameter.
// Exact by construction; no filtering, no failure modes.
#pragma once

#include <glm/glm.hpp>

#include "textures/texture.h"

namespace mapray {

class ConstantTexture : public Texture {
 public:
  explicit ConstantTexture(glm::vec3 value) : value_(value) {}

  glm::vec3 eval(const TextureQuery&) const override { return value_; }
  size_t memory_bytes() const override { return 0; }
  glm::vec3 value() const { return value_; }

 private:
  glm::vec3 value_;
};

}  // namespace mapray
