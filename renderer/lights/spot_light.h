// A spot light: a point light (W/sr) inside a cone around its axis, with pbrt-v4's falloff
// (smoothstep in cos(angle) from the outer half-angle, where it is 0, to the inner, where it
// is full).
#pragma once

#include "renderer/lights/light.h"

namespace mapray {

class SpotLight final : public Light {
 public:
  SpotLight(std::string name, const glm::vec3& position, const glm::vec3& look_at,
            const glm::vec3& intensity, float inner_angle_deg, float outer_angle_deg);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;

 private:
  glm::vec3 position_, axis_, intensity_;
  float cos_inner_, cos_outer_, outer_angle_rad_;
};

}  // namespace mapray
