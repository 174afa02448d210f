#include "renderer/lights/spot_light.h"

#include <algorithm>
#include <cmath>

#include "renderer/lights/point_light.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

std::shared_ptr<LightDesc> SpotLightDesc::read(LightReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<SpotLightDesc>();
  desc->position = r.vec3("position", desc->position, coordinate_range());
  desc->look_at = r.vec3("look_at", desc->look_at, coordinate_range());
  desc->intensity = r.scalar_or_vec3("intensity", desc->intensity, Range::at_least(0));
  desc->inner_angle_deg =
      static_cast<float>(r.number("inner_angle", desc->inner_angle_deg, Range::open(0, 90)));
  desc->outer_angle_deg =
      static_cast<float>(r.number("outer_angle", desc->outer_angle_deg, Range::open(0, 90)));
  require_look_direction(r, desc->position, desc->look_at);
  if (desc->inner_angle_deg > desc->outer_angle_deg) {
    r.fail(r.loc_of(r.get("inner_angle") ? "inner_angle" : "outer_angle"),
           "'inner_angle' (" + format_float(desc->inner_angle_deg) +
               ") must be <= 'outer_angle' (" + format_float(desc->outer_angle_deg) + ")");
  }
  return desc;
}

std::unique_ptr<Light> SpotLightDesc::make() const {
  return std::make_unique<SpotLight>(name, position, look_at, intensity, inner_angle_deg,
                                     outer_angle_deg);
}

std::shared_ptr<LightDesc> SpotLightDesc::clone() const {
  return std::make_shared<SpotLightDesc>(*this);
}

namespace {

float smoothstep(float edge0, float edge1, float x) {
  if (edge0 == edge1) return x < edge0 ? 0.0f : 1.0f;
  float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

SpotLight::SpotLight(std::string name, const glm::vec3& position, const glm::vec3& look_at,
                     const glm::vec3& intensity, float inner_angle_deg, float outer_angle_deg)
    : Light(std::move(name), 1),
      position_(position),
      axis_(glm::normalize(look_at - position)),
      intensity_(intensity),
      cos_inner_(std::cos(glm::radians(inner_angle_deg))),
      cos_outer_(std::cos(glm::radians(outer_angle_deg))),
      outer_angle_rad_(glm::radians(outer_angle_deg)) {}

void SpotLight::sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const {
  for (size_t i = 0; i < queries.size(); ++i) {
    LightAnswer& a = answers[i];
    float dist2 = 0.0f;
    a.reached = sample_towards(position_, queries[i].p, a.sample, dist2);
    if (!a.reached) continue;
    const float falloff = smoothstep(cos_outer_, cos_inner_, glm::dot(-a.sample.wi, axis_));
    a.reached = falloff > 0.0f;
    if (a.reached) a.weight = light_weight(intensity_, falloff, dist2);
  }
}

ShadowLight SpotLight::shadow_light() const {
  ShadowLight light;
  light.position = position_;
  light.direction = axis_;
  light.cone_half_angle_rad = outer_angle_rad_;
  return light;
}

}  // namespace mapray
