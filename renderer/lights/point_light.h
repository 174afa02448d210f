// `type = "point"`, keys `position` and `intensity`.
// A point light of intensity I (W/sr), the same in every direction.
#pragma once

#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

struct PointLightDesc final : LightDesc {
  glm::vec3 position{0.0f, 5.0f, 0.0f};
  glm::vec3 intensity{10.0f};  // W/sr

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  bool omnidirectional() const override { return true; }
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

class PointLight final : public Light {
 public:
  PointLight(std::string name, const glm::vec3& position, const glm::vec3& intensity);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;

 private:
  glm::vec3 position_, intensity_;
};

// The direction and distance from p to a light at `position`, and their squared distance for
// the inverse-square law; false when p is at the light.
bool sample_towards(const glm::vec3& position, const glm::vec3& p, LightSample& sample,
                    float& dist2);

}  // namespace mapray
