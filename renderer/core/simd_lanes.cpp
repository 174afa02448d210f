#include "renderer/core/simd_lanes.h"

#include <cstdlib>

namespace mapray {

namespace {

SimdLanes best_simd_lanes() {
  // Eight lanes unless asked: on spot-bench the 16-lane shadow-map path ran at 0.6-0.8x the
  // 8-lane one (its lanes are filled and its texels fetched one element at a time, which a wider
  // vector only makes longer). MAPRAY_SIMD_LANES=1, 8 or 16 chooses, to measure one path
  // against another.
  const char* choice = std::getenv("MAPRAY_SIMD_LANES");
  const int most = choice ? std::atoi(choice) : 8;
  if (most >= 16 && __builtin_cpu_supports("avx512f")) return SimdLanes::k16;
  if (most >= 8 && __builtin_cpu_supports("avx2")) return SimdLanes::k8;
  return SimdLanes::kScalar;
}

}  // namespace

SimdLanes process_simd_lanes() {
  static const SimdLanes lanes = best_simd_lanes();
  return lanes;
}

}  // namespace mapray
