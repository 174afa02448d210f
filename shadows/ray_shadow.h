// Exact shadow rays: one rtcOccluded1 query from the shading point to the light sample.
//
// The reference for every other shadow technique. Its only tuning is the self-intersection
// offset: the origin moves off the surface along the geometric normal by an amount that
// scales with the point's magnitude (float precision), so it has no acne on flat surfaces but
// can miss contact shadows thinner than that offset.
#pragma once

#include "shadows/shadow_technique.h"

namespace mapray {

class RayShadow final : public ShadowTechnique {
 public:
  void build(const ShadowBuildContext& context) override;
  float visibility(const ShadingPoint& point, const LightSample& sample) const override;
  TechniqueStats stats() const override { return {}; }
  bool is_reference() const override { return true; }
  bool traces_rays() const override { return true; }

 private:
  const EmbreeScene* scene_ = nullptr;
};

// The shadow ray a shading point traces towards a light sample (shared by every technique that
// falls back to rays, and by the benchmark that replays the renderer's rays).
Ray shadow_ray(const ShadingPoint& point, const LightSample& sample);

}  // namespace mapray
