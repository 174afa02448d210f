// The wide shadow-map lookups (16 and 8 lanes) answer every point exactly as the scalar
// lookup does: on the spot-bench scene's primary hits (inside the cone, off the map, at the
// block's edges where PCF kernels fall back), for one tap and PCF kernels.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "renderer/integrator/light_queries.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"
#include "shadows/shadow_map.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// spot-bench at 160x120, its spot light's map given `filter` (the rest of the shadow table),
// built, with the frame's primary hits as visibility queries.
struct SpotBench {
  explicit SpotBench(const char* filter) {
    const std::string path = (test::source_dir() / "scenes/shadows/spot-bench.toml").string();
    const std::vector<Override> overrides = {
        {"render.resolution", "[160, 120]"},
        {"lights.spot.shadow", std::string("{ method = \"map\", ") + filter}};
    scene = build_scene(load_scene(path, overrides), 2);
    map = dynamic_cast<ShadowMap*>(&scene->lights[0]->shadow());
    queries = primary_hit_queries(*scene)[0];
  }
  std::unique_ptr<BuiltScene> scene;
  ShadowMap* map = nullptr;
  std::vector<VisibilityQuery> queries;
};

TEST(ShadowMapWide, EveryLaneCountGivesTheScalarAnswersBitForBit) {
  // The last: a kernel wider than the map (the wide path must not read past it).
  for (const char* filter : {"resolution = 512, filter = \"none\" }",
                             "resolution = 512, filter = \"pcf\", pcf_size = 3 }",
                             "resolution = 512, filter = \"pcf\", pcf_size = 5 }",
                             "resolution = 16, filter = \"pcf\", pcf_size = 17 }"}) {
    const SpotBench bench(filter);
    ShadowMap* map = bench.map;
    ASSERT_NE(map, nullptr);
    const std::vector<VisibilityQuery>& queries = bench.queries;
    ASSERT_GT(queries.size(), 1000u);
    std::vector<ShadingPoint> points;
    std::vector<LightSample> samples;
    std::vector<float> scalar;
    ShadowQueryStats stats;
    for (const VisibilityQuery& q : queries) {
      points.push_back(q.point);
      samples.push_back(q.sample);
      scalar.push_back(map->visibility(q.point, q.sample, stats));
    }
    int fractional = 0;
    for (float v : scalar) fractional += v > 0.0f && v < 1.0f;
    if (std::strstr(filter, "pcf")) {
      EXPECT_GT(fractional, 10) << filter;
    }
    for (SimdLanes l : test::simd_lane_choices(true)) {
      map->set_simd_lanes(l);
      // A partial last group of lanes: 11 over a multiple of 16 (3 over one of 8).
      const size_t n = points.size() - points.size() % 16 - 5;
      std::vector<float> wide(n, -1.0f);
      map->visibility({points.data(), n}, {samples.data(), n}, wide, stats);
      int differ = 0;
      for (size_t i = 0; i < n; ++i)
        differ += std::memcmp(&wide[i], &scalar[i], sizeof(float)) != 0;
      EXPECT_EQ(differ, 0) << filter << " lanes " << static_cast<int>(l);
    }
  }
}

// With the hybrid's band the wide lookups also say which points they are unsure of, as the
// scalar lookup does: the band around every tap's threshold, and fractional kernels.
TEST(ShadowMapWide, TheUnsureBandIsTheScalarLookupsForEveryLaneCount) {
  for (const char* filter : {"resolution = 512, filter = \"none\" }",
                             "resolution = 512, filter = \"pcf\", pcf_size = 5 }"}) {
    const SpotBench bench(filter);
    ShadowMap* map = bench.map;
    ASSERT_NE(map, nullptr);
    const std::vector<VisibilityQuery>& queries = bench.queries;
    std::vector<ShadingPoint> points;
    for (const VisibilityQuery& q : queries) points.push_back(q.point);
    const float band = 2.0f;  // the hybrid's default
    std::vector<ShadowMap::Lookup> scalar;
    int unsure = 0;
    for (const ShadingPoint& p : points) {
      scalar.push_back(map->lookup(p, band));
      unsure += scalar.back().unsure;
    }
    EXPECT_GT(unsure, 10) << filter;
    EXPECT_LT(unsure, int(points.size())) << filter;
    for (SimdLanes l : test::simd_lane_choices(true)) {
      map->set_simd_lanes(l);
      const size_t n = points.size() - points.size() % 16 - 5;
      std::vector<float> visible(n, -1.0f);
      std::vector<uint8_t> flags(n, 7);
      map->lookups({points.data(), n}, band, visible, flags);
      int differ = 0;
      for (size_t i = 0; i < n; ++i) {
        differ += std::memcmp(&visible[i], &scalar[i].visibility, sizeof(float)) != 0 ||
                  flags[i] != uint8_t(scalar[i].unsure);
      }
      EXPECT_EQ(differ, 0) << filter << " lanes " << static_cast<int>(l);
    }
  }
}

}  // namespace
}  // namespace mapray
