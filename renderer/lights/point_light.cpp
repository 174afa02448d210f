#include "renderer/lights/point_light.h"

#include <cmath>

#include "renderer/scene/value_checks.h"

namespace mapray {

std::shared_ptr<LightDesc> PointLightDesc::read(LightReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<PointLightDesc>();
  desc->position = r.vec3("position", desc->position, coordinate_range());
  desc->intensity = r.scalar_or_vec3("intensity", desc->intensity, Range::at_least(0));
  return desc;
}

std::unique_ptr<Light> PointLightDesc::make() const {
  return std::make_unique<PointLight>(name, position, intensity);
}

std::shared_ptr<LightDesc> PointLightDesc::clone() const {
  return std::make_shared<PointLightDesc>(*this);
}

PointLight::PointLight(std::string name, const glm::vec3& position, const glm::vec3& intensity)
    : Light(std::move(name), 1), position_(position), intensity_(intensity) {}

bool sample_towards(const glm::vec3& position, const glm::vec3& p, LightSample& sample,
                    float& dist2) {
  glm::vec3 to_light = position - p;
  dist2 = glm::dot(to_light, to_light);
  if (!(dist2 > 0.0f)) return false;
  float dist = std::sqrt(dist2);
  sample.position = position;
  sample.wi = to_light / dist;
  sample.distance = dist;
  return true;
}

void PointLight::sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const {
  in_lane_groups(
      simd_lanes_, queries.size(),
      [&](size_t i) { wide_samples_8(queries.data() + i, answers.data() + i); },
      [&](size_t i) { wide_samples_16(queries.data() + i, answers.data() + i); },
      [&](size_t i) {
        LightAnswer& a = answers[i];
        float dist2 = 0.0f;
        a.reached = sample_towards(position_, queries[i].p, a.sample, dist2);
        if (a.reached) a.weight = light_weight(intensity_, 1.0f, dist2);
      });
}

ShadowLight PointLight::shadow_light() const {
  ShadowLight light;
  light.position = position_;
  return light;
}

}  // namespace mapray
