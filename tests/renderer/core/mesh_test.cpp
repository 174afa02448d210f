// TriangleMesh::transform: points by the matrix, normals by its inverse transpose.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/mesh.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

TriangleMesh slanted_triangle() {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
  // The face normal of the triangle, (0, -1, 1) / sqrt(2).
  mesh.normals.assign(3, glm::normalize(glm::vec3(0, -1, 1)));
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(MeshTransform, NonUniformScaleKeepsNormalsPerpendicular) {
  TriangleMesh mesh = slanted_triangle();
  mesh.transform(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(1, 4, 1)));
  EXPECT_EQ(mesh.positions[2], glm::vec3(1, 6, 4));
  const glm::vec3 expected = test::face_normal(mesh, mesh.triangles[0]);
  for (const glm::vec3& n : mesh.normals) {
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(n, expected), 1.0f, 1e-6f);
  }
}

TEST(MeshTransform, MirrorKeepsWindingOnTheNormalsSide) {
  TriangleMesh mesh = slanted_triangle();
  ASSERT_GT(glm::dot(test::face_normal(mesh, mesh.triangles[0]), mesh.normals[0]), 0.99f);
  mesh.transform(glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)));
  EXPECT_GT(glm::dot(test::face_normal(mesh, mesh.triangles[0]), mesh.normals[0]), 0.99f);
}

}  // namespace
}  // namespace mapray
