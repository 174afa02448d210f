// EnvironmentMap lookups: a map made from a smooth function of direction reads it back,
// filtering crosses cube seams and wraps around the lat-long, and coarse levels keep the mean.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "textures/environment/environment_map.h"

namespace mapray {
namespace {

glm::vec3 smooth(const glm::vec3& d) {
  return glm::vec3(0.5f + 0.5f * d.x, 0.5f + 0.5f * d.y, 0.5f + 0.25f * d.z * d.x);
}

// Each texel holds `field` at its centre's direction.
EnvironmentMap make_map(EnvironmentLayout layout, int resolution,
                        const std::function<glm::vec3(const glm::vec3&)>& field,
                        EnvironmentMap::Filter filter = EnvironmentMap::Filter::kTrilinear) {
  const glm::ivec2 size = face_size(layout, resolution);
  std::vector<Image> faces;
  for (int f = 0; f < face_count(layout); ++f) {
    Image face(size.x, size.y, {"R", "G", "B"});
    for (int y = 0; y < size.y; ++y) {
      for (int x = 0; x < size.x; ++x) {
        const glm::vec2 uv((float(x) + 0.5f) / float(size.x), (float(y) + 0.5f) / float(size.y));
        const glm::vec3 c = field(to_direction(layout, {f, uv}));
        for (int k = 0; k < 3; ++k) face.at(x, y, k) = c[k];
      }
    }
    faces.push_back(std::move(face));
  }
  return EnvironmentMap(layout, resolution, faces, filter);
}

// Level-0 lookups interpolate a smooth field to within a texel's second-order error, on every
// layout (the sphere map away from its rim, where d.z > -0.5), across cube seams and
// lat-long's wrap included.
TEST(EnvironmentMap, ReadsBackASmoothField) {
  for (auto layout :
       {EnvironmentLayout::kLatLong, EnvironmentLayout::kCube, EnvironmentLayout::kSphere}) {
    const EnvironmentMap map = make_map(layout, 64, smooth);
    double worst = 0.0;
    for (int i = 0; i < 4000; ++i) {
      const float z = 1.0f - 2.0f * (float(i) + 0.5f) / 4000.0f;
      const float r = std::sqrt(1.0f - z * z), phi = 2.39996323f * float(i);
      const glm::vec3 d(r * std::cos(phi), z, r * std::sin(phi));
      if (layout == EnvironmentLayout::kSphere && d.z < -0.5f) continue;
      worst = std::max(worst, double(glm::length(map.lookup(d, 0.0f) - smooth(d))));
    }
    // The field changes by at most about 0.8 per radian and a texel spans at most 0.125
    // radians (the sphere map's radially, 2 / sqrt(1 - r^2) times 2 / 64 at disc radius
    // r = 0.87); bilinear errs by a fraction of that.
    EXPECT_LT(worst, 0.02) << int(layout);
  }
}

// Filtered lookups along a great circle that crosses four cube faces change smoothly at every
// level: no step at the seams larger than the steps within a face.
TEST(EnvironmentMap, CubeFilteringCrossesSeams) {
  auto stripes = [](const glm::vec3& d) {
    return glm::vec3(0.5f + 0.5f * std::sin(12.0f * std::atan2(d.z, d.x)));
  };
  const EnvironmentMap map = make_map(EnvironmentLayout::kCube, 64, stripes);
  for (float angle : {0.0f, 0.05f, 0.2f, 0.6f}) {
    float largest_step = 0.0f;
    glm::vec3 previous = map.lookup({1, 0.1f, 0}, angle);
    for (int i = 1; i <= 4000; ++i) {
      const float a = 6.2831853f * float(i) / 4000.0f;
      const glm::vec3 now =
          map.lookup(glm::normalize(glm::vec3(std::cos(a), 0.1f, std::sin(a))), angle);
      largest_step = std::max(largest_step, std::abs(now.x - previous.x));
      previous = now;
    }
    // The stripes change by at most 12 * 0.5 * (2 pi / 4000) = 0.0094 a step.
    EXPECT_LT(largest_step, 0.0125f) << angle;
  }
}

// A footprint as wide as the whole sphere reads the last level: each face's mean.
TEST(EnvironmentMap, WideFootprintsReadTheMean) {
  const EnvironmentMap map = make_map(EnvironmentLayout::kLatLong, 64, [](const glm::vec3& d) {
    return glm::vec3(d.y > 0 ? 1 : 0);
  });
  EXPECT_NEAR(map.lookup({0, 1, 0}, 10.0f).x, 0.5f, 1e-3f);
  EXPECT_NEAR(map.lookup({0, 1, 0}, 0.0f).x, 1.0f, 1e-6f);
  const EnvironmentMap bilinear = make_map(
      EnvironmentLayout::kLatLong, 64,
      [](const glm::vec3& d) { return glm::vec3(d.y > 0 ? 1 : 0); },
      EnvironmentMap::Filter::kBilinear);
  EXPECT_NEAR(bilinear.lookup({0, 1, 0}, 10.0f).x, 1.0f, 1e-6f);  // level 0 whatever the width
  EXPECT_LT(bilinear.memory_bytes(), map.memory_bytes());
}

TEST(EnvironmentMap, RefusesFacesOfTheWrongShape) {
  std::vector<Image> faces(6, Image(8, 8, {"R", "G", "B"}));
  EXPECT_NO_THROW(
      EnvironmentMap(EnvironmentLayout::kCube, 8, faces, EnvironmentMap::Filter::kTrilinear));
  EXPECT_THROW(
      EnvironmentMap(EnvironmentLayout::kCube, 16, faces, EnvironmentMap::Filter::kTrilinear),
      std::invalid_argument);
  faces.pop_back();
  EXPECT_THROW(
      EnvironmentMap(EnvironmentLayout::kCube, 8, faces, EnvironmentMap::Filter::kTrilinear),
      std::invalid_argument);
}

}  // namespace
}  // namespace mapray
