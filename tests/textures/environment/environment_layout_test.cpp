// The lat-long, cube and sphere parameterisations: directions go to texels and back, and the
// texels' solid angles cover the sphere of directions once.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "textures/environment/environment_layout.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

// Directions spread over the sphere (a Fibonacci lattice), none exactly at a pole.
std::vector<glm::vec3> directions(int count) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < count; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(count);
    const float r = std::sqrt(1.0f - z * z), phi = 2.39996323f * float(i);
    out.emplace_back(r * std::cos(phi), z, r * std::sin(phi));
  }
  return out;
}

TEST(EnvironmentLayout, DirectionsRoundTrip) {
  for (auto layout :
       {EnvironmentLayout::kLatLong, EnvironmentLayout::kCube, EnvironmentLayout::kSphere}) {
    double worst = 0.0;
    for (const glm::vec3& d : directions(20000)) {
      // The sphere map's rim stands for one direction: away from it, the map is one to one.
      if (layout == EnvironmentLayout::kSphere && d.z < -0.99f) continue;
      const MapPoint p = to_map(layout, d);
      ASSERT_GE(p.face, 0);
      ASSERT_LT(p.face, face_count(layout));
      ASSERT_GE(p.uv.x, 0.0f);
      ASSERT_LE(p.uv.x, 1.0f);
      ASSERT_GE(p.uv.y, 0.0f);
      ASSERT_LE(p.uv.y, 1.0f);
      worst = std::max(worst, double(glm::length(to_direction(layout, p) - d)));
    }
    EXPECT_LT(worst, 2e-3) << int(layout);  // float trigonometry near the poles and the rim
  }
}

// The conventions of environment_layout.h: the front (-z) at the middle of the lat-long, +x to
// its right, up on row 0; each cube face's forward axis at its centre; the sphere map's centre
// reflects +z and its top edge +y.
TEST(EnvironmentLayout, FollowsItsConventions) {
  const MapPoint front = to_map(EnvironmentLayout::kLatLong, {0, 0, -1});
  EXPECT_NEAR(front.uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(front.uv.y, 0.5f, 1e-6f);
  EXPECT_NEAR(to_map(EnvironmentLayout::kLatLong, {1, 0, 0}).uv.x, 0.75f, 1e-6f);
  EXPECT_NEAR(to_map(EnvironmentLayout::kLatLong, {0, 1, 0}).uv.y, 0.0f, 1e-6f);
  for (int f = 0; f < 6; ++f) {
    const CubeFace& face = cube_faces()[size_t(f)];
    const MapPoint p = to_map(EnvironmentLayout::kCube, face.forward);
    EXPECT_EQ(p.face, f);
    EXPECT_NEAR(p.uv.x, 0.5f, 1e-6f);
    EXPECT_NEAR(p.uv.y, 0.5f, 1e-6f);
    // Right and down, not mirrored: forward = right x down.
    EXPECT_NEAR(glm::length(glm::cross(face.right, face.down) - face.forward), 0.0f, 1e-6f);
    const MapPoint right = to_map(EnvironmentLayout::kCube, face.forward + 0.5f * face.right);
    EXPECT_NEAR(right.uv.x, 0.75f, 1e-6f);
  }
  const MapPoint centre = to_map(EnvironmentLayout::kSphere, {0, 0, 1});
  EXPECT_NEAR(centre.uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(centre.uv.y, 0.5f, 1e-6f);
  // +y is reflected where the ball's normal points 45 degrees up: disc height sin 45.
  EXPECT_NEAR(to_map(EnvironmentLayout::kSphere, {0, 1, 0}).uv.y, 0.5f * (1.0f - 0.70710678f),
              1e-6f);
}

// Summed over every texel (the sphere map's inside its disc), the solid angles are 4 pi.
TEST(EnvironmentLayout, TexelSolidAnglesCoverTheSphereOnce) {
  const int n = 128;
  for (auto layout :
       {EnvironmentLayout::kLatLong, EnvironmentLayout::kCube, EnvironmentLayout::kSphere}) {
    const glm::ivec2 size = face_size(layout, n);
    double total = 0.0;
    for (int f = 0; f < face_count(layout); ++f) {
      for (int y = 0; y < size.y; ++y) {
        for (int x = 0; x < size.x; ++x) {
          const glm::vec2 uv((float(x) + 0.5f) / float(size.x), (float(y) + 0.5f) / float(size.y));
          const glm::vec2 disc = 2.0f * uv - 1.0f;
          if (layout == EnvironmentLayout::kSphere && glm::dot(disc, disc) > 1.0f) continue;
          total += texel_solid_angle(layout, {f, uv}, n);
        }
      }
    }
    // The sphere map's disc edge is cut by whole texels: its share of 4 pi is off by about
    // its perimeter's texels (pi n) over its area's (pi n^2 / 4), 4 / n at most.
    EXPECT_NEAR(total / (4.0 * test::kPi), 1.0,
                layout == EnvironmentLayout::kSphere ? 4.0 / n : 1e-3)
        << int(layout);
  }
}

}  // namespace
}  // namespace mapray
