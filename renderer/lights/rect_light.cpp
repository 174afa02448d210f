#include "renderer/lights/rect_light.h"

#include <cmath>

#include "renderer/core/sampling.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

std::shared_ptr<LightDesc> RectLightDesc::read(LightReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<RectLightDesc>();
  desc->position = r.vec3("position", desc->position, coordinate_range());
  desc->look_at = r.vec3("look_at", desc->look_at, coordinate_range());
  desc->size = r.vec2("size", desc->size, length_range());
  desc->radiance = r.scalar_or_vec3("radiance", desc->radiance, Range::at_least(0));
  desc->samples = static_cast<int>(r.integer("samples", desc->samples, 1, kMaxLightSamples));
  require_look_direction(r, desc->position, desc->look_at);
  return desc;
}

std::unique_ptr<Light> RectLightDesc::make() const {
  return std::make_unique<RectLight>(name, position, look_at, size, radiance, samples);
}

std::unique_ptr<Light> RectLightDesc::make_with_samples(int strata) const {
  return std::make_unique<RectLight>(name, position, look_at, size, radiance, strata);
}

std::shared_ptr<LightDesc> RectLightDesc::clone() const {
  return std::make_shared<RectLightDesc>(*this);
}

RectLight::RectLight(std::string name, const glm::vec3& position, const glm::vec3& look_at,
                     glm::vec2 size, const glm::vec3& radiance, int samples)
    : Light(std::move(name), samples),
      position_(position),
      axis_(glm::normalize(look_at - position)),
      radiance_(radiance),
      area_(size.x * size.y),
      strata_(strata_grid(samples)) {
  glm::vec3 u = glm::normalize(glm::cross(axis_not_parallel_to(axis_), axis_));
  glm::vec3 v = glm::cross(axis_, u);
  edge_u_ = u * size.x;
  edge_v_ = v * size.y;
}

LightAnswer RectLight::sample_one_point(const LightQuery& query) const {
  LightAnswer a;
  glm::vec2 s = stratified_sample(query.index, strata_, query.u);
  glm::vec3 point = position_ + (s.x - 0.5f) * edge_u_ + (s.y - 0.5f) * edge_v_;
  glm::vec3 to_light = point - query.p;
  float dist2 = glm::dot(to_light, to_light);
  if (!(dist2 > 0.0f)) return a;
  float dist = std::sqrt(dist2);
  glm::vec3 wi = to_light / dist;
  float cos_light = glm::dot(-wi, axis_);
  if (cos_light <= 0.0f) return a;  // one-sided emitter
  a.sample.position = point;
  a.sample.wi = wi;
  a.sample.distance = dist;
  // Area sampling: pdf = 1/A per point, converted to solid angle by cos_light / r^2.
  a.weight = light_weight(radiance_, cos_light * area_, dist2 * static_cast<float>(sample_count()));
  a.reached = true;
  return a;
}

void RectLight::sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const {
  in_lane_groups(
      simd_lanes_, queries.size(),
      [&](size_t i) { wide_samples_8(queries.data() + i, answers.data() + i); },
      [&](size_t i) { wide_samples_16(queries.data() + i, answers.data() + i); },
      [&](size_t i) { answers[i] = sample_one_point(queries[i]); });
}

ShadowLight RectLight::shadow_light() const {
  ShadowLight light;
  light.position = position_;
  light.direction = axis_;
  light.edge_u = edge_u_;
  light.edge_v = edge_v_;
  return light;
}

bool RectLight::emission(const Ray& ray, float tmax, float& t, glm::vec3& radiance) const {
  const float along = glm::dot(ray.direction, axis_);
  if (!(along < 0.0f)) return false;  // parallel, or seen from behind: one-sided
  const float hit_t = glm::dot(position_ - ray.origin, axis_) / along;
  if (!(hit_t > ray.tmin && hit_t < tmax && hit_t < ray.tmax)) return false;
  const glm::vec3 offset = ray.origin + hit_t * ray.direction - position_;
  const float s = glm::dot(offset, edge_u_) / glm::dot(edge_u_, edge_u_);
  const float r = glm::dot(offset, edge_v_) / glm::dot(edge_v_, edge_v_);
  if (!(std::abs(s) <= 0.5f && std::abs(r) <= 0.5f)) return false;
  t = hit_t;
  radiance = radiance_;
  return true;
}

}  // namespace mapray
