// The equal-error search: stratified rays against a dense-ray truth, and the first sample count
// that is at least as accurate as the area light's technique.
#include <gtest/gtest.h>

#include "renderer/analysis/equal_error_rays.h"
#include "renderer/pipeline/scene_loader.h"

namespace mapray {
namespace {

// A box over a floor under a rect light, its shadow a penumbra; `shadow` is the technique.
SceneDesc penumbra_scene(const std::string& shadow) {
  return load_scene_from_string(R"(
format = 1
[render]
resolution = [48, 36]
[camera]
position = [0, 3.5, 5]
look_at = [0, 0.5, 0]
[materials.m]
type = "diffuse"
[lights.panel]
type = "rect"
position = [0.5, 5, 0.3]
look_at = [0.5, 0, 0.3]
size = [1.5, 1.5]
radiance = 20
samples = 16
shadow = )" + shadow + R"(
[objects.floor]
type = "plane"
material = "m"
size = [12, 12]
[objects.block]
type = "box"
material = "m"
transform = { translate = [0, 1.5, 0] }
)",
                                "penumbra.toml");
}

TEST(EqualErrorRays, MoreRaysComeCloserToTheTruthAndTheFirstGoodEnoughCountIsReported) {
  const SceneDesc desc =
      penumbra_scene("{ method = \"map\", resolution = 512, filter = \"pcss\" }");
  const auto scene = build_scene(desc, 2);
  const std::vector<EqualErrorRays> results = equal_error_rays(desc, *scene, 2, 1);
  ASSERT_EQ(results.size(), 1u);
  const EqualErrorRays& e = results[0];
  EXPECT_EQ(e.light, "panel");
  ASSERT_EQ(e.rays.size(), equal_error_sample_counts().size());
  // Stratified estimates converge: 256 rays are far closer to the 1024-ray truth than 4.
  EXPECT_GT(e.rays[1].rmse, 0.0);
  EXPECT_LT(e.rays.back().rmse, 0.5 * e.rays[1].rmse);
  EXPECT_GT(e.technique_rmse, 0.0);
  bool found = false;
  for (const RayBudgetPoint& p : e.rays) {
    if (p.rmse <= e.technique_rmse) {
      EXPECT_EQ(e.rays_needed, p.samples);
      EXPECT_GT(e.speedup, 0.0);
      found = true;
      break;
    }
  }
  if (!found) {
    EXPECT_EQ(e.rays_needed, 0);
  }
}

TEST(EqualErrorRays, ExactRaysAndPointLightsAreNotSearched) {
  const SceneDesc desc = penumbra_scene("{ method = \"ray\" }");
  const auto scene = build_scene(desc, 2);
  EXPECT_TRUE(equal_error_rays(desc, *scene, 2, 1).empty());
}

}  // namespace
}  // namespace mapray
