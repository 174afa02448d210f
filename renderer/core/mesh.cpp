#include "renderer/core/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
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

// Icosahedron, each face split in four `level` times with shared edge midpoints (so it stays
// welded), pushed to the unit sphere, then scaled to straddle it.
UnitSphereMesh unit_sphere_mesh(int level) {
  UnitSphereMesh sphere;
  TriangleMesh& m = sphere.mesh;
  const float g = 0.5f * (1.0f + std::sqrt(5.0f));
  m.positions = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (glm::vec3& p : m.positions) p = glm::normalize(p);
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::unordered_map<uint64_t, unsigned> midpoints;
    auto midpoint = [&](unsigned a, unsigned b) {
      const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const unsigned index = static_cast<unsigned>(m.positions.size());
      m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<glm::uvec3> finer;
    finer.reserve(4 * m.triangles.size());
    for (const glm::uvec3& t : m.triangles) {
      const unsigned ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
      finer.push_back({t.x, ab, ca});
      finer.push_back({t.y, bc, ab});
      finer.push_back({t.z, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  // Wound outwards whatever the table's order; facets are nearest the centre at their planes.
  float inner = 1.0f;
  for (glm::uvec3& t : m.triangles) {
    const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    if (glm::dot(n, a + b + c) < 0.0f) {
      std::swap(t.y, t.z);
      n = -n;
    }
    inner = std::min(inner, glm::dot(n, a));
  }
  // Vertices at s, facets down to s * inner: s = 2 / (1 + inner) centres the error on 1.
  const float scale = 2.0f / (1.0f + inner);
  for (glm::vec3& p : m.positions) p *= scale;
  sphere.tolerance = (1.0f - inner) / (1.0f + inner);
  return sphere;
}

const UnitSphereMesh& shadow_unit_sphere() {
  static const UnitSphereMesh sphere = unit_sphere_mesh(kShadowSphereLevel);
  return sphere;
}

TriangleMesh shadow_sphere(const glm::vec3& center, float radius) {
  TriangleMesh mesh = shadow_unit_sphere().mesh;
  for (glm::vec3& p : mesh.positions) p = center + radius * p;
  return mesh;
}

}  // namespace mapray
