// Shadow volumes against exact shadow rays on camera-visible points (camera rays from an eye
// through a pixel grid, shading points as the integrator makes them), with the tolerances
// stated at each assertion.
#include "shadows/shadow_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/shapes/primitives.h"
#include "shadows/ray_shadow.h"
#include "tests/shadows/shadow_test_scene.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

using test::camera_points;
using test::directional_light;
using test::light_sample;
using test::point_light;
using TestScene = test::ShadowTestScene;

ShadowSettings volume_settings(const std::string& counting,
                               std::vector<std::string> occluders = {}) {
  ShadowSettings settings;
  settings.method = shadow_method("volume");
  settings.counting = value_of(volume_counting_names(), counting);
  settings.occluders = std::move(occluders);
  return settings;
}

// A sphere whose shadow edge explains mismatches within its tessellation tolerance.
struct SphereEdge {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};

struct Agreement {
  SphereEdge edge;
  int points = 0;
  int ray_shadowed = 0;
  int mismatched = 0;
  int at_sphere_edge = 0;  // mismatches within 2 tolerances of the sphere's shadow edge
  double agreement() const { return 1.0 - double(mismatched) / points; }
  double shadowed() const { return double(ray_shadowed) / points; }
};

Agreement agree(const ShadowTechnique& volume, const ShadowTechnique& ray, const ShadowLight& light,
                const std::vector<ShadingPoint>& points, SphereEdge edge = {}) {
  Agreement a;
  a.edge = edge;
  ShadowQueryStats volume_stats, ray_stats;
  for (const ShadingPoint& point : points) {
    const LightSample sample = light_sample(light, point.position);
    const float v = volume.visibility(point, sample, volume_stats);
    const float r = ray.visibility(point, sample, ray_stats);
    EXPECT_TRUE(v == 0.0f || v == 1.0f) << v;
    ++a.points;
    if (r < 0.5f) ++a.ray_shadowed;
    if (v == r) continue;
    ++a.mismatched;
    if (!(edge.radius > 0.0f)) continue;
    // Distance from the sphere's centre to the shadow ray (from the origin rays use).
    const glm::vec3 origin =
        spawn_origin(point.position, point.geometric_normal, sample.wi, point.spawn_offset);
    const glm::vec3 to_centre = edge.center - origin;
    const float along = glm::dot(to_centre, sample.wi);
    const float line = glm::length(to_centre - along * sample.wi);
    const float slack = 2.0f * shadow_unit_sphere().tolerance * edge.radius;
    if (along > 0.0f && std::abs(line - edge.radius) <= slack) ++a.at_sphere_edge;
  }
  EXPECT_EQ(volume_stats.rays, 0u);  // counts against the volume scene are not shadow rays
  return a;
}

bool has_warning(const TechniqueStats& stats, const std::string& needle) {
  for (const std::string& w : stats.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

const glm::vec3 kBallCenter(1.3f, 1.2f, -0.5f);
constexpr float kBallRadius = 0.8f;

// A box (split vertices at its creases) and a sphere over an open floor plane.
struct BoxSphereFloor {
  TestScene s;
  BoxSphereFloor() {
    s.add_mesh("floor", make_plane({20.0f, 20.0f}, 1));
    glm::mat4 box = glm::translate(glm::mat4(1.0f), glm::vec3(-1.2f, 0.8f, 0.3f));
    box = glm::rotate(box, glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    s.add_mesh("box", make_box({1.2f, 1.0f, 0.8f}, 2), box);
    s.add_sphere("ball", kBallCenter, kBallRadius);
    s.scene.commit();
  }
  std::vector<ShadingPoint> points() const {
    return camera_points(s, {0.5f, 5.0f, -6.5f}, {0.0f, 0.3f, 0.0f}, 50.0f, 400);
  }
};

TEST(ShadowVolumeTest, UnitSphereIsWithinItsTolerance) {
  const TriangleMesh& sphere = shadow_unit_sphere().mesh;
  const float tolerance = shadow_unit_sphere().tolerance;
  test::figure("sphere: %zu triangles, silhouette within %.2e of the radius",
               sphere.triangles.size(), tolerance);
  EXPECT_EQ(sphere.triangles.size(), 20u << (2 * kShadowSphereLevel));
  EXPECT_LT(tolerance, 2e-4f);  // the header's figure
  EXPECT_GT(tolerance, 0.0f);
  for (const glm::vec3& p : sphere.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1.01f * tolerance);
  for (const glm::uvec3& t : sphere.triangles) {  // facets: outward, no deeper than tolerance
    const glm::vec3 a = sphere.positions[t.x], b = sphere.positions[t.y], c = sphere.positions[t.z];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    ASSERT_GT(glm::dot(n, a), 1.0f - 1.01f * tolerance);
  }
}

// Test 1: closed occluders agree with rays on every camera-visible point, both countings, a
// point and a directional light. The floor is an open plane: it warns, but its volume (the
// space below it) is closed and right, since only light-facing triangles build volumes.
TEST(ShadowVolumeTest, ClosedMeshesAgreeWithRays) {
  BoxSphereFloor scene;
  const std::vector<ShadingPoint> points = scene.points();
  ASSERT_GT(points.size(), 100000u);
  const ShadowLight lights[] = {point_light({2.0f, 6.0f, 3.0f}),
                                directional_light({0.4f, -1.0f, -0.3f})};
  const char* light_names[] = {"point", "directional"};
  for (int l = 0; l < 2; ++l) {
    RayShadow ray;
    ray.build(scene.s.context(lights[l]));
    for (const char* counting : {"zpass", "zfail"}) {
      ShadowVolume volume(volume_settings(counting));
      volume.build(scene.s.context(lights[l]));
      const Agreement a = agree(volume, ray, lights[l], points, {kBallCenter, kBallRadius});
      const TechniqueStats stats = volume.stats();
      test::figure(
           "%s light, %s: %d points, shadowed %.3f, mismatched %d (%d at the sphere's shadow "
           "edge), agreement %.6f; %llu volume triangles, %.2f MB",
           light_names[l], counting, a.points, a.shadowed(), a.mismatched, a.at_sphere_edge,
           a.agreement(), static_cast<unsigned long long>(stats.extra_primitives),
           stats.memory_bytes / 1048576.0);
      EXPECT_GT(a.shadowed(), 0.05);     // the points see real shadows
      EXPECT_GE(a.agreement(), 0.9999);  // the spec's 99.99%
      // Elsewhere (an edge-on tie, Embree's non-watertight edges): at most 1 in 50000.
      EXPECT_LE(a.mismatched - a.at_sphere_edge, a.points / 50000);
      ASSERT_EQ(stats.warnings.size(), 1u);  // the floor only: box and sphere are closed
      EXPECT_TRUE(has_warning(stats, "mesh 'floor' is open (4 boundary edges)"))
          << stats.warnings[0];
      EXPECT_GT(stats.memory_bytes, stats.extra_primitives * 3 * sizeof(float));
      EXPECT_FALSE(volume.is_reference());
    }
  }
}

// The span form (its occlusion pre-tests traced as packets) answers every point as the point
// form does, both countings, with exact-surface points and points that are not finite among
// them; spans of every length, so packets end part-full.
TEST(ShadowVolumeTest, SpansAnswerAsPointsDo) {
  BoxSphereFloor scene;
  std::vector<ShadingPoint> points = scene.points();
  points[7].position = glm::vec3(std::nanf(""));
  points[11].view_origin = points[11].position;  // the eye is the point: no z-pass ray
  const ShadowLight light = point_light({2.0f, 6.0f, 3.0f});
  for (const char* counting : {"zpass", "zfail"}) {
    ShadowVolume volume(volume_settings(counting));
    volume.build(scene.s.context(light));
    std::vector<LightSample> samples;
    for (const ShadingPoint& point : points) samples.push_back(light_sample(light, point.position));
    std::vector<float> one_by_one(points.size());
    ShadowQueryStats stats;
    for (size_t i = 0; i < points.size(); ++i)
      one_by_one[i] = volume.visibility(points[i], samples[i], stats);
    size_t shadowed = 0;
    for (const float v : one_by_one) shadowed += v == 0.0f;
    EXPECT_GT(shadowed, points.size() / 20) << counting;  // the spans meet real shadows
    for (const size_t span : {size_t(1), size_t(7), size_t(64), size_t(1000), points.size()}) {
      std::vector<float> spans(points.size(), -1.0f);
      for (size_t first = 0; first < points.size(); first += span) {
        const size_t n = std::min(span, points.size() - first);
        volume.visibility(std::span(points).subspan(first, n),
                          std::span(samples).subspan(first, n),
                          std::span(spans).subspan(first, n), stats);
      }
      EXPECT_EQ(spans, one_by_one) << counting << ", spans of " << span;
    }
    EXPECT_EQ(stats.rays, 0u);
  }
}

// Crossings have the right sign: +1 inside one volume seen from outside it (z-pass), and
// the same W from z-fail.
TEST(ShadowVolumeTest, CountsAreWindingNumbers) {
  TestScene s;
  s.add_mesh("cube", make_box(glm::vec3(1.0f), 1));
  s.scene.commit();
  const ShadowLight light = directional_light({0.0f, -1.0f, 0.0f});
  ShadowVolume zpass(volume_settings("zpass")), zfail(volume_settings("zfail"));
  zpass.build(s.context(light));
  zfail.build(s.context(light));
  ShadingPoint point;
  point.geometric_normal = {0.0f, 1.0f, 0.0f};
  point.spawn_offset = 1e-4f;
  point.view_origin = {4.0f, -1.0f, 0.5f};
  point.position = {0.1f, -1.0f, 0.2f};  // below the cube (inside the far plane): shadowed
  EXPECT_EQ(zpass.crossing_count(point), 1);
  EXPECT_EQ(zfail.crossing_count(point), 1);
  point.position = {0.0f, 0.5f, 0.0f};  // on its lit top, seen from above
  point.view_origin = {0.3f, 3.0f, 0.2f};
  EXPECT_EQ(zpass.crossing_count(point), 0);
  EXPECT_EQ(zfail.crossing_count(point), 0);
  point.position = {2.0f, -1.0f, 0.0f};  // beside the shadow
  EXPECT_EQ(zpass.crossing_count(point), 0);
  EXPECT_EQ(zfail.crossing_count(point), 0);
}

// Test 2: open and non-manifold meshes warn with their bad-edge counts (counted by hand), and
// a box without its lid, lit from above through the hole, casts no volume: the floor below it
// is lit by the volume but shadowed by rays.
TEST(ShadowVolumeTest, OpenMeshWarnsAndMismatches) {
  TestScene s;
  s.add_mesh("floor", make_plane({20.0f, 20.0f}, 4));  // outline: 4 sides x 4 = 16 edges
  // make_box emits +y first: 2 n^2 triangles. Without them the rim is 4 sides x n = 8 edges.
  const int n = 2;
  TriangleMesh open_box = make_box(glm::vec3(1.0f), n);
  open_box.triangles.erase(open_box.triangles.begin(), open_box.triangles.begin() + 2 * n * n);
  s.add_mesh("open box", open_box, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.5f, 0.0f)));
  // A closed box with a fin on its top -z edge (vertices 0 and 1 of the +y face): that edge has
  // three triangles, the fin's two other edges one each.
  TriangleMesh fin_box = make_box(glm::vec3(1.0f), 1);
  fin_box.positions.push_back({0.0f, 1.0f, -1.0f});
  fin_box.triangles.push_back({0u, 1u, static_cast<unsigned>(fin_box.positions.size() - 1)});
  s.add_mesh("fin box", fin_box, glm::translate(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, -4.0f)));
  s.scene.commit();
  // Nearly above the box: its walls face away, so none of its triangles is light-facing.
  const ShadowLight light = point_light({0.05f, 6.0f, 0.02f});
  ShadowVolume volume(volume_settings("zfail"));
  volume.build(s.context(light));
  const TechniqueStats stats = volume.stats();
  for (const std::string& w : stats.warnings) test::figure("warning: %s", w.c_str());
  ASSERT_EQ(stats.warnings.size(), 3u);
  EXPECT_TRUE(has_warning(stats,
                          "mesh 'floor' is open (16 boundary edges) or not 2-manifold (0 "
                          "edges shared by more than two triangles)"));
  EXPECT_TRUE(has_warning(stats,
                          "mesh 'open box' is open (8 boundary edges) or not 2-manifold "
                          "(0 edges shared by more than two triangles)"));
  EXPECT_TRUE(has_warning(stats,
                          "mesh 'fin box' is open (2 boundary edges) or not 2-manifold "
                          "(1 edges shared by more than two triangles)"));

  RayShadow ray;
  ray.build(s.context(light));
  const auto points = camera_points(s, {3.0f, 4.0f, 5.0f}, {0.0f, 0.5f, 0.0f}, 40.0f, 300);
  const Agreement a = agree(volume, ray, light, points);
  test::figure("open box lit through its hole: %d points, shadowed %.3f, mismatched %d (%.4f)",
               a.points, a.shadowed(), a.mismatched, 1.0 - a.agreement());
  EXPECT_GT(a.mismatched, 200);  // the floor under the box: several hundred pixels
}

// Test 3: the eye under a floating slab, in its shadow. Z-pass counts W(q) - W(eye): off by one
// everywhere, so it inverts; z-fail starts at the point and is right.
TEST(ShadowVolumeTest, EyeInsideVolumeBreaksZpassNotZfail) {
  TestScene s;
  s.add_mesh("floor", make_plane({20.0f, 20.0f}, 1));
  s.add_mesh("slab", make_box({2.0f, 0.4f, 2.0f}, 1),
             glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.5f, 0.0f)));
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 8.0f, 0.0f});
  const glm::vec3 eye(0.2f, 0.6f, 0.3f);
  RayShadow ray;
  ray.build(s.context(light));
  ShadingPoint at_eye;
  at_eye.position = eye;
  ShadowQueryStats ray_stats;
  ASSERT_EQ(ray.visibility(at_eye, light_sample(light, eye), ray_stats), 0.0f);  // in shadow

  const auto points = camera_points(s, eye, {3.0f, 0.0f, 1.0f}, 90.0f, 300);
  double zpass_mismatch = 0.0;
  for (const char* counting : {"zpass", "zfail"}) {
    ShadowVolume volume(volume_settings(counting));
    volume.build(s.context(light));
    const Agreement a = agree(volume, ray, light, points);
    test::figure("eye in shadow, %s: %d points, shadowed %.3f, mismatched %d (%.4f)", counting,
                 a.points, a.shadowed(), a.mismatched, 1.0 - a.agreement());
    EXPECT_GT(a.shadowed(), 0.05);
    EXPECT_LT(a.shadowed(), 0.95);
    if (std::string(counting) == "zpass") {
      zpass_mismatch = 1.0 - a.agreement();
      EXPECT_GT(zpass_mismatch, 0.9);  // inverted, bar points in two volumes
    } else {
      EXPECT_GE(a.agreement(), 0.9999);
    }
  }
  // The counts themselves: a lit floor point is -1 under z-pass, 0 under z-fail.
  ShadowVolume zpass(volume_settings("zpass")), zfail(volume_settings("zfail"));
  zpass.build(s.context(light));
  zfail.build(s.context(light));
  ShadingPoint lit;
  lit.position = {5.0f, 0.0f, 1.0f};
  lit.geometric_normal = {0.0f, 1.0f, 0.0f};
  lit.spawn_offset = spawn_offset(lit.position, 5.0f);
  lit.view_origin = eye;
  EXPECT_EQ(zpass.crossing_count(lit), -1);
  EXPECT_EQ(zfail.crossing_count(lit), 0);
}

// Test 4: volume triangles counted by hand: front cap = light-facing triangles, far cap the
// same number, two per silhouette edge.
TEST(ShadowVolumeTest, ExtraPrimitivesMatchHandCount) {
  struct Case {
    int subdivisions;
    ShadowLight light;
    uint64_t expected;
    const char* why;
  };
  const Case cases[] = {
      // Straight down: top lit (2 n^2), sides edge-on (not lit), 4 n rim edges.
      {1, directional_light({0, -1, 0}), 2 + 2 + 4 * 2, "top 2 + far 2 + 4 quads"},
      {2, directional_light({0, -1, 0}), 8 + 8 + 8 * 2, "top 8 + far 8 + 8 quads"},
      // Along -(1,1,1): three faces lit (6), silhouette hexagon (6 edges).
      {1, directional_light({-1, -1, -1}), 6 + 6 + 6 * 2, "3 faces 6 + far 6 + 6 quads"},
      // A point light above: the sides face away from it.
      {3, point_light({0.0f, 10.0f, 0.0f}), 18 + 18 + 12 * 2, "top 18 + far 18 + 12 quads"},
  };
  for (const Case& c : cases) {
    TestScene s;
    s.add_mesh("cube", make_box(glm::vec3(1.0f), c.subdivisions));
    s.scene.commit();
    ShadowVolume volume(volume_settings("zfail"));
    volume.build(s.context(c.light));
    const TechniqueStats stats = volume.stats();
    test::figure("cube n=%d: %llu volume triangles (%s)", c.subdivisions,
                 static_cast<unsigned long long>(stats.extra_primitives), c.why);
    EXPECT_EQ(stats.extra_primitives, c.expected) << c.why;
    EXPECT_TRUE(stats.warnings.empty());  // 24 split vertices weld into a closed cube
    EXPECT_GT(stats.memory_bytes, 0u);
  }
}

// Welding survives transforms that round shared corners differently per face.
TEST(ShadowVolumeTest, TransformedSubdividedBoxIsClosed) {
  TestScene s;
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(103.7f, -20.1f, 55.3f));
  m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f)));
  m = glm::scale(m, glm::vec3(3.1f, 0.7f, 1.9f));
  s.add_mesh("box", make_box(glm::vec3(1.3f), 5), m);
  s.scene.commit();
  ShadowVolume volume(volume_settings("zpass"));
  volume.build(s.context(point_light({90.0f, 10.0f, 40.0f})));
  for (const std::string& w : volume.stats().warnings) test::figure("warning: %s", w.c_str());
  EXPECT_TRUE(volume.stats().warnings.empty());
}

// A point light just above a big floor: its far triangles span nearly 180 degrees, D hits
// its cap and the volume says so.
TEST(ShadowVolumeTest, FarDistanceCapWarns) {
  TestScene s;
  s.add_mesh("floor", make_plane({20.0f, 20.0f}, 1));
  s.scene.commit();
  ShadowVolume low(volume_settings("zfail")), high(volume_settings("zfail"));
  low.build(s.context(point_light({0.0f, 1e-4f, 0.0f})));
  high.build(s.context(point_light({0.0f, 3.0f, 0.0f})));
  EXPECT_TRUE(has_warning(low.stats(), "mesh 'floor' has triangles spanning nearly 180 degrees"));
  EXPECT_FALSE(has_warning(high.stats(), "spanning"));
}

// settings.occluders restricts the casters: without the sphere its shadow is missing.
TEST(ShadowVolumeTest, OccludersSettingSelectsCasters) {
  BoxSphereFloor scene;
  const ShadowLight light = point_light({2.0f, 6.0f, 3.0f});
  RayShadow ray;
  ray.build(scene.s.context(light));
  ShadowVolume volume(volume_settings("zfail", {"box"}));
  volume.build(scene.s.context(light));
  EXPECT_TRUE(volume.stats().warnings.empty());  // the floor is not an occluder now
  const Agreement a = agree(volume, ray, light, scene.points());
  test::figure("box only: mismatched %d of %d (the sphere's shadow)", a.mismatched, a.points);
  EXPECT_GT(a.mismatched, 1000);
  ShadowVolume unknown(volume_settings("zfail", {"no such object"}));
  EXPECT_THROW(unknown.build(scene.s.context(light)), ShadowSetupError);
}

// Test 5: visibility is 0 or 1 and never NaN, also for degenerate points.
TEST(ShadowVolumeTest, VisibilityIsBinaryAndNeverNan) {
  BoxSphereFloor scene;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::vector<ShadingPoint> points;
  for (int k = 0; k < 5000; ++k) {
    ShadingPoint p;
    p.position = {u(rng), 0.5f * u(rng) + 1.0f, u(rng)};
    p.geometric_normal = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-3f);
    p.spawn_offset = spawn_offset(p.position, 5.0f);
    p.view_origin = {u(rng), 3.0f + u(rng), u(rng)};
    p.geometry_id = static_cast<unsigned>(k % 4);  // including one that is no geometry
    points.push_back(p);
  }
  const float nan = std::nanf("");
  const glm::vec3 light_position(2.0f, 6.0f, 3.0f);
  ShadingPoint odd;
  odd.position = {1.0f, 1.0f, 1.0f};
  odd.view_origin = odd.position;  // eye at the point
  points.push_back(odd);
  odd.geometric_normal = {0.0f, 1.0f, 0.0f};
  points.push_back(odd);
  odd.position = light_position;  // at the light
  odd.view_origin = {0.0f, 5.0f, 5.0f};
  points.push_back(odd);
  odd.position = {1e30f, 0.0f, 0.0f};
  points.push_back(odd);
  odd.position = {nan, 0.0f, 0.0f};
  points.push_back(odd);
  odd.position = {0.0f, 0.0f, 0.0f};
  odd.view_origin = {nan, 0.0f, 0.0f};
  points.push_back(odd);
  odd.view_origin = {0.0f, 3.0f, 0.0f};
  odd.geometric_normal = {nan, nan, nan};
  points.push_back(odd);

  for (const ShadowLight& light :
       {point_light(light_position), directional_light({0.4f, -1.0f, -0.3f})}) {
    for (const char* counting : {"zpass", "zfail"}) {
      ShadowVolume volume(volume_settings(counting));
      volume.build(scene.s.context(light));
      ShadowQueryStats stats;
      int shadowed = 0;
      for (const ShadingPoint& p : points) {
        const float v = volume.visibility(p, light_sample(light, p.position), stats);
        ASSERT_FALSE(std::isnan(v));
        ASSERT_TRUE(v == 0.0f || v == 1.0f) << v;
        shadowed += v == 0.0f;
      }
      EXPECT_GT(shadowed, 0);
      EXPECT_LT(shadowed, static_cast<int>(points.size()));
      EXPECT_EQ(stats.rays, 0u);
    }
  }
  // Built from nothing: everything lit.
  TestScene empty;
  empty.scene.commit();
  ShadowVolume volume(volume_settings("zpass"));
  volume.build(empty.context(point_light(light_position)));
  ShadowQueryStats stats;
  EXPECT_EQ(volume.visibility(points[0], {}, stats), 1.0f);
  EXPECT_EQ(volume.stats().extra_primitives, 0u);
}

}  // namespace
}  // namespace mapray
