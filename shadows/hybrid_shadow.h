// Hybrid shadows: a shadow map where it is sure, an exact shadow ray where it is not.
//
// The lecture's "ray casting as fallback in case of robustness issues", as production
// renderers use it: the map answers every lookup whose taps all agree and lie clear of their
// thresholds; a lookup that is fractional under PCF (a shadow edge) or has a tap whose stored
// depth is within `band` * max(total bias, texel size) of its threshold (where acne, leaks and
// peter-panning live) traces the exact ray instead. The rays it traces are counted in
// ShadowQueryStats::rays, so the fraction of shading points that traced is rays / queries.
//
// What is left wrong: occluders the map misses altogether (thinner than a texel, between texel
// centres) with no depth near the receiver's, and the map's out-of-frustum rule.
#pragma once

#include "shadows/ray_shadow.h"
#include "shadows/shadow_map.h"
#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class HybridShadow final : public ShadowTechnique {
 public:
  explicit HybridShadow(const ShadowSettings& settings);
  // Its shadow map's.
  static uint64_t estimated_bytes(const ShadowSettings& settings, bool omnidirectional);

  void build(const ShadowBuildContext& context) override;
  // The map's lookups as a span (8 or 16 at a time where it can), then the unsure points'
  // exact rays as one span (packets).
  void visibility(std::span<const ShadingPoint> points, std::span<const LightSample> samples,
                  std::span<float> visible, ShadowQueryStats& stats) const override;
  using ShadowTechnique::visibility;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  TechniqueStats stats() const override { return map_.stats(); }
  bool is_reference() const override { return false; }

 private:
  ShadowMap map_;
  RayShadow rays_;
  float band_;
};

}  // namespace mapray
