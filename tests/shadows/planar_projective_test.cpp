// Planar and projective ("fake") shadows against exact rays: where they agree and where, by
// design, they fail (measured, with the tolerance stated at each assertion).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/shapes/primitives.h"
#include "shadows/planar_shadow.h"
#include "shadows/projective_shadow.h"
#include "tests/shadows/shadow_test_scene.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

using test::floor_points;
using test::light_sample;
using test::point_light;
using test::shading_point;
using test::ShadowTestScene;

glm::mat4 translate(const glm::vec3& t) {
  return glm::translate(glm::mat4(1.0f), t);
}

ShadowSettings fake_settings(const char* method, std::vector<std::string> occluders,
                             std::vector<std::string> receivers, int resolution = 1024) {
  ShadowSettings settings;
  settings.method = value_of(shadow_method_names(), method);
  settings.occluders = std::move(occluders);
  settings.receivers = std::move(receivers);
  settings.resolution = resolution;
  return settings;
}

// A box and a sphere over the floor.
void add_box_and_sphere(ShadowTestScene& s) {
  s.add_floor(20.0f);
  s.add_mesh("box", make_box({1.0f, 1.0f, 1.0f}, 1), translate({-1.0f, 1.5f, 0.0f}));
  s.add_sphere("ball", {1.2f, 1.2f, 0.5f}, 0.6f);
  s.scene.commit();
}

TEST(PlanarShadow, AgreesWithRaysOnItsPlane) {
  ShadowTestScene s;
  add_box_and_sphere(s);
  const ShadowLight light = point_light({0.5f, 6.0f, 1.0f});
  PlanarShadow planar(fake_settings("planar", {}, {"floor"}));
  planar.build(s.context(light));
  const test::Tally t = test::tally_against_rays(planar, s, light, floor_points(5.0f, 40000, 7));
  test::figure("planar on its plane: shadowed %.3f, mismatch %.5f, %llu projected triangles",
               double(t.ray_shadowed) / t.points, t.mismatch(),
               static_cast<unsigned long long>(planar.stats().extra_primitives));
  EXPECT_GT(t.ray_shadowed, t.points / 50);  // a real shadow
  // Exact geometry: only the sphere's tessellation (3e-4 of its radius) and ties differ.
  EXPECT_LE(t.mismatch(), 1e-3);
  EXPECT_EQ(t.technique_rays, 0u);
  // 12 box triangles plus the tessellated sphere's 20 * 4^5, none clipped away.
  EXPECT_EQ(planar.stats().extra_primitives, 12u + 20u * 1024u);
}

TEST(PlanarShadow, OccludersBelowThePlaneOrBehindTheLightCastNothing) {
  ShadowTestScene s;
  s.add_floor(20.0f);
  s.add_mesh("under", make_box({1.0f, 1.0f, 1.0f}, 1), translate({0.0f, -2.0f, 0.0f}));
  s.add_mesh("above_light", make_box({1.0f, 1.0f, 1.0f}, 1), translate({0.3f, 9.0f, 0.0f}));
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 5.0f, 0.0f});
  PlanarShadow planar(fake_settings("planar", {}, {"floor"}));
  planar.build(s.context(light));
  EXPECT_EQ(planar.stats().extra_primitives, 0u);
  ShadowQueryStats stats;
  int shadowed = 0;
  for (const ShadingPoint& p : floor_points(9.0f, 20000, 7))
    shadowed += planar.visibility(p, light_sample(light, p.position), stats) < 0.5f;
  EXPECT_EQ(shadowed, 0);  // a matrix projection would cast both, as anti-shadows
}

TEST(PlanarShadow, StraddlingOccluderIsClippedAtThePlaneAndBelowTheLight) {
  ShadowTestScene s;
  s.add_floor(40.0f);
  // A tall pole through the floor and past the light's height, beside the light.
  s.add_mesh("pole", make_box({0.2f, 12.0f, 0.2f}, 1), translate({1.0f, 2.0f, 0.0f}));
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 5.0f, 0.0f});
  PlanarShadow planar(fake_settings("planar", {}, {"floor"}));
  planar.build(s.context(light));
  const test::Tally t = test::tally_against_rays(planar, s, light, floor_points(15.0f, 40000, 7));
  test::figure("planar, pole through floor and light height: shadowed %.3f, mismatch %.5f",
               double(t.ray_shadowed) / t.points, t.mismatch());
  EXPECT_GT(t.ray_shadowed, 100);
  // The part within 1/1000 of the light's height is cut: its shadow lies beyond 1000 x.
  EXPECT_LE(t.mismatch(), 1e-3);
}

TEST(PlanarShadow, OtherReceiversGetNoShadowsByDesign) {
  ShadowTestScene s;
  s.add_floor(20.0f);
  s.add_mesh("table", make_box({2.0f, 1.0f, 2.0f}, 1), translate({0.0f, 0.5f, 0.0f}));
  s.add_mesh("cup", make_box({0.5f, 0.5f, 0.5f}, 1), translate({0.0f, 2.0f, 0.0f}));
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 6.0f, 0.0f});
  PlanarShadow planar(fake_settings("planar", {}, {"floor"}));
  planar.build(s.context(light));
  // The table's top (geometry 1) under the cup.
  std::vector<ShadingPoint> top;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.9f, 0.9f);
  for (int k = 0; k < 5000; ++k) top.push_back(shading_point({u(rng), 1.0f, u(rng)}, {0, 1, 0}, 1));
  const test::Tally t = test::tally_against_rays(planar, s, light, top);
  test::figure("planar, shadow on another object: ray shadowed %d, planar shadowed %d",
               t.ray_shadowed, t.technique_shadowed);
  EXPECT_GT(t.ray_shadowed, 500);
  EXPECT_EQ(t.technique_shadowed, 0);
}

TEST(PlanarShadow, ReceiverMustBeFlat) {
  ShadowTestScene s;
  s.add_floor(20.0f);
  s.add_mesh("box", make_box({1.0f, 1.0f, 1.0f}, 1), glm::mat4(1.0f));
  s.add_sphere("ball", {0.0f, 3.0f, 0.0f}, 1.0f);
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 6.0f, 0.0f});
  PlanarShadow on_box(fake_settings("planar", {}, {"box"}));
  EXPECT_THROW(on_box.build(s.context(light)), ShadowSetupError);
  PlanarShadow on_ball(fake_settings("planar", {}, {"ball"}));
  EXPECT_THROW(on_ball.build(s.context(light)), ShadowSetupError);
  PlanarShadow unknown(fake_settings("planar", {}, {"flor"}));
  EXPECT_THROW(unknown.build(s.context(light)), ShadowSetupError);
}

TEST(ProjectiveShadow, AgreesWithRaysOnAReceiverBeyondTheOccluders) {
  ShadowTestScene s;
  add_box_and_sphere(s);
  const ShadowLight light = point_light({0.5f, 6.0f, 1.0f});
  std::vector<double> mismatch;
  for (int resolution : {64, 1024}) {
    ProjectiveShadow projective(
        fake_settings("projective", {"box", "ball"}, {"floor"}, resolution));
    projective.build(s.context(light));
    const test::Tally t =
        test::tally_against_rays(projective, s, light, floor_points(5.0f, 40000, 7));
    test::figure("projective %d^2: shadowed %.3f, mismatch %.5f", resolution,
                 double(t.ray_shadowed) / t.points, t.mismatch());
    EXPECT_GT(t.ray_shadowed, t.points / 50);
    EXPECT_EQ(projective.stats().memory_bytes, size_t(resolution) * resolution);  // a byte each
    mismatch.push_back(t.mismatch());
  }
  EXPECT_LE(mismatch[1], 0.005);            // edges within a texel of the 1024 image
  EXPECT_GT(mismatch[0], 4 * mismatch[1]);  // resolution artifacts: blocky at 64
}

TEST(ProjectiveShadow, ReceiverBetweenLightAndOccluderIsFalselyShadowed) {
  ShadowTestScene s;
  s.add_floor(20.0f);
  // A small plate high up, between the light and the ball.
  s.add_mesh("plate", make_plane({0.6f, 0.6f}, 1), translate({0.0f, 4.0f, 0.0f}));
  s.add_sphere("ball", {0.0f, 1.0f, 0.0f}, 0.8f);
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 6.0f, 0.0f});
  ProjectiveShadow projective(fake_settings("projective", {"ball"}, {"plate", "floor"}));
  projective.build(s.context(light));
  std::vector<ShadingPoint> plate;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);  // inside the ball's cone
  for (int k = 0; k < 2000; ++k)
    plate.push_back(shading_point({u(rng), 4.0f, u(rng)}, {0, 1, 0}, 1));
  const test::Tally t = test::tally_against_rays(projective, s, light, plate);
  test::figure("projective, receiver in front of the occluder: false shadow %.3f",
               double(t.false_shadow) / t.points);
  EXPECT_EQ(t.ray_shadowed, 0);
  EXPECT_EQ(t.false_shadow, t.points);  // no depth test: every one of them
}

TEST(ProjectiveShadow, NothingBehindTheLightAndNothingOnOccluders) {
  ShadowTestScene s;
  s.add_floor(20.0f);
  s.add_sphere("ball", {0.0f, 3.0f, 0.0f}, 0.5f);
  s.scene.commit();
  const ShadowLight light = point_light({0.0f, 5.0f, 0.0f});
  ProjectiveShadow projective(fake_settings("projective", {"ball"}, {}));
  projective.build(s.context(light));
  ShadowQueryStats stats;
  // Straight above the light, mirrored through it: a matrix projection would darken it.
  const ShadingPoint above = shading_point({0.0f, 7.0f, 0.0f}, {0, -1, 0}, 0);
  EXPECT_EQ(projective.visibility(above, light_sample(light, above.position), stats), 1.0f);
  const ShadingPoint below = shading_point({0.0f, 0.0f, 0.0f}, {0, 1, 0}, 0);
  EXPECT_EQ(projective.visibility(below, light_sample(light, below.position), stats), 0.0f);
  // The ball's underside (an occluder, not a receiver) gets no shadow.
  const ShadingPoint underside = shading_point({0.0f, 2.5f, 0.0f}, {0, -1, 0}, 1);
  EXPECT_EQ(projective.visibility(underside, light_sample(light, underside.position), stats), 1.0f);
}

}  // namespace
}  // namespace mapray
