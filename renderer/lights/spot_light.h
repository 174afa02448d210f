// `type = "spot"`, keys `position`, `look_at`, `intensity`, `inner_angle`, `outer_angle`.
// A spot light: a point light (W/sr) inside a cone around its axis, with pbrt-v4's falloff
// (smoothstep in cos(angle) from the outer half-angle, where it is 0, to the inner, where it
// is full).
#pragma once

#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

struct SpotLightDesc final : LightDesc {
  glm::vec3 position{0.0f, 5.0f, 0.0f};
  glm::vec3 look_at{0.0f};
  glm::vec3 intensity{10.0f};     // W/sr
  float inner_angle_deg = 20.0f;  // full intensity inside (half-angle)
  float outer_angle_deg = 30.0f;  // zero outside (half-angle)

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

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
