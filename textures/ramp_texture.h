// A colour ramp along u: colours spread evenly over [0, 1] of the scaled u, blended linearly,
// the same along v (a 1D texture, what a texgen plane feeds: the lecture's "colour ramp").
//
// Method: s = u * uv_scale.x, clamped to [0, 1] or wrapped (repeat: frac(s), so the ramp starts
// again every unit); the colour at s is the linear blend of the two colours around it.
// Known failure modes: it is read at the sample alone (it is smooth, but a repeating ramp's
// jump back to its first colour aliases where it is minified).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "textures/texture.h"
#include "textures/wrap_mode.h"

namespace mapray {

class RampTexture final : public Texture {
 public:
  // At least one colour; wrap is clamp or repeat (mirror folds s back and forth).
  RampTexture(std::vector<glm::vec3> colors, WrapMode wrap, glm::vec2 uv_scale);

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  size_t memory_bytes() const override { return colors_.size() * sizeof(glm::vec3); }

  glm::vec3 at(float u) const;

 private:
  std::vector<glm::vec3> colors_;
  WrapMode wrap_;
  glm::vec2 uv_scale_;
};

}  // namespace mapray
