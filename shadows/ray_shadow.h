// Exact shadow rays: one occlusion query from the shading point to the light sample (a span of
// points is traced as coherent packets).
//
// The reference for every other shadow technique. Its only tuning is the self-intersection
// offset (ShadingPoint::spawn_offset, from spawn_offset() in ray.h): the origin moves off the
// surface along the geometric normal by an amount that grows with the point's magnitude and
// its distance from the camera, so it has no acne but misses contact shadows and occluders
// thinner than that offset.
#pragma once

#include <cmath>

#include "shadows/shadow_technique.h"

namespace mapray {

class RayShadow final : public ShadowTechnique {
 public:
  void build(const ShadowBuildContext& context) override;
  void visibility(std::span<const ShadingPoint> points, std::span<const LightSample> samples,
                  std::span<float> visible, ShadowQueryStats& stats) const override;
  using ShadowTechnique::visibility;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  TechniqueStats stats() const override { return {}; }
  bool is_reference() const override { return true; }

 private:
  const EmbreeScene* scene_ = nullptr;
};

// The shadow ray a shading point traces towards a light sample (shared by every technique that
// falls back to rays). Written in place: a struct built on the stack and then copied stalls the
// copy's wide loads on the narrow stores (store forwarding), which batches felt.
inline void set_shadow_ray(const ShadingPoint& point, const LightSample& sample, Ray& ray) {
  ray.origin = spawn_origin(point.position, point.geometric_normal, sample.wi, point.spawn_offset);
  ray.direction = sample.wi;
  ray.tmin = 0.0f;
  // Stop short of the light sample itself. A light nearer than the offset leaves an empty
  // interval: nothing can lie between, and occluded() reports it unoccluded.
  ray.tmax = std::isinf(sample.distance) ? kInfinity
                                         : sample.distance * (1.0f - 1e-4f) - point.spawn_offset;
}
inline Ray shadow_ray(const ShadingPoint& point, const LightSample& sample) {
  Ray ray;
  set_shadow_ray(point, sample, ray);
  return ray;
}

}  // namespace mapray
