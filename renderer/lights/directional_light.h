// A directional light: parallel rays travelling along `direction`, irradiance E (W/m^2) on a
// surface facing it, from infinitely far (no falloff).
#pragma once

#include "renderer/lights/light.h"

namespace mapray {

class DirectionalLight final : public Light {
 public:
  DirectionalLight(std::string name, const glm::vec3& direction, const glm::vec3& irradiance);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;

 private:
  glm::vec3 travel_, irradiance_;
};

}  // namespace mapray
