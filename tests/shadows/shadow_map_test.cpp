// Shadow maps against exact shadow rays: measured false-shadow / false-lit fractions on
// receivers, with the tolerances stated at each assertion.
#include "shadows/shadow_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/shapes/primitives.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_factory.h"
#include "tests/shadows/shadow_test_scene.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

using test::light_sample;
using test::shading_point;
using test::spot_light;
using TestScene = test::ShadowTestScene;

ShadowSettings map_settings(int resolution, const std::string& filter, float constant_bias,
                            float slope_bias, float normal_offset, int pcf_size = 5) {
  ShadowSettings settings;
  settings.method = shadow_method("map");
  settings.resolution = resolution;
  settings.filter = value_of(shadow_filter_names(), filter);
  settings.constant_bias = constant_bias;
  settings.slope_bias = slope_bias;
  settings.normal_offset = normal_offset;
  settings.pcf_size = pcf_size;
  return settings;
}

using Comparison = test::Tally;

Comparison compare(const ShadowTechnique& map, const ShadowTechnique& ray, const ShadowLight& light,
                   const std::vector<ShadingPoint>& points) {
  const Comparison c = test::tally(map, ray, light, points);
  EXPECT_EQ(c.technique_rays, 0u);  // a map query traces nothing
  return c;
}

// Random floor points (y = 0, normal +y) inside the spot cone shrunk to `cone_fraction`.
std::vector<ShadingPoint> floor_points_in_cone(const ShadowLight& light, float cone_fraction,
                                               glm::vec2 lower, glm::vec2 upper, int count) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> ux(lower.x, upper.x), uz(lower.y, upper.y);
  const float cos_limit = std::cos(cone_fraction * light.cone_half_angle_rad);
  std::vector<ShadingPoint> points;
  while (static_cast<int>(points.size()) < count) {
    const glm::vec3 p(ux(rng), 0.0f, uz(rng));
    if (glm::dot(glm::normalize(p - light.position), light.direction) < cos_limit) continue;
    points.push_back(shading_point(p, {0.0f, 1.0f, 0.0f}));
  }
  return points;
}

struct Techniques {
  std::unique_ptr<ShadowTechnique> map;
  RayShadow ray;
};

Techniques build(TestScene& s, const ShadowLight& light, const ShadowSettings& settings) {
  Techniques t;
  t.map = make_shadow_technique(settings);
  EXPECT_NE(t.map, nullptr);
  t.map->build(s.context(light));
  t.ray.build(s.context(light));
  return t;
}

// A plane lit at 80 degrees from its normal (narrow spot, so every point is near 80).
class AcneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    s.add_floor(60.0f);
    s.scene.commit();
    const float angle = glm::radians(80.0f);
    light = spot_light({-5.0f * std::sin(angle), 5.0f * std::cos(angle), 0.0f}, {0, 0, 0}, 10.0f);
    // Within 0.4 of the cone: 76..84 degrees, below the bias's tan clamp (10, 84.3 degrees).
    points = floor_points_in_cone(light, 0.4f, {-3.0f, -3.0f}, {25.0f, 3.0f}, 20000);
  }
  double false_shadow(const ShadowSettings& settings) {
    Techniques t = build(s, light, settings);
    const Comparison c = compare(*t.map, t.ray, light, points);
    EXPECT_EQ(c.ray_shadowed, 0);  // nothing occludes the plane
    return double(c.false_shadow) / c.points;
  }
  TestScene s;
  ShadowLight light;
  std::vector<ShadingPoint> points;
};

TEST_F(AcneTest, ZeroBiasPointSampledMapShadowsAboutHalfThePlane) {
  const double fraction = false_shadow(map_settings(2048, "none", 0.0f, 0.0f, 0.0f));
  test::figure("acne, no bias: false shadow %.4f", fraction);
  EXPECT_GT(fraction, 0.25);  // half the points lie behind their texel centre's depth
}

TEST_F(AcneTest, SlopeScaledBiasRemovesAcne) {
  const double fraction = false_shadow(map_settings(2048, "none", 0.0f, 1.0f, 0.0f));
  test::figure("acne, slope bias 1: false shadow %.5f", fraction);
  EXPECT_LT(fraction, 0.001);
}

TEST_F(AcneTest, NormalOffsetRemovesAcne) {
  const double fraction = false_shadow(map_settings(2048, "none", 0.0f, 0.0f, 1.0f));
  test::figure("acne, normal offset 1: false shadow %.5f", fraction);
  EXPECT_LT(fraction, 0.001);
}

TEST_F(AcneTest, DefaultsWithPcfMeasured) {
  // Reported, not a closed form: PCF taps 2 texels out need more slope bias at 80 degrees.
  const double fraction = false_shadow(map_settings(2048, "pcf", 0.0f, 1.0f, 1.0f, 5));
  test::figure("acne, defaults + pcf 5x5: false shadow %.5f", fraction);
  EXPECT_LT(fraction, 0.05);
}

// A thin box (a plate 0.1 wide) standing on the floor, lit from about 45 degrees: with constant
// bias b, floor points whose depth exceeds the plate's lit face by less than b are lit. The
// light path from the plate's lit face to a floor point e from it is (e + W) / cos(alpha), so
// the false-lit gap is about e = b cos(alpha) - W.
TEST(ShadowMapTest, PeterPanningGapGrowsWithConstantBias) {
  TestScene s;
  s.add_floor(20.0f);
  const float width = 0.1f;
  s.add_mesh("mesh", make_box({width, 1.0f, 1.0f}, 1),
             glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)));
  s.scene.commit();
  const ShadowLight light = spot_light({-3.0f, 3.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, 30.0f);
  const float step = 0.001f;
  std::vector<ShadingPoint> line;
  for (int k = 1; k <= 800; ++k) {
    line.push_back(shading_point({0.5f * width + k * step, 0.0f, 0.013f}, {0, 1, 0}));
  }
  const float cos_alpha = 3.05f / std::sqrt(3.05f * 3.05f + 9.0f);
  std::vector<float> gaps;
  for (float bias : {0.25f, 0.45f, 0.65f}) {
    Techniques t = build(s, light, map_settings(2048, "none", bias, 0.0f, 0.0f));
    ShadowQueryStats stats;
    int gap = 0;
    for (const ShadingPoint& point : line) {
      const LightSample sample = light_sample(light, point.position);
      ASSERT_EQ(t.ray.visibility(point, sample, stats), 0.0f);  // the plate's shadow
      if (t.map->visibility(point, sample, stats) < 0.5f) break;
      ++gap;
    }
    gaps.push_back(gap * step);
    test::figure("peter-panning: bias %.2f gap %.4f (closed form %.4f)", bias, gap * step,
                 bias * cos_alpha - width);
    EXPECT_NEAR(gap * step, bias * cos_alpha - width, 0.04);  // alpha varies along the line
  }
  EXPECT_GT(gaps[0], 0.0f);
  EXPECT_LT(gaps[0], gaps[1]);
  EXPECT_LT(gaps[1], gaps[2]);
}

// A sphere over a floor under a spot light.
void add_sphere_over_floor(TestScene& s) {
  s.add_floor(20.0f);
  s.scene.add_sphere({0.0f, 1.5f, 0.0f}, 1.0f);
  s.scene.commit();
}

TEST(ShadowMapTest, SpotPcfAgreesWithRays) {
  TestScene s;
  add_sphere_over_floor(s);
  const ShadowLight light = spot_light({1.0f, 6.0f, 1.0f}, {0, 0, 0}, 35.0f);
  Techniques t = build(s, light, map_settings(2048, "pcf", 0.0f, 1.0f, 1.0f, 5));
  const auto points = floor_points_in_cone(light, 1.0f, {-5.0f, -5.0f}, {5.0f, 5.0f}, 20000);
  const Comparison c = compare(*t.map, t.ray, light, points);
  test::figure("spot pcf 5x5: shadowed %.3f, mismatch %.5f (false shadow %d, false lit %d)",
               double(c.ray_shadowed) / c.points, c.mismatch(), c.false_shadow, c.false_lit);
  EXPECT_GT(c.ray_shadowed, c.points / 20);  // the test sees a real shadow
  EXPECT_LE(c.mismatch(), 0.01);
  EXPECT_EQ(t.map->stats().memory_bytes, 2048u * 2048u * sizeof(float));
  EXPECT_EQ(t.map->stats().extra_primitives, 0u);
  EXPECT_FALSE(t.map->is_reference());
}

TEST(ShadowMapTest, PcfIsFractionalOnlyAtShadowEdges) {
  TestScene s;
  add_sphere_over_floor(s);
  const glm::vec3 centre(0.0f, 1.5f, 0.0f);
  const ShadowLight light = spot_light({1.0f, 6.0f, 1.0f}, {0, 0, 0}, 35.0f);
  Techniques t = build(s, light, map_settings(2048, "pcf", 0.0f, 1.0f, 1.0f, 5));
  const auto points = floor_points_in_cone(light, 0.95f, {-5.0f, -5.0f}, {5.0f, 5.0f}, 40000);
  ShadowQueryStats stats;
  int fractional = 0, far_from_edge = 0;
  for (const ShadingPoint& point : points) {
    const LightSample sample = light_sample(light, point.position);
    const float v = t.map->visibility(point, sample, stats);
    ASSERT_FALSE(std::isnan(v));
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
    if (v > 0.0f && v < 1.0f) ++fractional;
    // Distance from the sphere's centre to the segment point -> light: the shadow edge is
    // where it equals the radius. 0.05 is many PCF kernels wide at the sphere.
    const glm::vec3 d = sample.wi;
    const glm::vec3 to_centre = centre - point.position;
    const float line_distance = glm::length(to_centre - glm::dot(to_centre, d) * d);
    if (std::abs(line_distance - 1.0f) > 0.05f) {
      ++far_from_edge;
      const float expected = line_distance < 1.0f ? 0.0f : 1.0f;
      ASSERT_EQ(v, expected) << "at " << point.position.x << ", " << point.position.z;
    }
  }
  test::figure("pcf: %d fractional of %zu, %d far from the edge exact", fractional, points.size(),
               far_from_edge);
  EXPECT_GT(fractional, 20);
  // Degenerate queries: at the light, behind it, outside the frustum, no normal, NaN.
  const glm::vec3 odd[] = {
      light.position, light.position - light.direction, {50.0f, 0.0f, 50.0f}, {0.0f, 0.0f, 0.0f}};
  for (const glm::vec3& p : odd) {
    for (const glm::vec3& n : {glm::vec3(0, 1, 0), glm::vec3(0.0f)}) {
      const float v = t.map->visibility(shading_point(p, n), light_sample(light, p), stats);
      EXPECT_FALSE(std::isnan(v));
    }
  }
  const glm::vec3 nan_p(std::nanf(""), 0.0f, 0.0f);
  EXPECT_FALSE(std::isnan(t.map->visibility(shading_point(nan_p, {0, 1, 0}), {}, stats)));
  EXPECT_EQ(stats.rays, 0u);
}

// Occluders on every side of a point light inside a closed room, including towards a cube
// corner and a cube edge: the cube map finds them all.
TEST(ShadowMapTest, PointLightCubeMapHasNoFieldOfViewHole) {
  TestScene s;
  const float half = 5.0f;
  s.add_mesh("mesh", make_box(glm::vec3(2.0f * half), 1));
  std::vector<glm::vec3> directions = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1},
                                       {1, 1, 1},  {1, -1, 0}, {-1, 0.3f, 0.8f}};
  for (glm::vec3& d : directions) {
    d = glm::normalize(d);
    s.scene.add_sphere(2.0f * d, 0.4f);
  }
  s.scene.commit();
  ShadowLight light;
  light.position = glm::vec3(0.0f);
  Techniques t = build(s, light, map_settings(1024, "none", 0.0f, 1.0f, 1.0f));
  EXPECT_EQ(t.map->stats().memory_bytes, 6u * 1024u * 1024u * sizeof(float));

  ShadowQueryStats stats;
  // The wall point straight behind each occluder, and its inward normal.
  for (const glm::vec3& d : directions) {
    const glm::vec3 a = glm::abs(d);
    const float major = std::max({a.x, a.y, a.z});
    const glm::vec3 p = d * (half / major);
    glm::vec3 n(0.0f);
    if (a.x == major)
      n.x = -glm::sign(d.x);
    else if (a.y == major)
      n.y = -glm::sign(d.y);
    else
      n.z = -glm::sign(d.z);
    const ShadingPoint point = shading_point(p, n);
    EXPECT_EQ(t.ray.visibility(point, light_sample(light, p), stats), 0.0f);
    EXPECT_EQ(t.map->visibility(point, light_sample(light, p), stats), 0.0f)
        << "occluder towards " << d.x << ", " << d.y << ", " << d.z;
  }
  // Random wall points on all six walls.
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-half + 0.05f, half - 0.05f);
  std::vector<ShadingPoint> points;
  for (int k = 0; k < 30000; ++k) {
    const int axis = k % 3;
    const float side = (k / 3) % 2 ? 1.0f : -1.0f;
    glm::vec3 p(u(rng), u(rng), u(rng)), n(0.0f);
    p[axis] = side * half;
    n[axis] = -side;
    points.push_back(shading_point(p, n));
  }
  const Comparison c = compare(*t.map, t.ray, light, points);
  test::figure("cube map: shadowed %.3f, mismatch %.5f", double(c.ray_shadowed) / c.points,
               c.mismatch());
  EXPECT_GT(c.ray_shadowed, 100);
  EXPECT_LE(c.mismatch(), 0.01);
}

TEST(ShadowMapTest, DirectionalOrthographicMapAgreesWithRays) {
  TestScene s;
  add_sphere_over_floor(s);
  ShadowLight light;
  light.directional = true;
  light.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  Techniques t = build(s, light, map_settings(2048, "none", 0.0f, 1.0f, 1.0f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  std::vector<ShadingPoint> points;
  for (int k = 0; k < 20000; ++k)
    points.push_back(shading_point({u(rng), 0.0f, u(rng)}, {0, 1, 0}));
  const Comparison c = compare(*t.map, t.ray, light, points);
  test::figure("directional: shadowed %.3f, mismatch %.5f", double(c.ray_shadowed) / c.points,
               c.mismatch());
  EXPECT_GT(c.ray_shadowed, c.points / 50);
  EXPECT_LE(c.mismatch(), 0.01);
  // Beyond the map (outside the scene bounds): lit by rule.
  ShadowQueryStats stats;
  const glm::vec3 far(100.0f, 0.0f, 0.0f);
  EXPECT_EQ(t.map->visibility(shading_point(far, {0, 1, 0}), light_sample(light, far), stats),
            1.0f);
}

TEST(ShadowMapTest, BuildIsDeterministic) {
  TestScene s;
  add_sphere_over_floor(s);
  const ShadowLight light = spot_light({1.0f, 6.0f, 1.0f}, {0, 0, 0}, 35.0f);
  const ShadowSettings settings = map_settings(256, "pcf", 0.0f, 1.0f, 1.0f, 3);
  ShadowMap a(settings), b(settings);
  a.build(s.context(light));
  b.build(s.context(light));
  const auto points = floor_points_in_cone(light, 1.0f, {-5.0f, -5.0f}, {5.0f, 5.0f}, 2000);
  ShadowQueryStats stats;
  for (const ShadingPoint& point : points) {
    const LightSample sample = light_sample(light, point.position);
    ASSERT_EQ(a.visibility(point, sample, stats), b.visibility(point, sample, stats));
  }
}

// The documented out-of-map rule: a spot map covers the square around the cone; a point beyond
// it is lit (the light's own falloff makes it dark), even where an occluder shadows it. Spots
// wider than kMaxSpotHalfAngle switch to the cube map and have no hole.
TEST(ShadowMapTest, SpotFieldOfViewRule) {
  TestScene s;
  s.add_floor(60.0f);
  // An occluder far off the axis of a spot looking straight down.
  s.scene.add_sphere({4.0f, 1.0f, 0.0f}, 0.5f);
  s.scene.commit();
  const glm::vec3 shadowed(4.8f, 0.0f, 0.0f);  // behind the sphere, 58 degrees off the axis
  const ShadingPoint point = shading_point(shadowed, {0, 1, 0});
  ShadowQueryStats stats;
  for (float outer : {30.0f, 70.0f}) {
    const ShadowLight light = spot_light({0.0f, 3.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, outer);
    Techniques t = build(s, light, map_settings(1024, "none", 0.0f, 1.0f, 1.0f));
    const LightSample sample = light_sample(light, shadowed);
    ASSERT_EQ(t.ray.visibility(point, sample, stats), 0.0f);
    const ShadowMap& map = static_cast<const ShadowMap&>(*t.map);
    if (outer == 30.0f) {
      EXPECT_EQ(map.face_count(), 1);
      EXPECT_EQ(t.map->visibility(point, sample, stats), 1.0f);  // outside the frustum: lit
    } else {
      EXPECT_EQ(map.face_count(), 6);  // wider than 60 degrees: the cube map
      EXPECT_EQ(t.map->visibility(point, sample, stats), 0.0f);
    }
  }
}

// Dueling frusta: the light faces the camera, so near the camera one shadow-map texel covers
// many pixels. Camera-visible floor points near the camera, against map resolution.
TEST(ShadowMapTest, DuelingFrustaErrorFallsWithResolution) {
  TestScene s;
  s.add_floor(40.0f);
  // Thin posts between the light and the camera: their shadows run towards the camera.
  for (int k = -4; k <= 4; ++k)
    s.add_mesh("mesh", make_box({0.05f, 1.0f, 0.05f}, 1),
               glm::translate(glm::mat4(1.0f), glm::vec3(0.3f * k, 0.5f, -1.0f)));
  s.scene.commit();
  const ShadowLight light = spot_light({0.0f, 2.0f, -6.0f}, {0.0f, 0.0f, 2.0f}, 40.0f);
  const glm::vec3 eye(0.0f, 1.0f, 4.0f);
  std::vector<ShadingPoint> points;
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 200; ++i) {
      // A grid of camera rays down onto the floor in front of the eye.
      const glm::vec3 target(-2.0f + 4.0f * i / 199.0f, 0.0f, 3.5f - 4.0f * j / 199.0f);
      Ray ray{eye, glm::normalize(target - eye)};
      HitRecord hit;
      if (!s.scene.intersect(ray, hit)) continue;
      const glm::vec3 p = eye + hit.t * ray.direction;
      if (std::abs(p.y) > 1e-4f) continue;  // floor points only
      ShadingPoint point = shading_point(p, {0, 1, 0});
      point.spawn_offset = spawn_offset(p, hit.t);
      points.push_back(point);
    }
  }
  std::vector<double> mismatch;
  for (int resolution : {256, 1024, 4096}) {
    Techniques t = build(s, light, map_settings(resolution, "none", 0.0f, 1.0f, 1.0f));
    const Comparison c = compare(*t.map, t.ray, light, points);
    test::figure("dueling frusta %d^2: shadowed %.3f, mismatch %.5f", resolution,
                 double(c.ray_shadowed) / c.points, c.mismatch());
    EXPECT_GT(c.ray_shadowed, c.points / 20);
    mismatch.push_back(c.mismatch());
  }
  EXPECT_GT(mismatch[0], 2.0 * mismatch[1]);  // error shrinks with the texel size
  EXPECT_GT(mismatch[1], 2.0 * mismatch[2]);
  EXPECT_GT(mismatch[0], 0.01);  // and at 256^2 it is gross: posts' shadows break up
}

// PCSS against a rect light's true soft shadow (the visible fraction of the light, 16 x 16
// stratified exact rays): its penumbra widens with the distance from the blocker, which
// fixed-size PCF cannot follow.
TEST(ShadowMapTest, PcssFollowsAnAreaLightsPenumbra) {
  TestScene s;
  s.add_floor(20.0f);
  s.add_mesh("block", make_box({1.0f, 1.0f, 1.0f}, 1),
             glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.5f, 0.0f)));
  s.scene.commit();
  ShadowLight light;
  light.position = {0.5f, 5.0f, 0.3f};
  light.direction = {0.0f, -1.0f, 0.0f};
  light.edge_u = {1.5f, 0.0f, 0.0f};
  light.edge_v = {0.0f, 0.0f, 1.5f};
  RayShadow ray;
  ray.build(s.context(light));
  ShadowMap pcss(map_settings(1024, "pcss", 0.0f, 1.0f, 1.0f));
  pcss.build(s.context(light));
  ShadowMap pcf(map_settings(1024, "pcf", 0.0f, 1.0f, 1.0f, 5));
  pcf.build(s.context(light));

  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  double pcss_squared = 0.0, pcf_squared = 0.0;
  int penumbra = 0;
  ShadowQueryStats stats;
  for (int k = 0; k < 4000; ++k) {
    const glm::vec3 p(u(rng), 0.0f, u(rng));
    const ShadingPoint point = shading_point(p, {0, 1, 0});
    double visible = 0.0;
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        const glm::vec3 q = light.position + ((i + 0.5f) / 16 - 0.5f) * light.edge_u +
                            ((j + 0.5f) / 16 - 0.5f) * light.edge_v;
        LightSample sample;
        sample.position = q;
        sample.distance = glm::length(q - p);
        sample.wi = (q - p) / sample.distance;
        visible += ray.visibility(point, sample, stats);
      }
    }
    visible /= 256.0;
    if (visible <= 0.02 || visible >= 0.98) continue;  // the penumbra only
    ++penumbra;
    const LightSample centre = light_sample(light, p);
    const double a = pcss.visibility(point, centre, stats) - visible;
    const double b = pcf.visibility(point, centre, stats) - visible;
    pcss_squared += a * a;
    pcf_squared += b * b;
  }
  const double pcss_rmse = std::sqrt(pcss_squared / penumbra);
  const double pcf_rmse = std::sqrt(pcf_squared / penumbra);
  test::figure("penumbra points %d: visibility RMSE pcss %.4f, pcf 5x5 %.4f", penumbra, pcss_rmse,
               pcf_rmse);
  EXPECT_GT(penumbra, 500);
  EXPECT_LT(pcss_rmse, 0.5 * pcf_rmse);
  EXPECT_LT(pcss_rmse, 0.12);
}

// Cube-map PCF across a face seam: a shadow edge just past the seam between the -y and +x
// faces must reach the kernels of points just before it, as it would inside one face (clamped
// taps would read the point's own edge texel and stay fully lit).
TEST(ShadowMapTest, CubePcfContinuesAcrossFaceSeams) {
  TestScene s;
  // The floor 1 below a point light at the origin: the seam runs along x = 1.
  s.add_mesh("floor", make_plane({8.0f, 8.0f}, 1),
             glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f)));
  // A slab at y = -0.5 whose shadow on the floor starts at x = 1.002 (on the +x face).
  s.add_mesh("slab", make_box({0.25f, 0.02f, 1.0f}, 1),
             glm::translate(glm::mat4(1.0f), glm::vec3(0.501f + 0.125f, -0.5f + 0.01f, 0.0f)));
  s.scene.commit();
  const ShadowLight light = test::point_light({0.0f, 0.0f, 0.0f});
  // No normal offset: it would move the lookup across the seam onto the +x face.
  Techniques t = build(s, light, map_settings(512, "pcf", 0.0f, 1.0f, 0.0f, 5));
  // A -y face texel at the seam covers about 2 * 2 / 512 floor units.
  const float texel = 4.0f / 512.0f;
  ShadowQueryStats stats;
  for (float z : {-0.3f, 0.0f, 0.3f}) {
    const glm::vec3 near_seam(1.0f - 0.5f * texel, -1.0f, z);
    const glm::vec3 inside(1.0f - 4.0f * texel, -1.0f, z);
    const ShadingPoint a = shading_point(near_seam, {0, 1, 0});
    const ShadingPoint b = shading_point(inside, {0, 1, 0});
    EXPECT_EQ(t.ray.visibility(a, light_sample(light, near_seam), stats), 1.0f);
    const float v_near = t.map->visibility(a, light_sample(light, near_seam), stats);
    const float v_inside = t.map->visibility(b, light_sample(light, inside), stats);
    test::figure("seam: z %.1f, pcf at half a texel from the seam %.2f, 4 texels in %.2f", z,
                 v_near, v_inside);
    EXPECT_GT(v_near, 0.0f);
    EXPECT_LT(v_near, 0.9f);  // the neighbouring face's shadow is in the kernel
    EXPECT_EQ(v_inside, 1.0f);
  }
}

// A cube map past the memory budget is refused before anything is allocated or traced.
TEST(ShadowMapTest, CubeMapOverTheMemoryBudgetIsAnError) {
  TestScene s;
  add_sphere_over_floor(s);
  ShadowMap map(map_settings(16384, "pcf", 0.0f, 1.0f, 1.0f));
  try {
    map.build(s.context(test::point_light({0.0f, 5.0f, 0.0f})));
    FAIL() << "no error";
  } catch (const ShadowSetupError& e) {
    EXPECT_NE(std::string(e.what()).find("6-face 16384^2 shadow map needs 6.0 GiB"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(map.stats().memory_bytes, 0u);
  EXPECT_EQ(map.face_count(), 0);
}

}  // namespace
}  // namespace mapray
