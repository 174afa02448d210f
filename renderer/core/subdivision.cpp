#include "renderer/core/subdivision.h"

#include <memory>
#include <stdexcept>
#include <string>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace mapray {

namespace {

using namespace OpenSubdiv;

// The vertex type PrimvarRefiner interpolates: a position, combined with weights.
struct Point {
  glm::vec3 p{0.0f};
  void Clear(void* = nullptr) { p = glm::vec3(0.0f); }
  void AddWithWeight(const Point& source, float weight) { p += weight * source.p; }
};

void check_cage(const PolygonMesh& cage, SubdivisionScheme scheme, int level) {
  if (level < 0 || level > kMaxSubdivisionLevel) {
    throw std::invalid_argument("subdivide_uniform: level must be in 0.." +
                                std::to_string(kMaxSubdivisionLevel) + ", got " +
                                std::to_string(level));
  }
  size_t listed = 0;
  for (size_t f = 0; f < cage.face_sizes.size(); ++f) {
    const int size = cage.face_sizes[f];
    if (size < 3) {
      throw std::invalid_argument("subdivide_uniform: face " + std::to_string(f) + " has " +
                                  std::to_string(size) + " vertices, fewer than three");
    }
    if (scheme == SubdivisionScheme::kLoop && size != 3) {
      throw std::invalid_argument("subdivide_uniform: Loop subdivision takes triangles; face " +
                                  std::to_string(f) + " has " + std::to_string(size) + " vertices");
    }
    listed += size_t(size);
  }
  if (listed != cage.face_vertices.size()) {
    throw std::invalid_argument("subdivide_uniform: the face sizes add up to " +
                                std::to_string(listed) + " vertex indices, but " +
                                std::to_string(cage.face_vertices.size()) + " are listed");
  }
  for (int v : cage.face_vertices) {
    if (v < 0 || size_t(v) >= cage.positions.size()) {
      throw std::invalid_argument("subdivide_uniform: vertex index " + std::to_string(v) +
                                  " is out of range (" + std::to_string(cage.positions.size()) +
                                  " vertices)");
    }
  }
}

}  // namespace

SubdivisionResult subdivide_uniform(const PolygonMesh& cage, SubdivisionScheme scheme, int level) {
  check_cage(cage, scheme, level);
  SubdivisionResult result;
  if (cage.face_sizes.empty()) return result;

  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(cage.positions.size());
  descriptor.numFaces = static_cast<int>(cage.face_sizes.size());
  descriptor.numVertsPerFace = cage.face_sizes.data();
  descriptor.vertIndicesPerFace = cage.face_vertices.data();

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  const Sdc::SchemeType type =
      scheme == SubdivisionScheme::kLoop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(descriptor, Factory::Options(type, sdc)));
  if (!refiner) throw std::invalid_argument("subdivide_uniform: OpenSubdiv rejected the cage");

  Far::TopologyRefiner::UniformOptions options(level);
  options.fullTopologyInLastLevel = true;
  refiner->RefineUniform(options);

  // Every level's vertices, one level after another, starting with the cage's.
  std::vector<Point> points(size_t(refiner->GetNumVerticesTotal()));
  for (size_t v = 0; v < cage.positions.size(); ++v) points[v].p = cage.positions[v];
  Far::PrimvarRefiner primvars(*refiner);
  Point* source = points.data();
  for (int l = 1; l <= level; ++l) {
    Point* destination = source + refiner->GetLevel(l - 1).GetNumVertices();
    primvars.Interpolate(l, source, destination);
    source = destination;
  }

  const Far::TopologyLevel& last = refiner->GetLevel(level);
  const int vertex_count = last.GetNumVertices();
  std::vector<Point> limit(static_cast<size_t>(vertex_count));
  Point* limit_out = limit.data();  // Limit() takes its destination by reference
  primvars.Limit(source, limit_out);

  PolygonMesh& mesh = result.mesh;
  mesh.positions.resize(size_t(vertex_count));
  result.limit_positions.resize(size_t(vertex_count));
  for (int v = 0; v < vertex_count; ++v) {
    mesh.positions[v] = source[v].p;
    result.limit_positions[v] = limit[v].p;
  }
  mesh.face_sizes.reserve(size_t(last.GetNumFaces()));
  mesh.face_vertices.reserve(size_t(last.GetNumFaceVertices()));
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray face = last.GetFaceVertices(f);
    mesh.face_sizes.push_back(face.size());
    for (int i = 0; i < face.size(); ++i) mesh.face_vertices.push_back(face[i]);
  }
  return result;
}

TriangleMesh triangulate(const PolygonMesh& mesh) {
  TriangleMesh out;
  out.positions = mesh.positions;
  size_t first = 0;
  for (int size : mesh.face_sizes) {
    for (int i = 1; i + 1 < size; ++i) {
      out.triangles.emplace_back(mesh.face_vertices[first], mesh.face_vertices[first + i],
                                 mesh.face_vertices[first + i + 1]);
    }
    first += size_t(size);
  }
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
