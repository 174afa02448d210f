#include "renderer/core/subdivision_topology.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace mapray {

using namespace OpenSubdiv;

void check_cage(const PolygonMesh& cage, SubdivisionScheme scheme, const char* caller) {
  const std::string who = std::string(caller) + ": ";
  size_t listed = 0;
  for (size_t f = 0; f < cage.face_sizes.size(); ++f) {
    const int size = cage.face_sizes[f];
    if (size < 3) {
      throw std::invalid_argument(who + "face " + std::to_string(f) + " has " +
                                  std::to_string(size) + " vertices, fewer than three");
    }
    if (scheme == SubdivisionScheme::kLoop && size != 3) {
      throw std::invalid_argument(who + "Loop subdivision takes triangles; face " +
                                  std::to_string(f) + " has " + std::to_string(size) + " vertices");
    }
    listed += size_t(size);
  }
  if (listed != cage.face_vertices.size()) {
    throw std::invalid_argument(who + "the face sizes add up to " + std::to_string(listed) +
                                " vertex indices, but " +
                                std::to_string(cage.face_vertices.size()) + " are listed");
  }
  for (int v : cage.face_vertices) {
    if (v < 0 || size_t(v) >= cage.positions.size()) {
      throw std::invalid_argument(who + "vertex index " + std::to_string(v) + " is out of range (" +
                                  std::to_string(cage.positions.size()) + " vertices)");
    }
  }
  auto check_vertex = [&](int v, const char* what) {
    if (v < 0 || size_t(v) >= cage.positions.size()) {
      throw std::invalid_argument(std::string(who + "") + what + " vertex " + std::to_string(v) +
                                  " is out of range");
    }
  };
  for (int v : cage.corners) check_vertex(v, "corner");
  for (const auto& [a, b] : cage.creases) {
    check_vertex(a, "crease");
    check_vertex(b, "crease");
  }
  if (cage.face_uvs.empty()) return;
  if (cage.face_uvs.size() != cage.face_vertices.size()) {
    throw std::invalid_argument(who + "" + std::to_string(cage.face_uvs.size()) +
                                " uv indices for " + std::to_string(cage.face_vertices.size()) +
                                " face corners");
  }
  for (int t : cage.face_uvs) {
    if (t < 0 || size_t(t) >= cage.uvs.size()) {
      throw std::invalid_argument(who + "uv index " + std::to_string(t) + " is out of range (" +
                                  std::to_string(cage.uvs.size()) + " uvs)");
    }
  }
}

std::unique_ptr<Far::TopologyRefiner> cage_refiner(const PolygonMesh& cage,
                                                   SubdivisionScheme scheme) {
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(cage.positions.size());
  descriptor.numFaces = static_cast<int>(cage.face_sizes.size());
  descriptor.numVertsPerFace = cage.face_sizes.data();
  descriptor.vertIndicesPerFace = cage.face_vertices.data();
  const std::vector<float> corner_sharpness(cage.corners.size(), Sdc::Crease::SHARPNESS_INFINITE);
  descriptor.numCorners = static_cast<int>(cage.corners.size());
  descriptor.cornerVertexIndices = cage.corners.data();
  descriptor.cornerWeights = corner_sharpness.data();
  std::vector<int> crease_pairs;
  for (const auto& [a, b] : cage.creases) crease_pairs.insert(crease_pairs.end(), {a, b});
  const std::vector<float> crease_sharpness(cage.creases.size(), Sdc::Crease::SHARPNESS_INFINITE);
  descriptor.numCreases = static_cast<int>(cage.creases.size());
  descriptor.creaseVertexIndexPairs = crease_pairs.data();
  descriptor.creaseWeights = crease_sharpness.data();
  Far::TopologyDescriptor::FVarChannel uv_channel;
  if (!cage.face_uvs.empty()) {
    uv_channel.numValues = static_cast<int>(cage.uvs.size());
    uv_channel.valueIndices = cage.face_uvs.data();
    descriptor.numFVarChannels = 1;
    descriptor.fvarChannels = &uv_channel;
  }

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  // The vertices' rules for uv too (corners of uv boundaries sharp), so that uv follows the
  // positions wherever the cage has no uv seam.
  sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  const Sdc::SchemeType type =
      scheme == SubdivisionScheme::kLoop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(descriptor, Factory::Options(type, sdc)));
  if (!refiner) throw std::invalid_argument("OpenSubdiv rejected the subdivision cage");
  return refiner;
}

}  // namespace mapray
