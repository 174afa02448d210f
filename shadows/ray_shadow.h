// Exact shadow rays: one occlusion query from the shading point to the light sample (a span of
// points is traced as coherent packets).
//
// The reference for every other shadow technique. Its only tuning is the self-intersection
// offset (ShadingPoint::spawn_offset, from spawn_offset() in ray.h): the origin moves off the
// surface along the geometric normal by an amount that grows with the point's magnitude and
// its distance from the camera, so it has no acne but misses contact shadows and occluders
// thinner than that offset.
#pragma once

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
// falls back to rays, and by the benchmark that replays the renderer's rays).
Ray shadow_ray(const ShadingPoint& point, const LightSample& sample);

}  // namespace mapray
