// Built-in shapes: counts, extents, outward winding, uv coverage.
#include <gtest/gtest.h>

#include "renderer/shapes/primitives.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

glm::vec3 centroid(const TriangleMesh& mesh, const glm::uvec3& t) {
  return (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
}

TEST(Primitives, PlaneFacesUpAndSpansItsSize) {
  TriangleMesh plane = make_plane({4.0f, 2.0f}, 3);
  EXPECT_EQ(plane.triangles.size(), 2u * 3u * 3u);
  EXPECT_EQ(plane.positions.size(), 16u);
  EXPECT_TRUE(plane.normals.empty());  // flat: the geometric normal is the shading normal
  for (const auto& t : plane.triangles)
    EXPECT_NEAR(glm::length(test::face_normal(plane, t) - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const auto& p : plane.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  EXPECT_EQ(lo, glm::vec3(-2.0f, 0.0f, -1.0f));
  EXPECT_EQ(hi, glm::vec3(2.0f, 0.0f, 1.0f));
  EXPECT_EQ(plane.uvs.front(), glm::vec2(0.0f, 0.0f));
  EXPECT_EQ(plane.uvs.back(), glm::vec2(1.0f, 1.0f));
}

TEST(Primitives, BoxIsWoundOutwards) {
  TriangleMesh box = make_box({1.0f, 2.0f, 3.0f}, 2);
  EXPECT_EQ(box.triangles.size(), 6u * 2u * 2u * 2u);
  int faces_per_axis[3][2] = {};
  for (const auto& t : box.triangles) {
    glm::vec3 n = test::face_normal(box, t);
    // Outward: the normal points away from the centre.
    EXPECT_GT(glm::dot(n, centroid(box, t)), 0.0f);
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(n[axis]) > 0.999f) ++faces_per_axis[axis][n[axis] > 0];
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) EXPECT_EQ(faces_per_axis[axis][side], 8);
}

}  // namespace
}  // namespace mapray
