#include "renderer/shapes/primitives.h"

namespace mapray {

namespace {

// Appends a grid over the parallelogram origin + s*edge_u + t*edge_v, s,t in [0,1].
void append_grid(TriangleMesh& mesh, glm::vec3 origin, glm::vec3 edge_u, glm::vec3 edge_v, int n) {
  auto base = static_cast<unsigned>(mesh.positions.size());
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      float s = static_cast<float>(i) / n, t = static_cast<float>(j) / n;
      mesh.positions.push_back(origin + s * edge_u + t * edge_v);
      mesh.uvs.push_back({s, t});
    }
  }
  auto index = [&](int i, int j) { return base + static_cast<unsigned>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      // Wound so that cross(p1 - p0, p2 - p0) = cross(edge_v, edge_u) points outwards.
      mesh.triangles.push_back({index(i, j), index(i, j + 1), index(i + 1, j)});
      mesh.triangles.push_back({index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)});
    }
  }
}

}  // namespace

TriangleMesh make_plane(glm::vec2 size, int subdivisions) {
  TriangleMesh mesh;
  glm::vec3 origin(-0.5f * size.x, 0.0f, -0.5f * size.y);
  append_grid(mesh, origin, {size.x, 0.0f, 0.0f}, {0.0f, 0.0f, size.y}, subdivisions);
  return mesh;
}

TriangleMesh make_box(glm::vec3 size, int subdivisions) {
  TriangleMesh mesh;
  glm::vec3 h = 0.5f * size;
  glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
  // Each face: origin, edge_u, edge_v with cross(edge_v, edge_u) pointing outwards.
  append_grid(mesh, {-h.x, h.y, -h.z}, x, z, subdivisions);   // +y
  append_grid(mesh, {-h.x, -h.y, h.z}, x, -z, subdivisions);  // -y
  append_grid(mesh, {h.x, -h.y, -h.z}, z, y, subdivisions);   // +x
  append_grid(mesh, {-h.x, -h.y, h.z}, -z, y, subdivisions);  // -x
  append_grid(mesh, {h.x, -h.y, h.z}, -x, y, subdivisions);   // +z
  append_grid(mesh, {-h.x, -h.y, -h.z}, x, y, subdivisions);  // -z
  return mesh;
}

}  // namespace mapray
