#include "renderer/core/mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/constants.hpp>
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

TriangleMesh sphere_mesh(const glm::vec3& center, float radius, int rings) {
  rings = std::max(rings, 2);
  const int segments = 2 * rings;
  TriangleMesh mesh;
  mesh.positions.push_back(center + glm::vec3(0.0f, radius, 0.0f));  // north pole: 0
  for (int ring = 1; ring < rings; ++ring) {
    const float theta = glm::pi<float>() * ring / rings;
    for (int s = 0; s < segments; ++s) {
      const float phi = glm::two_pi<float>() * s / segments;
      mesh.positions.push_back(center + radius * glm::vec3(std::sin(theta) * std::cos(phi),
                                                           std::cos(theta),
                                                           -std::sin(theta) * std::sin(phi)));
    }
  }
  const unsigned south = static_cast<unsigned>(mesh.positions.size());
  mesh.positions.push_back(center - glm::vec3(0.0f, radius, 0.0f));
  auto vertex = [&](int ring, int s) {  // ring 1 .. rings - 1
    return 1u + static_cast<unsigned>((ring - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.push_back({0u, vertex(1, s), vertex(1, s + 1)});
    for (int ring = 1; ring + 1 < rings; ++ring) {
      mesh.triangles.push_back({vertex(ring, s), vertex(ring + 1, s), vertex(ring + 1, s + 1)});
      mesh.triangles.push_back({vertex(ring, s), vertex(ring + 1, s + 1), vertex(ring, s + 1)});
    }
    mesh.triangles.push_back({vertex(rings - 1, s), south, vertex(rings - 1, s + 1)});
  }
  return mesh;
}

}  // namespace mapray
