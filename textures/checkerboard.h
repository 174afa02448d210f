// A procedural checkerboard in uv: squares of size 1/uv_scale, color_a where
// floor(u * su) + floor(v * sv) is even, color_b where it is odd.
//
// Method: point sampling at the hit's uv (exact, no stored data).
// Known failure modes: the footprint is ignored, so at grazing angles or far away, where a pixel
// covers many squares, the result aliases into moire instead of converging to the average of
// the two colours; only pixel supersampling fixes it for now. A box-filtered (analytically
// integrated) checker over the footprint is planned with the mip-map work.
#pragma once

#include <glm/glm.hpp>

#include "textures/texture.h"

namespace mapray {

class CheckerboardTexture : public Texture {
 public:
  CheckerboardTexture(glm::vec3 color_a, glm::vec3 color_b, glm::vec2 uv_scale = glm::vec2(1.0f));

  glm::vec3 eval(const TextureQuery& query) const override;
  size_t memory_bytes() const override { return 0; }

  // Point sample at uv (uv_scale is applied first).
  glm::vec3 lookup(glm::vec2 uv) const;

 private:
  glm::vec3 color_a_;
  glm::vec3 color_b_;
  glm::vec2 uv_scale_;
};

}  // namespace mapray
