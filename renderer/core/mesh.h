// An indexed triangle mesh in plain arrays, as handed to Embree and to shading.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace mapray {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex, or empty (flat shading)
  std::vector<glm::vec2> uvs;      // per vertex, or empty (uv = 0)
  std::vector<glm::uvec3> triangles;

  size_t memory_bytes() const {
    return positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
           uvs.size() * sizeof(glm::vec2) + triangles.size() * sizeof(glm::uvec3);
  }
  // Applies a world-from-object matrix to positions and (inverse-transpose) normals.
  void transform(const glm::mat4& world_from_object);
};

// A closed, welded sphere (one vertex per pole, shared seams: a 2-manifold), wound outwards:
// `rings` latitude bands of 2 * rings quads. Its facets lie inside the true sphere by at most
// radius * (1 - cos(pi / (2 * rings))) (3e-4 radius for 64 rings). For techniques that need
// triangles where the scene has an analytic sphere (projected or extruded shadows).
TriangleMesh sphere_mesh(const glm::vec3& center, float radius, int rings);

}  // namespace mapray
