// A rect light answers a span of queries 8 or 16 at a time where the processor can: every
// lane's answer must be sample_one_point's, bit for bit, over every stratum, for points in
// front of it, behind it (no answer) and in its plane (no answer either).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "renderer/lights/rect_light.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

bool same_answer_bits(const LightAnswer& a, const LightAnswer& b) {
  return a.reached == b.reached && std::memcmp(&a.sample, &b.sample, sizeof(a.sample)) == 0 &&
         std::memcmp(&a.weight, &b.weight, sizeof(a.weight)) == 0;
}

TEST(RectLightWide, EveryLaneCountGivesTheScalarAnswersBitForBit) {
  const int strata = 12;  // a 4 x 3 grid
  RectLight light("panel", {0.5f, 3.0f, -0.25f}, {0.0f, 0.0f, 0.0f}, {1.5f, 0.75f},
                  {5.0f, 0.0f, 2.5f}, strata);
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> coordinate(-6.0f, 6.0f), unit(0.0f, 1.0f);
  std::vector<LightQuery> queries;
  for (int point = 0; point < 9; ++point) {
    glm::vec3 p(coordinate(rng), coordinate(rng) - 2.0f, coordinate(rng));
    if (point == 4) p = glm::vec3(0.5f, 3.0f, -0.25f) + glm::vec3(0.0f, 5.0f, 0.0f);  // behind
    for (int k = 0; k < strata; ++k) queries.push_back({p, k, {unit(rng), unit(rng)}});
  }
  queries.resize(queries.size() - 5);  // a scalar tail after whole vectors
  std::vector<LightAnswer> scalar(queries.size());
  light.set_simd_lanes(SimdLanes::kScalar);
  light.sample(queries, scalar);
  int reached = 0;
  for (const LightAnswer& a : scalar) reached += a.reached;
  ASSERT_GT(reached, 0);
  ASSERT_LT(reached, int(queries.size()));
  for (SimdLanes l : test::simd_lane_choices(false)) {
    light.set_simd_lanes(l);
    std::vector<LightAnswer> wide(queries.size());
    light.sample(queries, wide);
    for (size_t i = 0; i < queries.size(); ++i)
      EXPECT_TRUE(same_answer_bits(scalar[i], wide[i])) << "query " << i << " lanes " << int(l);
  }
}

}  // namespace
}  // namespace mapray
