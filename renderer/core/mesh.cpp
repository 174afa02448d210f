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

  // Tangents are vectors along the surface: the matrix itself. A mirror turns the bitangent
  // (w cross(N, T)) the other way, so w turns too.
  const glm::mat3 linear(world_from_object);
  const bool mirrors = glm::determinant(linear) < 0.0f;
  for (glm::vec4& t : tangents) {
    const glm::vec3 moved = linear * glm::vec3(t);
    const float length = glm::length(moved);
    t = glm::vec4(length > 0.0f ? moved / length : glm::vec3(t), mirrors ? -t.w : t.w);
  }

  // A mirroring transform turns counter-clockwise triangles clockwise; swapping two corners
  // keeps the geometric normal (from the winding) on the same side as the shading normals.
  if (mirrors) {
    for (glm::uvec3& t : triangles) std::swap(t.y, t.z);
  }
}

void generate_tangents(TriangleMesh& mesh) {
  std::vector<glm::vec3> along_u(mesh.positions.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> along_v(mesh.positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 e1 = mesh.positions[t.y] - mesh.positions[t.x];
    const glm::vec3 e2 = mesh.positions[t.z] - mesh.positions[t.x];
    const glm::vec2 d1 = mesh.uvs[t.y] - mesh.uvs[t.x], d2 = mesh.uvs[t.z] - mesh.uvs[t.x];
    // dp/du and dp/dv times the uv determinant; times its sign that is the area weight.
    const float det = d1.x * d2.y - d1.y * d2.x;
    if (det == 0.0f || !std::isfinite(det)) continue;
    const float sign = det > 0.0f ? 1.0f : -1.0f;
    const glm::vec3 u = sign * (d2.y * e1 - d1.y * e2), v = sign * (d1.x * e2 - d2.x * e1);
    for (int k = 0; k < 3; ++k) {
      along_u[t[k]] += u;
      along_v[t[k]] += v;
    }
  }
  mesh.tangents.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& n = mesh.normals[i];
    glm::vec3 t = along_u[i] - glm::dot(along_u[i], n) * n;
    const float length = glm::length(t);
    if (length > 0.0f && std::isfinite(length)) {
      t /= length;
    } else {
      t = glm::normalize(
          glm::cross(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n));
    }
    // The bitangent points up the image, towards decreasing v (v = 0 is the top row).
    const float w = glm::dot(glm::cross(n, t), along_v[i]) > 0.0f ? -1.0f : 1.0f;
    mesh.tangents[i] = glm::vec4(t, w);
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
