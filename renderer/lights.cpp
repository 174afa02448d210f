#include "renderer/lights.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/sampling.h"

namespace mapray {

namespace {

// pbrt-v4's spot falloff: smoothstep from the outer to the inner cone.
float smoothstep(float edge0, float edge1, float x) {
  if (edge0 == edge1) return x < edge0 ? 0.0f : 1.0f;
  float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

Light::Light(const LightDesc& desc) : name_(desc.name), type_(desc.type) {
  position_ = desc.position;
  switch (type_) {
    case LightType::kPoint:
      power_ = desc.intensity;
      break;
    case LightType::kSpot:
      power_ = desc.intensity;
      axis_ = glm::normalize(desc.look_at - desc.position);
      cos_inner_ = std::cos(glm::radians(desc.inner_angle_deg));
      cos_outer_ = std::cos(glm::radians(desc.outer_angle_deg));
      outer_angle_rad_ = glm::radians(desc.outer_angle_deg);
      break;
    case LightType::kDirectional:
      power_ = desc.irradiance;
      axis_ = glm::normalize(desc.direction);
      break;
    case LightType::kRect: {
      power_ = desc.radiance;
      axis_ = glm::normalize(desc.look_at - desc.position);
      glm::vec3 u = glm::normalize(glm::cross(axis_not_parallel_to(axis_), axis_));
      glm::vec3 v = glm::cross(axis_, u);
      edge_u_ = u * desc.size.x;
      edge_v_ = v * desc.size.y;
      area_ = desc.size.x * desc.size.y;
      sample_count_ = desc.samples;
      strata_ = strata_grid(desc.samples);
      break;
    }
  }
}

ShadowLight Light::shadow_light() const {
  ShadowLight light;
  switch (type_) {
    case LightType::kPoint:
      light.kind = ShadowLight::Kind::kPoint;
      break;
    case LightType::kSpot:
      light.kind = ShadowLight::Kind::kSpot;
      break;
    case LightType::kDirectional:
      light.kind = ShadowLight::Kind::kDirectional;
      break;
    case LightType::kRect:
      light.kind = ShadowLight::Kind::kRect;
      break;
  }
  light.position = position_;
  light.direction = axis_;
  light.outer_angle_rad = outer_angle_rad_;
  light.edge_u = edge_u_;
  light.edge_v = edge_v_;
  return light;
}

bool Light::sample(const glm::vec3& p, int index, glm::vec2 u, LightSample& sample,
                   glm::vec3& weight) const {
  switch (type_) {
    case LightType::kPoint:
    case LightType::kSpot: {
      glm::vec3 to_light = position_ - p;
      float dist2 = glm::dot(to_light, to_light);
      if (!(dist2 > 0.0f)) return false;
      float dist = std::sqrt(dist2);
      sample.position = position_;
      sample.wi = to_light / dist;
      sample.distance = dist;
      float falloff = 1.0f;
      if (type_ == LightType::kSpot) {
        falloff = smoothstep(cos_outer_, cos_inner_, glm::dot(-sample.wi, axis_));
        if (falloff <= 0.0f) return false;
      }
      weight = power_ * (falloff / dist2);
      return true;
    }
    case LightType::kDirectional:
      sample.wi = -axis_;
      sample.distance = kInfinity;
      sample.position = p + sample.wi;  // a direction, not a place
      weight = power_;
      return true;
    case LightType::kRect: {
      glm::vec2 s = stratified_sample(index, strata_, u);
      glm::vec3 point = position_ + (s.x - 0.5f) * edge_u_ + (s.y - 0.5f) * edge_v_;
      glm::vec3 to_light = point - p;
      float dist2 = glm::dot(to_light, to_light);
      if (!(dist2 > 0.0f)) return false;
      float dist = std::sqrt(dist2);
      glm::vec3 wi = to_light / dist;
      float cos_light = glm::dot(-wi, axis_);
      if (cos_light <= 0.0f) return false;  // one-sided emitter
      sample.position = point;
      sample.wi = wi;
      sample.distance = dist;
      // Area sampling: pdf = 1/A per point, converted to solid angle by cos_light / r^2.
      weight = power_ * (cos_light * area_ / (dist2 * static_cast<float>(sample_count_)));
      return true;
    }
  }
  return false;
}

}  // namespace mapray
