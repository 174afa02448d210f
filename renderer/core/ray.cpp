#include "renderer/core/ray.h"

#include <cmath>

namespace mapray {

namespace {

// Below this |D.n| the plane is seen edge-on; keep dt finite (the footprint is then huge but
// bounded, which mip selection clamps to the coarsest level).
constexpr float kMinCosine = 1e-4f;

glm::vec3 transfer_one(const glm::vec3& d, const glm::vec3& dorigin, const glm::vec3& ddirection,
                       float t, const glm::vec3& n) {
  float d_dot_n = glm::dot(d, n);
  if (std::abs(d_dot_n) < kMinCosine) d_dot_n = std::copysign(kMinCosine, d_dot_n);
  glm::vec3 moved = dorigin + t * ddirection;
  float dt = -glm::dot(moved, n) / d_dot_n;
  return moved + dt * d;
}

}  // namespace

HitDifferential transfer_to_hit(const Ray& ray, const RayDifferential& diff, float t,
                                const glm::vec3& n) {
  HitDifferential hit;
  if (!diff.valid) return hit;
  hit.dp_dx = transfer_one(ray.direction, diff.dorigin_dx, diff.ddirection_dx, t, n);
  hit.dp_dy = transfer_one(ray.direction, diff.dorigin_dy, diff.ddirection_dy, t, n);
  return hit;
}

HitDifferential cone_footprint(const Ray& ray, const RayCone& cone, float t, const glm::vec3& n) {
  HitDifferential hit;
  if (!cone.valid) return hit;
  // Past a concave mirror's focus the width goes through zero; its size is what matters.
  const float width = std::abs(cone.width + cone.spread * t);
  const glm::vec3& d = ray.direction;
  const float cosine = std::max(std::abs(glm::dot(d, n)), kMinCosine);
  glm::vec3 major = d - glm::dot(d, n) * n;
  float length = glm::length(major);
  if (length > 1e-6f) {
    major /= length;
  } else {  // head-on: any tangent will do
    major = glm::normalize(std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                                : glm::cross(n, glm::vec3(0, 1, 0)));
  }
  hit.dp_dx = major * (width / cosine);
  hit.dp_dy = glm::cross(n, major) * width;
  return hit;
}

RayCone reflect_cone(const RayCone& cone, float t, float curvature) {
  RayCone out;
  if (!cone.valid) return out;
  out.width = cone.width + cone.spread * t;
  out.spread = cone.spread + 2.0f * curvature * out.width;
  out.valid = true;
  return out;
}

RayDifferential reflect_differential(const Ray& ray, const RayDifferential& diff,
                                     const HitDifferential& hit, const glm::vec3& n,
                                     const glm::vec3& dn_dx, const glm::vec3& dn_dy) {
  RayDifferential out;
  if (!diff.valid) return out;
  const glm::vec3& d = ray.direction;
  float d_dot_n = glm::dot(d, n);
  auto reflect_dir = [&](const glm::vec3& dd, const glm::vec3& dn) {
    float d_dot_n_deriv = glm::dot(dd, n) + glm::dot(d, dn);
    return dd - 2.0f * (d_dot_n * dn + d_dot_n_deriv * n);
  };
  out.dorigin_dx = hit.dp_dx;
  out.dorigin_dy = hit.dp_dy;
  out.ddirection_dx = reflect_dir(diff.ddirection_dx, dn_dx);
  out.ddirection_dy = reflect_dir(diff.ddirection_dy, dn_dy);
  out.valid = true;
  return out;
}

}  // namespace mapray
