// What an area-light technique saves at equal error: its visibility queries against stratified
// exact rays of every sample count, all measured against a dense-ray truth over the frame's
// primary hits (light_queries.h). The answer is the fewest rays per point whose visibility
// RMSE is at most the technique's, and how much slower those rays are. bench reports it for
// every light with more than one sample and a technique other than exact rays.
#pragma once

#include <string>
#include <vector>

#include "renderer/pipeline/build.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

struct RayBudgetPoint {
  int samples = 0;  // stratified rays per shading point (stratum centres)
  double rmse = 0.0;
  double seconds = 0.0;
};

struct EqualErrorRays {
  std::string light;
  int truth_samples = 0;
  double technique_rmse = 0.0, technique_s = 0.0;
  std::vector<RayBudgetPoint> rays;  // increasing sample counts
  int rays_needed = 0;               // fewest samples with rmse <= technique_rmse; 0: none
  double speedup = 0.0;              // their time over the technique's; 0 when none
};

// Sample counts tried (squares, so the strata stay square), and the truth's.
inline const std::vector<int>& equal_error_sample_counts() {
  static const std::vector<int> counts = {1, 4, 9, 16, 25, 36, 64, 100, 144, 256};
  return counts;
}
inline constexpr int kTruthSamples = 1024;

// For every such light of scene (built from desc).
std::vector<EqualErrorRays> equal_error_rays(const SceneDesc& desc, const BuiltScene& scene,
                                             int threads, int repeats);

}  // namespace mapray
