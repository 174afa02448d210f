// The sine height field and bump mapping against the displaced surface's exact normal.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "textures/bump.h"
#include "textures/sine_texture.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

SineTexture sine(float amplitude, float wavenumber, SineTexture::Filter filter,
                 SineTexture::Axis axis = SineTexture::Axis::kU) {
  return SineTexture({amplitude, wavenumber, 0.3f, axis}, glm::vec2(1.0f), filter);
}

TEST(SineTexture, PointIsTheSine) {
  const SineTexture h = sine(0.5f, 7.0f, SineTexture::Filter::kPoint);
  for (float u : {0.0f, 0.1f, 0.37f, 2.5f}) {
    EXPECT_NEAR(h.point({u, 0.9f}), 0.5f * std::sin(7.0f * u + 0.3f), 1e-6f);
  }
  const SineTexture along_v = sine(0.5f, 7.0f, SineTexture::Filter::kPoint, SineTexture::Axis::kV);
  EXPECT_NEAR(along_v.point({0.9f, 0.37f}), 0.5f * std::sin(7.0f * 0.37f + 0.3f), 1e-6f);
}

TEST(SineTexture, BoxIsTheMeanOverTheFootprint) {
  const SineTexture h = sine(1.0f, 20.0f, SineTexture::Filter::kBox);
  for (float width : {0.01f, 0.1f, 0.31f, 1.0f}) {
    // The mean by the midpoint rule, fine enough that its error is below 1e-6.
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += h.point({0.4f + width * ((i + 0.5f) / n - 0.5f), 0.0f});
    EXPECT_NEAR(h.box_filtered({0.4f, 0.0f}, width), sum / n, 1e-5) << "width " << width;
  }
  // A footprint of many periods sees the mean, an unbounded one exactly.
  EXPECT_NEAR(h.box_filtered({0.4f, 0.0f}, 100.0f), 0.0f, 1e-3f);
  EXPECT_EQ(h.box_filtered({0.4f, 0.0f}, INFINITY), 0.0f);
}

// A hit on the plane y = 0 (the built-in plane's uv: u along +x, v along +z, over a plane of
// side `side`), seen from above or below.
SurfaceHit plane_hit(float u, float v, float side, bool from_above) {
  SurfaceHit hit;
  hit.uv = {u, v};
  hit.position = {side * (u - 0.5f), 0.0f, side * (v - 0.5f)};
  hit.geometric_normal = hit.shading_normal = {0.0f, from_above ? 1.0f : -1.0f, 0.0f};
  hit.dpdu = {side, 0.0f, 0.0f};
  hit.dpdv = {0.0f, 0.0f, side};
  hit.front_face = from_above;
  return hit;
}

// The displaced plane y = s h(u(x)) has the normal (-s h'(x), 1, 0) normalised, with
// h'(x) = a k cos(k u + phase) / side. The bump's central difference at step d reads the
// derivative times sin(k d) / (k d), so its slope is off by at most the largest slope times
// (k d)^2 / 6; the test allows that (as an angle) plus float rounding.
TEST(Bump, PlaneNormalsMatchTheDisplacedSurface) {
  const float a = 1.0f, k = 2.0f * test::kPi * 8.0f, side = 2.0f, scale = 0.02f;
  const auto h = std::make_shared<SineTexture>(sine(a, k, SineTexture::Filter::kPoint));
  const BumpMap bump{h, scale, BumpTerminator::kNone};
  const float footprint = 2e-3f;  // in uv; the step is half of it
  const float step = 0.5f * footprint;
  const float max_slope = scale * a * k / side;
  const float tolerance = max_slope * (k * step) * (k * step) / 6.0f + 1e-5f;
  for (bool from_above : {true, false}) {
    for (int i = 0; i < 64; ++i) {
      const float u = (i + 0.25f) / 64.0f;
      SurfaceHit hit = plane_hit(u, 0.3f, side, from_above);
      TextureQuery query;
      query.uv = hit.uv;
      query.duv_dx = {footprint, 0.0f};
      query.duv_dy = {0.0f, footprint};
      const glm::vec3 bumped = bumped_normal(bump, hit, query);
      const float slope = scale * a * k * std::cos(k * u + 0.3f) / side;
      glm::vec3 exact = glm::normalize(glm::vec3(-slope, 1.0f, 0.0f));
      if (!from_above) exact = -exact;  // turned to the ray's side
      // atan2 of sine and cosine: acos of a float near 1 cannot resolve angles below 3e-4.
      const float angle =
          std::atan2(glm::length(glm::cross(bumped, exact)), glm::dot(bumped, exact));
      EXPECT_LE(angle, tolerance) << "u " << u << (from_above ? " above" : " below");
      EXPECT_NEAR(glm::length(bumped), 1.0f, 1e-5f);
    }
  }
}

TEST(Bump, AFlatHeightLeavesTheNormal) {
  const auto h = std::make_shared<SineTexture>(sine(0.0f, 10.0f, SineTexture::Filter::kPoint));
  SurfaceHit hit = plane_hit(0.3f, 0.6f, 1.0f, true);
  TextureQuery query;
  query.uv = hit.uv;
  EXPECT_EQ(bumped_normal({h, 5.0f, BumpTerminator::kChiang}, hit, query), hit.shading_normal);
}

TEST(Bump, ChiangTermFadesToTheSmoothTerminator) {
  const glm::vec3 smooth(0.0f, 1.0f, 0.0f);
  const glm::vec3 bumped = glm::normalize(glm::vec3(-0.5f, 1.0f, 0.0f));
  // No tilt: no shadowing at all.
  EXPECT_EQ(bump_shadowing(smooth, smooth, glm::normalize(glm::vec3(1, 1, 0))), 1.0f);
  // Light from overhead, which both normals face: G = cos_s / (cos_b cos_sb) = 1.
  EXPECT_NEAR(bump_shadowing(smooth, bumped, smooth), 1.0f, 1e-6f);
  // At the smooth surface's terminator the light is gone; towards it the factor falls.
  float previous = 2.0f;
  for (float elevation : {0.6f, 0.3f, 0.1f, 0.0f}) {
    const glm::vec3 wi = glm::normalize(glm::vec3(-std::cos(elevation), std::sin(elevation), 0));
    const float g = bump_shadowing(smooth, bumped, wi);
    EXPECT_LE(g, previous);
    EXPECT_GE(g, 0.0f);
    previous = g;
  }
  EXPECT_NEAR(previous, 0.0f, 1e-6f);
  // A known G: the light 60 degrees from the smooth normal and the bumped normal halfway
  // between them (30 degrees from each): G = cos 60 / (cos 30 cos 30) = 2/3, and the cosine is
  // scaled by -G^3 + G^2 + G = 22/27.
  const glm::vec3 light = glm::normalize(glm::vec3(-std::sqrt(3.0f), 1.0f, 0.0f));
  const glm::vec3 halfway = glm::normalize(glm::vec3(-1.0f, std::sqrt(3.0f), 0.0f));
  EXPECT_NEAR(bump_shadowing(smooth, halfway, light), 22.0f / 27.0f, 1e-5f);
  // Tilted all the way to the light: G = cos 60 / (1 cos 60) = 1, no shadowing.
  EXPECT_NEAR(bump_shadowing(smooth, light, light), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace mapray
