// A triangle mesh refined by OpenSubdiv and displaced along its limit normals; see
// displaced_mesh.h.
#include "renderer/shapes/displaced_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace mapray {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string format_point(const glm::vec3& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
}

// Each undirected edge must bound at most two faces, and two faces that share one must run
// along it in opposite directions.
void check_manifold(const PolygonMesh& cage) {
  std::map<std::pair<int, int>, int> directed;
  size_t first = 0;
  for (int size : cage.face_sizes) {
    for (int i = 0; i < size; ++i) {
      const int a = cage.face_vertices[first + i];
      const int b = cage.face_vertices[first + (i + 1) % size];
      if (a == b) throw DisplacementError("a face has two corners at one point (a degenerate face)");
      // Consistently wound faces run along a shared edge in opposite directions, so one
      // direction seen twice means a third face, or two faces wound the same way.
      if (++directed[{a, b}] > 1) {
        throw DisplacementError(
            "its mesh is not a 2-manifold: the edge from " + format_point(cage.positions[a]) +
            " to " + format_point(cage.positions[b]) +
            " is shared by more than two faces or by two faces wound the same way");
      }
    }
    first += size_t(size);
  }
}

// The boundary's vertices where it turns (or where more than one boundary passes): kept as
// sharp corners, so that a plane's cage keeps its square outline at the limit.
std::vector<int> turning_boundary_vertices(const PolygonMesh& cage) {
  std::map<std::pair<int, int>, bool> edges;  // directed edge -> seen
  size_t first = 0;
  for (int size : cage.face_sizes) {
    for (int i = 0; i < size; ++i)
      edges[{cage.face_vertices[first + i], cage.face_vertices[first + (i + 1) % size]}] = true;
    first += size_t(size);
  }
  std::map<int, std::vector<int>> neighbours;  // boundary vertex -> its boundary neighbours
  for (const auto& [edge, seen] : edges) {
    if (edges.count({edge.second, edge.first})) continue;
    neighbours[edge.first].push_back(edge.second);
    neighbours[edge.second].push_back(edge.first);
  }
  std::vector<int> corners;
  for (const auto& [v, around] : neighbours) {
    if (around.size() != 2) {
      corners.push_back(v);
      continue;
    }
    const glm::vec3 a = glm::normalize(cage.positions[v] - cage.positions[around[0]]);
    const glm::vec3 b = glm::normalize(cage.positions[around[1]] - cage.positions[v]);
    if (glm::dot(a, b) < 1.0f - 1e-6f) corners.push_back(v);  // not straight on
  }
  return corners;
}

// The refined vertex of each uv value (a value belongs to one vertex).
std::vector<int> vertex_of_uv(const PolygonMesh& mesh) {
  std::vector<int> vertex(mesh.uvs.size(), 0);
  for (size_t i = 0; i < mesh.face_uvs.size(); ++i) vertex[mesh.face_uvs[i]] = mesh.face_vertices[i];
  return vertex;
}

}  // namespace

int sub_pixel_level(const TriangleMesh& mesh, const Camera& camera) {
  const glm::vec3 eye = camera.frame().position;
  // The nearest an edge may be to the eye: a floor keeps an edge through the eye finite.
  auto distance_to = [&](const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? std::clamp(glm::dot(eye - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return std::max(glm::length(a + t * ab - eye), 1e-3f * std::sqrt(length2));
  };
  float pixels = 0.0f;  // the longest edge's projection
  for (const glm::uvec3& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& a = mesh.positions[tri[k]];
      const glm::vec3& b = mesh.positions[tri[(k + 1) % 3]];
      pixels = std::max(pixels, glm::length(b - a) / camera.pixel_size_at(distance_to(a, b)));
    }
  }
  int level = 0;
  size_t triangles = mesh.triangles.size();
  while (level < kMaxSubdivisionLevel && pixels >= kSubPixelEdge &&
         triangles * 4 <= kMaxSubPixelTriangles) {
    ++level;
    pixels *= 0.5f;
    triangles *= 4;
  }
  return level;
}

PolygonMesh welded_cage(const TriangleMesh& mesh) {
  if (mesh.uvs.size() != mesh.positions.size() || mesh.positions.empty()) {
    throw DisplacementError("displacement needs texture coordinates and its mesh has none");
  }
  PolygonMesh cage;
  std::map<std::tuple<float, float, float>, int> welded;
  std::vector<int> vertex_of(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3& p = mesh.positions[v];
    auto [at, added] = welded.try_emplace({p.x, p.y, p.z}, static_cast<int>(cage.positions.size()));
    if (added) cage.positions.push_back(p);
    vertex_of[v] = at->second;
  }
  cage.uvs = mesh.uvs;
  for (const glm::uvec3& triangle : mesh.triangles) {
    cage.face_sizes.push_back(3);
    for (int k = 0; k < 3; ++k) {
      cage.face_vertices.push_back(vertex_of[triangle[k]]);
      cage.face_uvs.push_back(static_cast<int>(triangle[k]));
    }
  }
  check_manifold(cage);
  cage.corners = turning_boundary_vertices(cage);
  return cage;
}

DisplacedMesh displace(const TriangleMesh& mesh, const DisplacementMap& map) {
  DisplacedMesh out;
  auto start = std::chrono::steady_clock::now();
  const PolygonMesh cage = welded_cage(mesh);
  out.cage_faces = cage.face_count();
  const SubdivisionResult refined = subdivide_uniform(cage, map.scheme, map.level);
  out.refine_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const PolygonMesh& faces = refined.mesh;
  const std::vector<int> vertex = vertex_of_uv(faces);
  TriangleMesh& result = out.mesh;
  result.positions.resize(faces.uvs.size());
  result.uvs = refined.limit_uvs;
  for (size_t t = 0; t < faces.uvs.size(); ++t) {
    TextureQuery query;
    query.uv = refined.limit_uvs[t];
    const float h = map.height->eval_scalar(query);
    if (!std::isfinite(h)) {
      throw DisplacementError("its height texture is not finite at uv (" +
                              std::to_string(query.uv.x) + ", " + std::to_string(query.uv.y) +
                              ")");
    }
    const int v = vertex[t];
    result.positions[t] = refined.limit_positions[v] + (map.scale * h) * refined.limit_normals[v];
  }
  // Fans over each refined face (Loop's are triangles, Catmull-Clark's quads).
  size_t first = 0;
  for (int size : faces.face_sizes) {
    for (int i = 1; i + 1 < size; ++i) {
      result.triangles.emplace_back(faces.face_uvs[first], faces.face_uvs[first + i],
                                    faces.face_uvs[first + i + 1]);
    }
    first += size_t(size);
  }
  // Smooth normals per welded vertex, so that the two sides of a uv seam agree.
  std::vector<glm::vec3> summed(refined.limit_positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& tri : result.triangles) {
    const glm::vec3 n = glm::cross(result.positions[tri.y] - result.positions[tri.x],
                                   result.positions[tri.z] - result.positions[tri.x]);
    const glm::vec3& limit_n = refined.limit_normals[vertex[tri.x]];
    if (glm::dot(n, limit_n) < 0.0f) ++out.folded_triangles;
    for (int k = 0; k < 3; ++k) summed[vertex[tri[k]]] += n;
  }
  result.normals.resize(result.positions.size());
  for (size_t t = 0; t < result.positions.size(); ++t) {
    const glm::vec3& n = summed[vertex[t]];
    const float length = glm::length(n);
    result.normals[t] = length > 0.0f ? n / length : refined.limit_normals[vertex[t]];
  }
  out.displace_s = seconds_since(start);
  return out;
}

}  // namespace mapray
