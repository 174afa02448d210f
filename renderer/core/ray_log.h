// Rays exactly as the renderer traced them, in the batches it traced them in, so that bench can
// replay them through raw Embree one by one and in the render's own packets.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "renderer/core/ray.h"

namespace mapray {

struct RayLog {
  struct Batch {
    uint64_t first = 0;
    uint32_t count = 0;
    bool occlusion = false;  // rtcOccluded (shadow rays) rather than rtcIntersect
  };
  std::vector<Ray> rays;
  std::vector<Batch> batches;

  void add(std::span<const Ray> batch, bool occlusion) {
    if (batch.empty()) return;
    batches.push_back({rays.size(), static_cast<uint32_t>(batch.size()), occlusion});
    rays.insert(rays.end(), batch.begin(), batch.end());
  }
  void append(const RayLog& other) {
    for (const Batch& b : other.batches) add({other.rays.data() + b.first, b.count}, b.occlusion);
  }
  std::span<const Ray> batch_rays(const Batch& b) const { return {rays.data() + b.first, b.count}; }
};

}  // namespace mapray
