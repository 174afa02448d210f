// The Embree wrapper's three queries on shapes with known answers.
#include <gtest/gtest.h>

#include <vector>

#include "renderer/core/embree_scene.h"
#include "renderer/shapes/primitives.h"

namespace mapray {
namespace {

Ray ray_from(glm::vec3 origin, glm::vec3 direction, float tmax = kInfinity) {
  Ray ray;
  ray.origin = origin;
  ray.direction = glm::normalize(direction);
  ray.tmax = tmax;
  return ray;
}

TEST(EmbreeScene, ClosestHitAndOcclusion) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  unsigned plane = scene.add_triangles(make_plane({2.0f, 2.0f}, 1));
  unsigned ball = scene.add_sphere({0.0f, 1.0f, 0.0f}, 0.5f);
  scene.commit();
  EXPECT_EQ(plane, 0u);
  EXPECT_EQ(ball, 1u);

  HitRecord hit;
  ASSERT_TRUE(scene.intersect(ray_from({0, 5, 0}, {0, -1, 0}), hit));
  EXPECT_EQ(hit.geom_id, ball);
  EXPECT_NEAR(hit.t, 3.5f, 1e-5f);
  ASSERT_TRUE(scene.intersect(ray_from({0.8f, 5, 0}, {0, -1, 0}), hit));
  EXPECT_EQ(hit.geom_id, plane);
  EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
  EXPECT_FALSE(scene.intersect(ray_from({3, 5, 0}, {0, -1, 0}), hit));

  EXPECT_TRUE(scene.occluded(ray_from({0, 5, 0}, {0, -1, 0})));
  EXPECT_FALSE(scene.occluded(ray_from({0, 5, 0}, {0, -1, 0}, 3.0f)));  // stops short
  // An empty interval holds nothing (a light closer than the shadow-ray offset).
  EXPECT_FALSE(scene.occluded(ray_from({0, 5, 0}, {0, -1, 0}, -1.0f)));
  EXPECT_GT(scene.memory_bytes(), 0u);
  EXPECT_EQ(scene.bounds_lower().y, 0.0f);
  EXPECT_NEAR(scene.bounds_upper().y, 1.5f, 1e-6f);
}

// Camera-only and shadow-only geometry: intersect sees the one, occluded the other, single
// and batched; geometry of neither kind is seen by both.
TEST(EmbreeScene, GeometrySeenByCameraRaysOrShadowRaysOnly) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  TriangleMesh seen = make_plane({2.0f, 2.0f}, 1), caster = seen, both = seen;
  for (glm::vec3& p : caster.positions) p.y = 1.0f;
  for (glm::vec3& p : both.positions) p.y = 2.0f;
  const unsigned a = scene.add_triangles(seen), b = scene.add_triangles(caster);
  scene.add_triangles(both);
  scene.set_visibility(a, EmbreeScene::Visibility::kCameraOnly);
  scene.set_visibility(b, EmbreeScene::Visibility::kShadowOnly);
  scene.commit();
  HitRecord hit;
  ASSERT_TRUE(scene.intersect(ray_from({0, 3, 0}, {0, -1, 0}), hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-6f);  // the plane both see
  ASSERT_TRUE(scene.intersect(ray_from({0, 1.5f, 0}, {0, -1, 0}), hit));
  EXPECT_EQ(hit.geom_id, a);  // through the shadow-only plane
  EXPECT_FALSE(scene.occluded(ray_from({0, -0.5f, 0}, {0, 1, 0}, 0.75f)));  // camera-only
  EXPECT_TRUE(scene.occluded(ray_from({0, 0.5f, 0}, {0, 1, 0}, 0.75f)));    // shadow-only
  const std::vector<Ray> rays(20, ray_from({0, -0.5f, 0}, {0, 1, 0}, 0.75f));
  std::vector<uint8_t> occluded(20, 2);
  scene.occluded_batch(rays, occluded);
  for (uint8_t o : occluded) EXPECT_EQ(o, 0);
  std::vector<HitRecord> hits(20);
  scene.intersect_batch(std::vector<Ray>(20, ray_from({0, 1.5f, 0}, {0, -1, 0})), hits);
  for (const HitRecord& h : hits) EXPECT_EQ(h.geom_id, a);
}

// Batches (16-wide packets, a partial last one, empty intervals) answer as single rays do.
TEST(EmbreeScene, BatchesAnswerAsSingleRays) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  scene.add_triangles(make_plane({2.0f, 2.0f}, 4));
  scene.add_sphere({0.0f, 1.0f, 0.0f}, 0.5f);
  scene.commit();
  std::vector<Ray> rays;
  for (int i = 0; i < 37; ++i) {
    const float x = -1.5f + 3.0f * i / 36.0f;
    rays.push_back(ray_from({x, 5, 0.1f}, {0.02f * (i % 3), -1, 0}, i % 5 == 0 ? 3.0f : kInfinity));
  }
  rays[7].tmax = -1.0f;  // an empty interval
  std::vector<HitRecord> hits(rays.size());
  std::vector<uint8_t> occluded(rays.size());
  scene.intersect_batch(rays, hits);
  scene.occluded_batch(rays, occluded);
  int found = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    HitRecord single;
    const bool hit = scene.intersect(rays[i], single);
    found += hit;
    EXPECT_EQ(hits[i].geom_id, hit ? single.geom_id : RTC_INVALID_GEOMETRY_ID) << i;
    if (hit) {
      EXPECT_NEAR(hits[i].t, single.t, 1e-5f) << i;
    }
    EXPECT_EQ(bool(occluded[i]), scene.occluded(rays[i])) << i;
  }
  EXPECT_GT(found, 10);
  EXPECT_LT(found, 37);
}

TEST(EmbreeScene, AllHitsCountsEachCrossingOnce) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  scene.add_triangles(make_box({2.0f, 2.0f, 2.0f}, 1));  // closed: two crossings per line
  scene.add_sphere({0.0f, 0.0f, 5.0f}, 1.0f);
  scene.commit();
  std::vector<HitRecord> hits;

  // Along a face diagonal of the box's front and back: the shared edge of two triangles.
  scene.all_hits(ray_from({-3, -3, 0}, {1, 1, 0}), hits);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_LT(hits[0].t, hits[1].t);

  // Through the box and the sphere: box in and out, sphere in and out, in order of t.
  scene.all_hits(ray_from({0, 0, -5}, {0, 0, 1}), hits);
  ASSERT_EQ(hits.size(), 4u);
  const float expected[4] = {4.0f, 6.0f, 9.0f, 11.0f};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(hits[i].t, expected[i], 1e-4f) << i;

  // A limited interval keeps only the crossings inside it.
  scene.all_hits(ray_from({0, 0, -5}, {0, 0, 1}, 7.0f), hits);
  EXPECT_EQ(hits.size(), 2u);
}

}  // namespace
}  // namespace mapray
