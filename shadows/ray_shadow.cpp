#include "shadows/ray_shadow.h"

#include <algorithm>
#include <cmath>

namespace mapray {

Ray shadow_ray(const ShadingPoint& point, const LightSample& sample) {
  // Offset relative to the coordinates' magnitude: float spacing grows with |p|.
  const glm::vec3& p = point.position;
  float magnitude = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  float offset = 1e-4f * magnitude;
  glm::vec3 n = point.geometric_normal;
  if (glm::dot(n, sample.wi) < 0.0f) n = -n;
  Ray ray;
  ray.origin = p + offset * n;
  ray.direction = sample.wi;
  ray.tmin = 0.0f;
  ray.tmax = std::isinf(sample.distance) ? kInfinity : sample.distance * (1.0f - 1e-4f) - offset;
  return ray;
}

void RayShadow::build(const ShadowBuildContext& context) {
  scene_ = &context.scene;
}

float RayShadow::visibility(const ShadingPoint& point, const LightSample& sample) const {
  return scene_->occluded(shadow_ray(point, sample)) ? 0.0f : 1.0f;
}

}  // namespace mapray
