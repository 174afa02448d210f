// A point light answers a span of queries 8 or 16 at a time where the processor can: every
// lane's answer must be the scalar loop's, bit for bit, including the points it cannot reach
// (at the light) and the ones whose inverse square overflows (almost at it).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "renderer/lights/point_light.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

std::vector<LightQuery> queries_around(const glm::vec3& light, size_t count) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<float> coordinate(-20.0f, 20.0f);
  std::vector<LightQuery> queries(count);
  for (size_t i = 0; i < count; ++i) {
    queries[i].p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    if (i % 7 == 3) queries[i].p = light;                                   // at the light
    if (i % 11 == 5) queries[i].p = light + glm::vec3(1e-20f, 0.0f, 0.0f);  // 1/d^2 overflows
    queries[i].u = {0.5f, 0.5f};
  }
  return queries;
}

bool same_bits(const LightAnswer& a, const LightAnswer& b) {
  if (a.reached != b.reached) return false;
  if (!a.reached) return true;  // the rest is not written
  return std::memcmp(&a.sample, &b.sample, sizeof(a.sample)) == 0 &&
         std::memcmp(&a.weight, &b.weight, sizeof(a.weight)) == 0;
}

TEST(PointLightWide, EveryLaneCountGivesTheScalarAnswersBitForBit) {
  const glm::vec3 position(0.0f, 4.0f, -1.75f);
  PointLight light("key", position, glm::vec3(40.0f, 0.0f, 3.5f));  // a zero channel too
  // 45 queries: whole vectors of 8 and 16 and a scalar tail.
  const std::vector<LightQuery> queries = queries_around(position, 45);
  std::vector<LightAnswer> scalar(queries.size());
  light.set_simd_lanes(SimdLanes::kScalar);
  light.sample(queries, scalar);
  int unreached = 0, overflowed = 0;
  for (const LightAnswer& a : scalar) {
    unreached += !a.reached;
    overflowed += a.reached && a.weight.x == std::numeric_limits<float>::max();
  }
  ASSERT_GT(unreached, 0);
  ASSERT_GT(overflowed, 0);
  for (SimdLanes l : test::simd_lane_choices(false)) {
    light.set_simd_lanes(l);
    std::vector<LightAnswer> wide(queries.size());
    light.sample(queries, wide);
    for (size_t i = 0; i < queries.size(); ++i)
      EXPECT_TRUE(same_bits(scalar[i], wide[i])) << "query " << i << " lanes " << int(l);
  }
}

}  // namespace
}  // namespace mapray
