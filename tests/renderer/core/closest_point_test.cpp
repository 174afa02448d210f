// The closest point of a triangle and of a mesh: against brute force over the triangle's
// points and over every triangle.
#include <gtest/gtest.h>

#include <random>

#include "renderer/core/closest_point.h"

namespace mapray {
namespace {

// The closest of many points of the triangle (barycentric grid), for comparison.
glm::vec3 brute_force(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                      const glm::vec3& c) {
  glm::vec3 best = a;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const glm::vec3 q = a + (b - a) * (float(i) / n) + (c - a) * (float(j) / n);
      if (glm::length(q - p) < glm::length(best - p)) best = q;
    }
  }
  return best;
}

TEST(ClosestPoint, OnATriangleEveryRegion) {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0.5f, 1.5f, 0.3f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-2.0f, 3.0f);
  for (int k = 0; k < 200; ++k) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    const float exact = glm::length(closest_on_triangle(p, a, b, c) - p);
    EXPECT_NEAR(exact, glm::length(brute_force(p, a, b, c) - p), 6e-3f) << k;
    EXPECT_LE(exact, glm::length(brute_force(p, a, b, c) - p) + 1e-5f);
  }
}

// The 12 triangles of a unit cube: the distance of outside points is the box's.
TEST(ClosestPoint, OfAMeshIsTheClosestOfItsTriangles) {
  auto cube = std::make_shared<TriangleMesh>();
  for (int i = 0; i < 8; ++i)
    cube->positions.push_back(
        glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f));
  const unsigned quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    cube->triangles.push_back({q[0], q[1], q[2]});
    cube->triangles.push_back({q[0], q[2], q[3]});
  }
  EmbreeDevice device(1);
  const ClosestPoint query(device, cube);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  for (int k = 0; k < 300; ++k) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    const glm::vec3 outside = glm::max(glm::abs(p) - glm::vec3(1.0f), glm::vec3(0.0f));
    const float inside = std::min(
        0.0f, glm::max(glm::abs(p).x - 1.0f, glm::max(glm::abs(p).y - 1.0f, glm::abs(p).z - 1.0f)));
    const float expected = glm::length(outside) + std::abs(inside);  // unsigned
    EXPECT_NEAR(glm::length(query.closest(p) - p), expected, 1e-4f) << k;
  }
  EXPECT_THROW(ClosestPoint(device, std::make_shared<TriangleMesh>()), std::invalid_argument);
}

TEST(ClosestPoint, OfASphereIsOnItsSurfaceTowardsThePoint) {
  const SphereSurface sphere(glm::vec3(1, 2, 3), 0.5f);
  const glm::vec3 q = sphere.closest(glm::vec3(1, 2, 7));
  EXPECT_NEAR(q.z, 3.5f, 1e-6f);
  EXPECT_NEAR(glm::length(sphere.closest(glm::vec3(0.9f, 2.1f, 3.0f)) - glm::vec3(1, 2, 3)), 0.5f,
              1e-6f);  // from inside
  EXPECT_NEAR(glm::length(sphere.closest(glm::vec3(1, 2, 3)) - glm::vec3(1, 2, 3)), 0.5f, 1e-6f);
}

}  // namespace
}  // namespace mapray
