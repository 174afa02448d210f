#include "shadows/ray_shadow.h"

#include <cmath>
#include <vector>

namespace mapray {

void RayShadow::build(const ShadowBuildContext& context) {
  scene_ = &context.scene;
}

float RayShadow::visibility_at(const ShadingPoint& point, const LightSample& sample,
                               ShadowQueryStats& stats) const {
  ++stats.rays;
  const Ray ray = shadow_ray(point, sample);
  if (stats.log) stats.log->add({&ray, 1}, true);
  return scene_->occluded(ray) ? 0.0f : 1.0f;
}

void RayShadow::visibility(std::span<const ShadingPoint> points,
                           std::span<const LightSample> samples, std::span<float> visible,
                           ShadowQueryStats& stats) const {
  // Per thread, so that a batch costs no allocation once warm.
  thread_local std::vector<Ray> rays;
  thread_local std::vector<uint8_t> occluded;
  rays.resize(points.size());
  occluded.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) set_shadow_ray(points[i], samples[i], rays[i]);
  scene_->occluded_batch(rays, occluded);
  for (size_t i = 0; i < points.size(); ++i) visible[i] = occluded[i] ? 0.0f : 1.0f;
  stats.rays += points.size();
  if (stats.log) stats.log->add(rays, true);
}

}  // namespace mapray
