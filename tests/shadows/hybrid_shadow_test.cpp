// Hybrid shadows: the map's answers where it is sure, exact rays where it is not.
#include "shadows/hybrid_shadow.h"

#include <gtest/gtest.h>

#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/shapes/primitives.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_map.h"
#include "tests/shadows/shadow_test_scene.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

using test::shading_point;
using test::ShadowTestScene;
using test::spot_light;

ShadowSettings settings(const char* method, float constant_bias = 0.0f) {
  ShadowSettings s;
  s.method = value_of(shadow_method_names(), method);
  s.resolution = 1024;
  s.constant_bias = constant_bias;
  return s;
}

struct HybridScene {
  ShadowTestScene s;
  ShadowLight light = spot_light({2.0f, 6.0f, 1.0f}, {0, 0, 0}, 40.0f);
  RayShadow ray;
  HybridScene() {
    s.add_floor(20.0f);
    s.add_mesh("block", make_box({1.0f, 1.0f, 1.0f}, 8),
               glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)), 0.4f,
                           glm::vec3(0, 1, 0)));
    s.add_sphere("ball", {1.5f, 0.6f, -1.0f}, 0.6f);
    s.scene.commit();
    ray.build(s.context(light));
  }
  test::Tally run(const ShadowTechnique& t) {
    return test::tally(t, ray, light, test::floor_points(3.0f, 60000, 11));
  }
};

TEST(HybridShadow, TracesFewRaysAndFixesTheMapsMistakes) {
  HybridScene scene;
  ShadowMap map(settings("map"));
  map.build(scene.s.context(scene.light));
  HybridShadow hybrid(settings("hybrid"));
  hybrid.build(scene.s.context(scene.light));
  const test::Tally m = scene.run(map), h = scene.run(hybrid);
  const double traced = double(h.technique_rays) / h.points;
  test::figure("map mismatch %.5f; hybrid mismatch %.5f tracing %.4f of the points", m.mismatch(),
               h.mismatch(), traced);
  EXPECT_GT(m.ray_shadowed, m.points / 50);
  EXPECT_LE(h.mismatch(), 0.001);  // at most 0.1% of the points wrong (measured: none)
  EXPECT_LE(h.mismatch(), m.mismatch());
  EXPECT_LE(traced, 0.10);  // at most 10% of the points traced (measured: 1.6%)
  EXPECT_GT(traced, 0.0);   // it does fall back, at the edges
}

TEST(HybridShadow, PeterPanningGapIsTraced) {
  HybridScene scene;
  // Far too much constant bias: the map leaks light at every contact.
  ShadowMap map(settings("map", 0.3f));
  map.build(scene.s.context(scene.light));
  HybridShadow hybrid(settings("hybrid", 0.3f));
  hybrid.build(scene.s.context(scene.light));
  const test::Tally m = scene.run(map), h = scene.run(hybrid);
  test::figure("bias 0.3: map false lit %d, hybrid false lit %d (traced %.4f)", m.false_lit,
               h.false_lit, double(h.technique_rays) / h.points);
  EXPECT_GT(m.false_lit, 100);
  EXPECT_LE(h.false_lit, m.false_lit / 20);
}

// A span is answered as the points are one by one: the map's sure answers, and exact rays
// (traced as packets) for the unsure ones, each counted.
TEST(HybridShadow, ASpanAnswersAsThePointsOneByOne) {
  HybridScene scene;
  HybridShadow hybrid(settings("hybrid"));
  hybrid.build(scene.s.context(scene.light));
  const std::vector<ShadingPoint> points = test::floor_points(3.0f, 5000, 12);
  std::vector<LightSample> samples;
  for (const ShadingPoint& p : points)
    samples.push_back(test::light_sample(scene.light, p.position));
  ShadowQueryStats one_stats, span_stats;
  std::vector<float> one, span(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    one.push_back(hybrid.visibility(points[i], samples[i], one_stats));
  hybrid.visibility(points, samples, span, span_stats);
  EXPECT_GT(one_stats.rays, 0u);
  EXPECT_EQ(span_stats.rays, one_stats.rays);
  int different = 0;
  for (size_t i = 0; i < points.size(); ++i) different += one[i] != span[i];
  EXPECT_EQ(different, 0);
}

}  // namespace
}  // namespace mapray
