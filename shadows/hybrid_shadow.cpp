#include "shadows/hybrid_shadow.h"

#include <algorithm>
#include <vector>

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

void HybridShadow::visibility(std::span<const ShadingPoint> points,
                              std::span<const LightSample> samples, std::span<float> visible,
                              ShadowQueryStats& stats) const {
  // Per thread, so that a batch costs no allocation once warm.
  thread_local std::vector<uint8_t> flags;
  thread_local std::vector<uint32_t> unsure;
  thread_local std::vector<ShadingPoint> unsure_points;
  thread_local std::vector<LightSample> unsure_samples;
  thread_local std::vector<float> traced;
  flags.resize(points.size());
  map_.lookups(points, band_, visible, flags);
  unsure.clear();
  for (size_t i = 0; i < points.size(); ++i)
    if (flags[i]) unsure.push_back(static_cast<uint32_t>(i));
  if (unsure.empty()) return;
  unsure_points.resize(unsure.size());
  unsure_samples.resize(unsure.size());
  traced.resize(unsure.size());
  for (size_t k = 0; k < unsure.size(); ++k) {
    unsure_points[k] = points[unsure[k]];
    unsure_samples[k] = samples[unsure[k]];
  }
  rays_.visibility(unsure_points, unsure_samples, traced, stats);
  for (size_t k = 0; k < unsure.size(); ++k) visible[unsure[k]] = traced[k];
}

float HybridShadow::visibility_at(const ShadingPoint& point, const LightSample& sample,
                                  ShadowQueryStats& stats) const {
  const ShadowMap::Lookup lookup = map_.lookup(point, band_);
  return lookup.unsure ? rays_.visibility(point, sample, stats) : lookup.visibility;
}

}  // namespace mapray
