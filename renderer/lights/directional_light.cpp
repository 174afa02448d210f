#include "renderer/lights/directional_light.h"

namespace mapray {

DirectionalLight::DirectionalLight(std::string name, const glm::vec3& direction,
                                   const glm::vec3& irradiance)
    : Light(std::move(name), 1), travel_(glm::normalize(direction)), irradiance_(irradiance) {}

void DirectionalLight::sample(std::span<const LightQuery> queries,
                              std::span<LightAnswer> answers) const {
  for (size_t i = 0; i < queries.size(); ++i) {
    LightAnswer& a = answers[i];
    a.sample.wi = -travel_;
    a.sample.distance = kInfinity;
    a.sample.position = queries[i].p + a.sample.wi;  // a direction, not a place
    a.weight = irradiance_;
    a.reached = true;
  }
}

ShadowLight DirectionalLight::shadow_light() const {
  ShadowLight light;
  light.directional = true;
  light.direction = travel_;
  return light;
}

}  // namespace mapray
