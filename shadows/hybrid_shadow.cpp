#include "shadows/hybrid_shadow.h"

#include <algorithm>

namespace mapray {

uint64_t HybridShadow::estimated_bytes(const ShadowSettings& settings, bool omnidirectional) {
  return ShadowMap::estimated_bytes(settings, omnidirectional);
}

HybridShadow::HybridShadow(const ShadowSettings& settings)
    : map_(settings), band_(std::max(0.0f, settings.band)) {}

void HybridShadow::build(const ShadowBuildContext& context) {
  map_.build(context);
  rays_.build(context);
}

float HybridShadow::visibility_at(const ShadingPoint& point, const LightSample& sample,
                                  ShadowQueryStats& stats) const {
  const ShadowMap::Lookup lookup = map_.lookup(point, band_);
  return lookup.unsure ? rays_.visibility(point, sample, stats) : lookup.visibility;
}

}  // namespace mapray
