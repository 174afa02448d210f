// A triangle mesh refined by OpenSubdiv and displaced along its limit normals; see
// displaced_mesh.h.
#include "renderer/shapes/displaced_mesh.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <utility>

#include "renderer/core/limit_surface.h"
#include "renderer/core/stopwatch.h"

namespace mapray {

namespace {

std::string format_point(const glm::vec3& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
}

// The welded vertex of each position, and the welded positions: points closer than a millionth
// of the mesh's extent are one (the built-in box computes a shared edge's points once per face,
// a glTF file may round them differently). A spatial hash of cells that size finds them.
std::vector<int> weld_positions(const std::vector<glm::vec3>& positions,
                                std::vector<glm::vec3>& welded) {
  glm::vec3 lower(INFINITY), upper(-INFINITY);
  for (const glm::vec3& p : positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw DisplacementError("its mesh has a vertex that is not finite");
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  const glm::vec3 extent = upper - lower;
  const float tolerance = std::max(1e-6f * std::max({extent.x, extent.y, extent.z}), 1e-30f);
  using Cell = std::tuple<int64_t, int64_t, int64_t>;
  auto cell_of = [&](const glm::vec3& p) {
    const glm::vec3 c = glm::floor((p - lower) / tolerance);
    return Cell{int64_t(c.x), int64_t(c.y), int64_t(c.z)};
  };
  std::map<Cell, std::vector<int>> cells;
  std::vector<int> vertex_of(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3& p = positions[v];
    const auto [cx, cy, cz] = cell_of(p);
    int found = -1;
    for (int64_t dx = -1; dx <= 1 && found < 0; ++dx)
      for (int64_t dy = -1; dy <= 1 && found < 0; ++dy)
        for (int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto near = cells.find({cx + dx, cy + dy, cz + dz});
          if (near == cells.end()) continue;
          for (int w : near->second)
            if (glm::all(glm::lessThanEqual(glm::abs(welded[w] - p), glm::vec3(tolerance))))
              found = w;
        }
    if (found < 0) {
      found = static_cast<int>(welded.size());
      welded.push_back(p);
      cells[{cx, cy, cz}].push_back(found);
    }
    vertex_of[v] = found;
  }
  return vertex_of;
}

// Every directed edge of the cage (a, b: a face runs from a to b) with its face's unit normal.
using DirectedEdges = std::map<std::pair<int, int>, glm::vec3>;

// The cage's directed edges, refusing a cage that is not a 2-manifold: each undirected edge
// must bound at most two faces, and two faces that share one must run along it in opposite
// directions, so one direction seen twice means a third face, or two faces wound the same way.
DirectedEdges manifold_edges(const PolygonMesh& cage) {
  DirectedEdges edges;
  size_t first = 0;
  for (int size : cage.face_sizes) {
    const glm::vec3& p0 = cage.positions[cage.face_vertices[first]];
    const glm::vec3 n =
        glm::normalize(glm::cross(cage.positions[cage.face_vertices[first + 1]] - p0,
                                  cage.positions[cage.face_vertices[first + 2]] - p0));
    for (int i = 0; i < size; ++i) {
      const int a = cage.face_vertices[first + i];
      const int b = cage.face_vertices[first + (i + 1) % size];
      if (!edges.emplace(std::make_pair(a, b), n).second) {
        throw DisplacementError(
            "its mesh is not a 2-manifold: the edge from " + format_point(cage.positions[a]) +
            " to " + format_point(cage.positions[b]) +
            " is shared by more than two faces or by two faces wound the same way");
      }
    }
    first += size_t(size);
  }
  return edges;
}

// The boundary's vertices where it turns (or where more than one boundary passes): kept as
// sharp corners, so that a plane's cage keeps its square outline at the limit.
std::vector<int> turning_boundary_vertices(const PolygonMesh& cage, const DirectedEdges& edges) {
  std::map<int, std::vector<int>> neighbours;  // boundary vertex -> its boundary neighbours
  for (const auto& [edge, normal] : edges) {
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

// The edges where the two faces' normals part by more than `crease_angle` radians.
std::vector<std::pair<int, int>> folded_edges(const DirectedEdges& edges, float crease_angle) {
  std::vector<std::pair<int, int>> creases;
  const float cos_limit = std::cos(crease_angle);
  for (const auto& [edge, n] : edges) {
    if (edge.first > edge.second) continue;  // each undirected edge once
    auto other = edges.find({edge.second, edge.first});
    if (other == edges.end()) continue;  // a boundary: kept by the boundary rules
    if (glm::dot(n, other->second) < cos_limit) creases.push_back(edge);
  }
  return creases;
}

// The refined vertex of each uv value (a value belongs to one vertex).
std::vector<int> vertex_of_uv(const PolygonMesh& mesh) {
  std::vector<int> vertex(mesh.uvs.size(), 0);
  for (size_t i = 0; i < mesh.face_uvs.size(); ++i)
    vertex[mesh.face_uvs[i]] = mesh.face_vertices[i];
  return vertex;
}

glm::vec3 triangle_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::cross(b - a, c - a);
}

// The displaced faces' normals, area-weighted, summed per refined vertex (so that the two
// sides of a uv seam agree) and set on each of its uv values. Returns how many faces turned
// over against the same face on the limit surface (folded).
size_t set_smooth_normals(const LimitTessellation& surface, TriangleMesh& mesh) {
  const std::vector<glm::vec3>& limit = surface.positions;
  const std::vector<int>& vertex = surface.point_of;
  size_t folded = 0;
  std::vector<glm::vec3> summed(limit.size(), glm::vec3(0.0f));
  for (const glm::uvec3& tri : mesh.triangles) {
    const glm::vec3 n =
        triangle_normal(mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
    const glm::vec3 before =
        triangle_normal(limit[vertex[tri.x]], limit[vertex[tri.y]], limit[vertex[tri.z]]);
    if (glm::dot(n, before) < 0.0f) ++folded;
    for (int k = 0; k < 3; ++k) summed[vertex[tri[k]]] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t t = 0; t < mesh.positions.size(); ++t) {
    const glm::vec3& n = summed[vertex[t]];
    const float length = glm::length(n);
    mesh.normals[t] = length > 0.0f ? n / length : surface.normals[vertex[t]];
  }
  return folded;
}

// The displacement at a uv: scale times the height, plus a bump map's (in a reference).
float height_at(const DisplacementMap& map, glm::vec2 uv, const glm::vec3& position) {
  const TextureQuery query =
      point_query(uv, position, glm::vec3(map.object_from_world * glm::vec4(position, 1.0f)));
  float h = map.scale * map.height->eval_scalar(query);
  if (map.bump_height) h += map.bump_scale * map.bump_height->eval_scalar(query);
  return h;
}

// The offset of each point: its height, averaged over the point's uv values where a uv seam
// gives it several (a sphere's pole, a cylinder's rims), so that the sides of a seam move
// together and no crack opens.
std::vector<float> point_heights(const LimitTessellation& surface, const DisplacementMap& map) {
  std::vector<float> sum(surface.positions.size(), 0.0f);
  std::vector<int> count(sum.size(), 0);
  for (size_t t = 0; t < surface.uvs.size(); ++t) {
    const size_t point = size_t(surface.point_of[t]);
    const float h = height_at(map, surface.uvs[t], surface.positions[point]);
    if (!std::isfinite(h)) {
      throw DisplacementError("its height texture is not finite at uv (" +
                              std::to_string(surface.uvs[t].x) + ", " +
                              std::to_string(surface.uvs[t].y) + ")");
    }
    sum[point] += h;
    ++count[point];
  }
  for (size_t v = 0; v < sum.size(); ++v)
    if (count[v] > 1) sum[v] /= static_cast<float>(count[v]);
  return sum;
}

// Refuses a level whose mesh would not fit: Loop splits each triangle in four per level,
// Catmull-Clark makes three quads (six triangles) of it first.
void check_refined_size(const PolygonMesh& cage, const DisplacementMap& map) {
  double triangles = 0.0;
  for (int size : cage.face_sizes) triangles += refined_face_triangles(size, map.scheme, map.level);
  if (triangles <= double(kMaxDisplacedTriangles)) return;
  throw DisplacementError("level " + std::to_string(map.level) + " would make " +
                          std::to_string(static_cast<uint64_t>(triangles)) + " triangles of its " +
                          std::to_string(cage.face_count()) + " cage faces, more than " +
                          std::to_string(kMaxDisplacedTriangles) + ": lower 'level'");
}

// Uniform refinement in the adaptive tessellation's form: each refined vertex a point, each of
// its uv values a vertex, fans over the refined faces' uv corners (Loop's faces are
// triangles, Catmull-Clark's quads).
LimitTessellation uniform_tessellation(const PolygonMesh& cage, const DisplacementMap& map) {
  check_refined_size(cage, map);
  SubdivisionResult refined = subdivide_uniform(cage, map.scheme, map.level);
  LimitTessellation surface;
  surface.point_of = vertex_of_uv(refined.mesh);
  surface.triangles = fan_triangles(refined.mesh.face_sizes, refined.mesh.face_uvs);
  surface.positions = std::move(refined.limit_positions);
  surface.normals = std::move(refined.limit_normals);
  surface.uvs = std::move(refined.limit_uvs);
  surface.unit_level = map.level;
  return surface;
}

// Adaptive refinement to map.max_edge_pixels, or coarser to fit (`met` says how coarse).
LimitTessellation adaptive_tessellation(const PolygonMesh& cage, const DisplacementMap& map,
                                        const Camera* camera, float& met) {
  if (!camera) throw std::invalid_argument("displace: max_edge_pixels needs a camera");
  // Catmull-Clark's limit surface is evaluated on quads: a cage with other faces is refined
  // once first (the same surface, one level deeper).
  const bool catmull_clark = map.scheme == SubdivisionScheme::kCatmullClark;
  const PolygonMesh quads = catmull_clark ? catmull_clark_quads(cage) : PolygonMesh{};
  const PolygonMesh& units_cage = catmull_clark ? quads : cage;
  const LimitSurface surface(units_cage, map.scheme);
  AdaptiveRule rule;
  if (catmull_clark && quads.face_count() != cage.face_count()) --rule.max_level;
  rule.max_edge_pixels = map.max_edge_pixels;
  rule.flat_stretch = map.flat_stretch;
  rule.max_triangles = map.max_triangles;
  for (;;) {
    try {
      LimitTessellation tessellation = tessellate_adaptive(
          units_cage, surface,
          [&](glm::vec2 uv, const glm::vec3& position) { return height_at(map, uv, position); },
          *camera, rule);
      met = rule.max_edge_pixels;
      return tessellation;
    } catch (const TooManyTriangles& e) {
      // Triangles fall with the square of E: the next try aims just under the cap, at least a
      // quarter coarser. 1e6 pixels is coarser than any cage.
      if (!map.coarsen_to_fit || rule.max_edge_pixels > 1e6f)
        throw DisplacementError(std::string(e.what()) + ": raise 'max_edge_pixels'");
      const double ratio = e.triangles / double(rule.max_triangles);
      rule.max_edge_pixels *= std::max(1.25f, float(std::sqrt(ratio) * 1.05));
    } catch (const std::logic_error& e) {  // a face or patch OpenSubdiv did not make
      throw DisplacementError(std::string("the limit surface could not be evaluated: ") + e.what());
    }
  }
}

}  // namespace

double refined_face_triangles(int face_size, SubdivisionScheme scheme, int level) {
  const double per_level = std::ldexp(1.0, 2 * level);  // 4^level
  if (level == 0) return double(face_size - 2);         // its fan
  if (scheme == SubdivisionScheme::kLoop) return per_level;
  // Catmull-Clark: a quad makes 4^level quads; another face one quad a side first.
  return face_size == 4 ? 2.0 * per_level : 0.5 * double(face_size) * per_level;
}

double refined_triangles(size_t cage_triangles, SubdivisionScheme scheme, int level) {
  const double per_level = std::ldexp(1.0, 2 * level);  // 4^level
  if (scheme == SubdivisionScheme::kLoop || level == 0) return double(cage_triangles) * per_level;
  return double(cage_triangles) * 1.5 * per_level;  // 6 * 4^(level - 1)
}

namespace {

// The quad two triangles in a row make when the second runs back along one of the first's
// edges (their shared diagonal), corners counter-clockwise as theirs; none otherwise.
std::optional<std::array<unsigned, 4>> paired_quad(const glm::uvec3& first,
                                                   const glm::uvec3& second) {
  for (int k = 0; k < 3; ++k) {
    const unsigned a = first[k], b = first[(k + 1) % 3], c = first[(k + 2) % 3];
    for (int j = 0; j < 3; ++j) {
      // The second runs from b to a (the shared diagonal, reversed) and on to its own corner.
      if (second[j] != b || second[(j + 1) % 3] != a) continue;
      const unsigned d = second[(j + 2) % 3];
      if (d == a || d == b || d == c) return std::nullopt;
      return std::array<unsigned, 4>{b, c, a, d};
    }
  }
  return std::nullopt;
}

}  // namespace

bool pairs_into_quads(const TriangleMesh& mesh) {
  for (size_t t = 0; t + 1 < mesh.triangles.size(); t += 2)
    if (paired_quad(mesh.triangles[t], mesh.triangles[t + 1])) return true;
  return false;
}

PolygonMesh welded_cage(const TriangleMesh& mesh, float crease_angle, bool pair_quads) {
  if (mesh.uvs.size() != mesh.positions.size() || mesh.positions.empty()) {
    throw DisplacementError("displacement needs texture coordinates and its mesh has none");
  }
  PolygonMesh cage;
  const std::vector<int> vertex_of = weld_positions(mesh.positions, cage.positions);
  cage.uvs = mesh.uvs;
  // A face of corners that weld to distinct vertices (one with two corners at one point has
  // no area and no edges of its own: left out; real files have them).
  auto add_face = [&](std::span<const unsigned> corners) {
    for (size_t i = 0; i < corners.size(); ++i)
      for (size_t j = i + 1; j < corners.size(); ++j)
        if (vertex_of[corners[i]] == vertex_of[corners[j]]) return false;
    cage.face_sizes.push_back(static_cast<int>(corners.size()));
    for (unsigned corner : corners) {
      cage.face_vertices.push_back(vertex_of[corner]);
      cage.face_uvs.push_back(static_cast<int>(corner));
    }
    return true;
  };
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (pair_quads && t + 1 < mesh.triangles.size()) {
      const auto quad = paired_quad(mesh.triangles[t], mesh.triangles[t + 1]);
      if (quad && add_face(*quad)) {
        ++t;
        continue;
      }
    }
    const glm::uvec3& triangle = mesh.triangles[t];
    const std::array<unsigned, 3> corners{triangle.x, triangle.y, triangle.z};
    add_face(corners);
  }
  const DirectedEdges edges = manifold_edges(cage);
  cage.corners = turning_boundary_vertices(cage, edges);
  cage.creases = folded_edges(edges, crease_angle);
  return cage;
}

DisplacedMesh displace(const TriangleMesh& mesh, const DisplacementMap& map, const Camera* camera) {
  DisplacedMesh out;
  auto start = std::chrono::steady_clock::now();
  const PolygonMesh cage = welded_cage(mesh, map.crease_angle, map.pair_quads);
  out.cage_faces = cage.face_count();
  const LimitTessellation surface =
      map.max_edge_pixels > 0.0f ? adaptive_tessellation(cage, map, camera, out.max_edge_pixels)
                                 : uniform_tessellation(cage, map);
  out.refine_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const std::vector<float> heights = point_heights(surface, map);
  TriangleMesh& result = out.mesh;
  result.positions.resize(surface.uvs.size());
  result.uvs = surface.uvs;
  for (size_t t = 0; t < surface.uvs.size(); ++t) {
    const size_t p = size_t(surface.point_of[t]);
    result.positions[t] = surface.positions[p] + heights[p] * surface.normals[p];
  }
  result.triangles = surface.triangles;
  out.folded_triangles = set_smooth_normals(surface, result);
  // A normal map needs a tangent frame: the cage's tangents do not carry over to the refined
  // vertices, so the displaced surface's own are generated from its uv.
  if (!mesh.tangents.empty()) generate_tangents(result);
  if (map.keep_undisplaced) {
    out.undisplaced.triangles = result.triangles;
    out.undisplaced.uvs = result.uvs;
    for (size_t t = 0; t < surface.uvs.size(); ++t) {
      const size_t p = size_t(surface.point_of[t]);
      out.undisplaced.positions.push_back(surface.positions[p]);
      out.undisplaced.normals.push_back(surface.normals[p]);
    }
  }
  out.displace_s = seconds_since(start);
  return out;
}

}  // namespace mapray
