#include "renderer/lights/directional_light.h"

#include "renderer/scene/value_checks.h"

namespace mapray {

std::shared_ptr<LightDesc> DirectionalLightDesc::read(LightReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<DirectionalLightDesc>();
  desc->direction = r.vec3("direction", desc->direction, Range::any());
  require_direction(r, "direction", desc->direction);
  desc->irradiance = r.scalar_or_vec3("irradiance", desc->irradiance, Range::at_least(0));
  return desc;
}

std::unique_ptr<Light> DirectionalLightDesc::make() const {
  return std::make_unique<DirectionalLight>(name, direction, irradiance);
}

std::shared_ptr<LightDesc> DirectionalLightDesc::clone() const {
  return std::make_shared<DirectionalLightDesc>(*this);
}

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
