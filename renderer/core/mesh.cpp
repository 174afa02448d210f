#include "renderer/core/mesh.h"

#include <utility>

#include <glm/gtc/matrix_inverse.hpp>

namespace mapray {

// The matrix is affine (scene and glTF transforms are), so w is not divided out.
void TriangleMesh::transform(const glm::mat4& world_from_object) {
  for (glm::vec3& p : positions) p = glm::vec3(world_from_object * glm::vec4(p, 1.0f));

  // Normals are covectors: the inverse transpose keeps them perpendicular to the surface under
  // non-uniform scale.
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(world_from_object));
  for (glm::vec3& n : normals) {
    const glm::vec3 t = normal_matrix * n;
    const float length = glm::length(t);
    if (length > 0.0f) n = t / length;
  }

  // A mirroring transform turns counter-clockwise triangles clockwise; swapping two corners
  // keeps the geometric normal (from the winding) on the same side as the shading normals.
  if (glm::determinant(glm::mat3(world_from_object)) < 0.0f) {
    for (glm::uvec3& t : triangles) std::swap(t.y, t.z);
  }
}

}  // namespace mapray
