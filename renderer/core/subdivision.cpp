#include "renderer/core/subdivision.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include <opensubdiv/far/primvarRefiner.h>

#include "renderer/core/subdivision_topology.h"

namespace mapray {

namespace {

using namespace OpenSubdiv;
using Point = Primvar<glm::vec3>;
using Uv = Primvar<glm::vec2>;

// Unit normals from the limit tangents, turned to the side the refined faces wind around.
// On a crease or at a corner the tangents are one side's only (OpenSubdiv's masks there
// follow one span of faces), so the normal is the mean of all the faces around the vertex.
std::vector<glm::vec3> limit_normals(const Far::TopologyLevel& level, const PolygonMesh& mesh,
                                     const std::vector<Point>& du, const std::vector<Point>& dv,
                                     const std::vector<glm::vec3>& limit) {
  std::vector<glm::vec3> winding(mesh.positions.size(), glm::vec3(0.0f));
  size_t first = 0;
  for (int size : mesh.face_sizes) {
    const glm::vec3& p0 = limit[mesh.face_vertices[first]];
    for (int i = 1; i + 1 < size; ++i) {
      const glm::vec3 n = glm::cross(limit[mesh.face_vertices[first + i]] - p0,
                                     limit[mesh.face_vertices[first + i + 1]] - p0);
      for (int k : {0, i, i + 1}) winding[mesh.face_vertices[first + k]] += n;
    }
    first += size_t(size);
  }
  std::vector<glm::vec3> normals(limit.size(), glm::vec3(0.0f));
  for (size_t v = 0; v < limit.size(); ++v) {
    const Sdc::Crease::Rule rule = level.GetVertexRule(static_cast<Far::Index>(v));
    const bool sharp = rule == Sdc::Crease::RULE_CREASE || rule == Sdc::Crease::RULE_CORNER;
    glm::vec3 n = sharp ? winding[v] : glm::cross(du[v].p, dv[v].p);
    const float length = glm::length(n);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    n /= length;
    normals[v] = glm::dot(n, winding[v]) < 0.0f ? -n : n;
  }
  return normals;
}

// A refined level's faces into `mesh`: their sizes, vertices and (with_uv) uv indices.
void copy_faces(const Far::TopologyLevel& level, bool with_uv, PolygonMesh& mesh) {
  mesh.face_sizes.reserve(size_t(level.GetNumFaces()));
  mesh.face_vertices.reserve(size_t(level.GetNumFaceVertices()));
  for (int f = 0; f < level.GetNumFaces(); ++f) {
    const Far::ConstIndexArray face = level.GetFaceVertices(f);
    mesh.face_sizes.push_back(face.size());
    for (int i = 0; i < face.size(); ++i) mesh.face_vertices.push_back(face[i]);
    if (!with_uv) continue;
    const Far::ConstIndexArray values = level.GetFaceFVarValues(f);
    for (int i = 0; i < values.size(); ++i) mesh.face_uvs.push_back(values[i]);
  }
}

// The cage's face-varying uv carried down to the last level and onto the limit.
void refine_uvs(const Far::TopologyRefiner& refiner, const Far::PrimvarRefiner& primvars,
                const std::vector<glm::vec2>& cage_uvs, int level, SubdivisionResult& result) {
  std::vector<Uv> uvs(size_t(refiner.GetNumFVarValuesTotal()));
  for (size_t t = 0; t < cage_uvs.size(); ++t) uvs[t].p = cage_uvs[t];
  const Uv* refined = refine_levels(
      uvs, level, [&](int l) { return refiner.GetLevel(l).GetNumFVarValues(); },
      [&](int l, Uv* from, Uv* to) { primvars.InterpolateFaceVarying(l, from, to); });
  const size_t count = size_t(refiner.GetLevel(level).GetNumFVarValues());
  std::vector<Uv> limit(count);
  primvars.LimitFaceVarying(refined, limit);
  result.mesh.uvs.resize(count);
  result.limit_uvs.resize(count);
  for (size_t t = 0; t < count; ++t) {
    result.mesh.uvs[t] = refined[t].p;
    result.limit_uvs[t] = limit[t].p;
  }
}

}  // namespace

SubdivisionResult subdivide_uniform(const PolygonMesh& cage, SubdivisionScheme scheme, int level) {
  if (level < 0 || level > kMaxSubdivisionLevel) {
    throw std::invalid_argument("subdivide_uniform: level must be in 0.." +
                                std::to_string(kMaxSubdivisionLevel) + ", got " +
                                std::to_string(level));
  }
  check_cage(cage, scheme, "subdivide_uniform");
  SubdivisionResult result;
  if (cage.face_sizes.empty()) return result;
  const bool has_uv = !cage.face_uvs.empty();

  std::unique_ptr<Far::TopologyRefiner> refiner = cage_refiner(cage, scheme);
  Far::TopologyRefiner::UniformOptions options(level);
  options.fullTopologyInLastLevel = true;
  refiner->RefineUniform(options);
  Far::PrimvarRefiner primvars(*refiner);

  std::vector<Point> points(size_t(refiner->GetNumVerticesTotal()));
  for (size_t v = 0; v < cage.positions.size(); ++v) points[v].p = cage.positions[v];
  const Point* refined = refine_levels(
      points, level, [&](int l) { return refiner->GetLevel(l).GetNumVertices(); },
      [&](int l, Point* from, Point* to) { primvars.Interpolate(l, from, to); });

  const Far::TopologyLevel& last = refiner->GetLevel(level);
  const size_t vertex_count = size_t(last.GetNumVertices());
  std::vector<Point> limit(vertex_count), du(vertex_count), dv(vertex_count);
  primvars.Limit(refined, limit, du, dv);

  PolygonMesh& mesh = result.mesh;
  mesh.positions.resize(vertex_count);
  result.limit_positions.resize(vertex_count);
  for (size_t v = 0; v < vertex_count; ++v) {
    mesh.positions[v] = refined[v].p;
    result.limit_positions[v] = limit[v].p;
  }
  copy_faces(last, has_uv, mesh);
  result.limit_normals = limit_normals(last, mesh, du, dv, result.limit_positions);
  if (has_uv) refine_uvs(*refiner, primvars, cage.uvs, level, result);
  return result;
}

PolygonMesh catmull_clark_quads(const PolygonMesh& cage) {
  check_cage(cage, SubdivisionScheme::kCatmullClark, "catmull_clark_quads");
  if (std::all_of(cage.face_sizes.begin(), cage.face_sizes.end(), [](int n) { return n == 4; }))
    return cage;
  std::unique_ptr<Far::TopologyRefiner> refiner =
      cage_refiner(cage, SubdivisionScheme::kCatmullClark);
  Far::TopologyRefiner::UniformOptions options(1);
  options.fullTopologyInLastLevel = true;
  refiner->RefineUniform(options);
  const Far::PrimvarRefiner primvars(*refiner);
  const Far::TopologyLevel& level = refiner->GetLevel(1);

  PolygonMesh quads;
  std::vector<Point> points(size_t(refiner->GetNumVerticesTotal()));
  for (size_t v = 0; v < cage.positions.size(); ++v) points[v].p = cage.positions[v];
  Point* refined = points.data() + cage.positions.size();
  primvars.Interpolate(1, points.data(), refined);
  for (size_t v = cage.positions.size(); v < points.size(); ++v)
    quads.positions.push_back(points[v].p);
  const bool has_uv = !cage.face_uvs.empty();
  copy_faces(level, has_uv, quads);
  if (has_uv) {
    std::vector<Uv> uvs(size_t(refiner->GetNumFVarValuesTotal()));
    for (size_t t = 0; t < cage.uvs.size(); ++t) uvs[t].p = cage.uvs[t];
    Uv* refined_uvs = uvs.data() + cage.uvs.size();
    primvars.InterpolateFaceVarying(1, uvs.data(), refined_uvs);
    for (size_t t = cage.uvs.size(); t < uvs.size(); ++t) quads.uvs.push_back(uvs[t].p);
  }
  // An infinitely sharp edge's halves stay sharp, a corner stays a corner (the boundary's own
  // sharpness follows from the refined faces as it did from the cage's).
  for (int v = 0; v < level.GetNumVertices(); ++v)
    if (level.GetVertexSharpness(v) >= Sdc::Crease::SHARPNESS_INFINITE) quads.corners.push_back(v);
  for (int e = 0; e < level.GetNumEdges(); ++e) {
    if (level.IsEdgeBoundary(e) || level.GetEdgeSharpness(e) < Sdc::Crease::SHARPNESS_INFINITE)
      continue;
    const Far::ConstIndexArray ends = level.GetEdgeVertices(e);
    quads.creases.emplace_back(ends[0], ends[1]);
  }
  return quads;
}

std::vector<glm::uvec3> fan_triangles(const std::vector<int>& face_sizes,
                                      const std::vector<int>& corners) {
  std::vector<glm::uvec3> triangles;
  size_t first = 0;
  for (int size : face_sizes) {
    for (int i = 1; i + 1 < size; ++i)
      triangles.emplace_back(corners[first], corners[first + i], corners[first + i + 1]);
    first += size_t(size);
  }
  return triangles;
}

TriangleMesh triangulate(const PolygonMesh& mesh) {
  TriangleMesh out;
  out.positions = mesh.positions;
  out.triangles = fan_triangles(mesh.face_sizes, mesh.face_vertices);
  return out;
}

PolygonMesh box_cage(const glm::vec3& lower, const glm::vec3& upper) {
  PolygonMesh cage;
  for (int k = 0; k < 8; ++k) {  // bit 0: upper x, bit 1: upper y, bit 2: upper z
    cage.positions.emplace_back((k & 1) ? upper.x : lower.x, (k & 2) ? upper.y : lower.y,
                                (k & 4) ? upper.z : lower.z);
  }
  // Counter-clockwise seen from outside: -x, +x, -y, +y, -z, +z.
  cage.face_vertices = {0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6};
  cage.face_sizes.assign(6, 4);
  return cage;
}

}  // namespace mapray
