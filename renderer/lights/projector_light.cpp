#include "renderer/lights/projector_light.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "renderer/lights/point_light.h"

namespace mapray {

ProjectorLight::ProjectorLight(std::string name, const glm::vec3& position,
                               const glm::vec3& look_at, const glm::vec3& up, float fov_deg,
                               std::shared_ptr<const ImageTexture> image,
                               const glm::vec3& intensity, bool back_projection)
    : Light(std::move(name), 1),
      position_(position),
      intensity_(intensity),
      image_(std::move(image)),
      back_projection_(back_projection) {
  forward_ = glm::normalize(look_at - position);
  right_ = glm::normalize(glm::cross(forward_, up));
  up_ = glm::cross(right_, forward_);
  tan_y_ = std::tan(glm::radians(fov_deg) * 0.5f);
  tan_x_ = tan_y_ * float(image_->width()) / float(image_->height());
}

bool ProjectorLight::project(const glm::vec3& p, glm::vec2& st, float& q) const {
  const glm::vec3 v = p - position_;
  q = glm::dot(v, forward_);
  if (!(q > 0.0f) && !(back_projection_ && q < 0.0f)) return false;
  const float u = glm::dot(v, right_) / tan_x_, w = glm::dot(v, up_) / tan_y_;
  st = glm::vec2(0.5f + 0.5f * u / q, 0.5f - 0.5f * w / q);
  return st.x >= 0.0f && st.x <= 1.0f && st.y >= 0.0f && st.y <= 1.0f;
}

glm::vec2 ProjectorLight::image_differential(const glm::vec3& p, float q,
                                             const glm::vec3& dp) const {
  // From s = 1/2 + x / (2 q tan_x), t = 1/2 - y / (2 q tan_y), x, y, q linear in p.
  const glm::vec3 v = p - position_;
  const float x = glm::dot(v, right_), y = glm::dot(v, up_);
  const float dx = glm::dot(dp, right_), dy = glm::dot(dp, up_), dq = glm::dot(dp, forward_);
  return glm::vec2((dx * q - x * dq) / (2.0f * q * q * tan_x_),
                   -(dy * q - y * dq) / (2.0f * q * q * tan_y_));
}

glm::vec3 ProjectorLight::colour(const glm::vec3& p, glm::vec2 st, float q,
                                 const LightFootprint* footprint) const {
  TextureQuery query;
  query.uv = st;
  if (footprint) {
    query.duv_dx = image_differential(p, q, footprint->dp.dp_dx);
    query.duv_dy = image_differential(p, q, footprint->dp.dp_dy);
    query.to_footprint_centre = footprint->to_centre;
  }
  return image_->filtered(query);
}

void ProjectorLight::sample(std::span<const LightQuery> queries,
                            std::span<LightAnswer> answers) const {
  answer(queries, {}, answers);
}

void ProjectorLight::sample_with_footprints(std::span<const LightQuery> queries,
                                            std::span<const LightFootprint> footprints,
                                            std::span<LightAnswer> answers) const {
  assert(footprints.size() == queries.size());
  answer(queries, footprints, answers);
}

void ProjectorLight::answer(std::span<const LightQuery> queries,
                            std::span<const LightFootprint> footprints,
                            std::span<LightAnswer> answers) const {
  uint64_t lit = 0, behind = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    LightAnswer& a = answers[i];
    glm::vec2 st;
    float q = 0.0f, dist2 = 0.0f;
    a.reached =
        project(queries[i].p, st, q) && sample_towards(position_, queries[i].p, a.sample, dist2);
    if (!a.reached) continue;
    const LightFootprint* footprint = footprints.empty() ? nullptr : &footprints[i];
    const glm::vec3 power = intensity_ * colour(queries[i].p, st, q, footprint);
    a.reached = power != glm::vec3(0.0f);
    if (!a.reached) continue;
    a.weight = light_weight(power, 1.0f, dist2);
    ++lit;
    behind += q < 0.0f;
  }
  lit_.fetch_add(lit, std::memory_order_relaxed);
  behind_.fetch_add(behind, std::memory_order_relaxed);
}

ShadowLight ProjectorLight::shadow_light() const {
  ShadowLight light;
  light.position = position_;
  light.direction = forward_;
  // The cone around the image's corners (a map of the cone covers the whole frustum).
  light.cone_half_angle_rad = std::atan(std::sqrt(tan_x_ * tan_x_ + tan_y_ * tan_y_));
  return light;
}

}  // namespace mapray
