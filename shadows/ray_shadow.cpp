#include "shadows/ray_shadow.h"

#include <cmath>

namespace mapray {

Ray shadow_ray(const ShadingPoint& point, const LightSample& sample) {
  Ray ray;
  ray.origin = spawn_origin(point.position, point.geometric_normal, sample.wi, point.spawn_offset);
  ray.direction = sample.wi;
  ray.tmin = 0.0f;
  // Stop short of the light sample itself. A light nearer than the offset leaves an empty
  // interval: nothing can lie between, and occluded() reports it unoccluded.
  ray.tmax = std::isinf(sample.distance) ? kInfinity
                                         : sample.distance * (1.0f - 1e-4f) - point.spawn_offset;
  return ray;
}

void RayShadow::build(const ShadowBuildContext& context) {
  scene_ = &context.scene;
}

float RayShadow::visibility_at(const ShadingPoint& point, const LightSample& sample,
                               ShadowQueryStats& stats) const {
  ++stats.rays;
  return scene_->occluded(shadow_ray(point, sample)) ? 0.0f : 1.0f;
}

}  // namespace mapray
