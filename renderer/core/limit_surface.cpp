// The limit surface through OpenSubdiv's patch table; see limit_surface.h.
#include "renderer/core/limit_surface.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>

#include "renderer/core/subdivision_topology.h"

namespace mapray {

using namespace OpenSubdiv;

namespace {

using Point = Primvar<glm::vec3>;
using Uv = Primvar<glm::vec2>;

// The most control points a patch has: a Gregory quad's 20 (Loop's box splines have 12,
// Gregory triangles 18, bicubic B-splines 16).
constexpr int kMaxPatchPoints = 20;

void check_faces_whole(const PolygonMesh& cage, SubdivisionScheme scheme) {
  if (scheme == SubdivisionScheme::kLoop) return;  // check_cage: all triangles
  for (size_t f = 0; f < cage.face_sizes.size(); ++f) {
    if (cage.face_sizes[f] == 4) continue;
    throw std::invalid_argument("LimitSurface: Catmull-Clark evaluates quads; face " +
                                std::to_string(f) + " has " + std::to_string(cage.face_sizes[f]) +
                                " vertices");
  }
}

}  // namespace

struct LimitSurface::Patches {
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::unique_ptr<Far::PatchTable> table;
  std::unique_ptr<Far::PatchMap> map;
  std::vector<Point> points;     // every level's vertices, then the local points
  std::vector<Uv> uvs;           // the same for the uv channel (empty without uv)
  std::vector<glm::vec3> faces;  // each cage face's unit normal, for a vanishing one

  const Far::PatchTable::PatchHandle& find(int face, glm::vec2 param) const {
    if (face < 0 || size_t(face) >= faces.size())
      throw std::out_of_range("LimitSurface: face " + std::to_string(face) + " out of range");
    const Far::PatchTable::PatchHandle* handle = map->FindPatch(face, param.x, param.y);
    if (!handle)
      throw std::logic_error("LimitSurface: no patch under face " + std::to_string(face));
    return *handle;
  }

  glm::vec2 uv_at(const Far::PatchTable::PatchHandle& handle, glm::vec2 param) const {
    if (uvs.empty()) return glm::vec2(0.0f);
    float w[kMaxPatchPoints];
    table->EvaluateBasisFaceVarying(handle, param.x, param.y, w);
    const Far::ConstIndexArray values = table->GetPatchFVarValues(handle);
    glm::vec2 uv(0.0f);
    for (int i = 0; i < values.size(); ++i) uv += w[i] * uvs[size_t(values[i])].p;
    return uv;
  }
};

LimitSurface::LimitSurface(const PolygonMesh& cage, SubdivisionScheme scheme)
    : patches_(std::make_unique<Patches>()) {
  check_cage(cage, scheme, "LimitSurface");
  check_faces_whole(cage, scheme);
  Patches& p = *patches_;
  size_t first = 0;
  for (int size : cage.face_sizes) {
    const glm::vec3& a = cage.positions[cage.face_vertices[first]];
    const glm::vec3 n = glm::cross(cage.positions[cage.face_vertices[first + 1]] - a,
                                   cage.positions[cage.face_vertices[first + 2]] - a);
    const float length = glm::length(n);
    p.faces.push_back(length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f));
    first += size_t(size);
  }
  if (cage.face_sizes.empty()) return;
  const bool has_uv = !cage.face_uvs.empty();

  p.refiner = cage_refiner(cage, scheme);
  Far::PatchTableFactory::Options options(kIsolationLevel);
  options.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  options.useInfSharpPatch = true;
  options.generateFVarTables = has_uv;
  options.generateFVarLegacyLinearPatches = false;  // uv as smooth as the positions
  p.refiner->RefineAdaptive(options.GetRefineAdaptiveOptions());
  p.table.reset(Far::PatchTableFactory::Create(*p.refiner, options));
  p.map = std::make_unique<Far::PatchMap>(*p.table);

  const Far::TopologyRefiner& refiner = *p.refiner;
  const Far::PrimvarRefiner primvars(refiner);
  const size_t vertices = size_t(refiner.GetNumVerticesTotal());
  p.points.resize(vertices + size_t(p.table->GetNumLocalPoints()));
  for (size_t v = 0; v < cage.positions.size(); ++v) p.points[v].p = cage.positions[v];
  refine_levels(
      p.points, refiner.GetMaxLevel(), [&](int l) { return refiner.GetLevel(l).GetNumVertices(); },
      [&](int l, Point* from, Point* to) { primvars.Interpolate(l, from, to); });
  p.table->ComputeLocalPointValues(p.points.data(), p.points.data() + vertices);
  if (!has_uv) return;
  const size_t values = size_t(refiner.GetNumFVarValuesTotal());
  p.uvs.resize(values + size_t(p.table->GetNumLocalPointsFaceVarying()));
  for (size_t t = 0; t < cage.uvs.size(); ++t) p.uvs[t].p = cage.uvs[t];
  refine_levels(
      p.uvs, refiner.GetMaxLevel(), [&](int l) { return refiner.GetLevel(l).GetNumFVarValues(); },
      [&](int l, Uv* from, Uv* to) { primvars.InterpolateFaceVarying(l, from, to); });
  p.table->ComputeLocalPointValuesFaceVarying(p.uvs.data(), p.uvs.data() + values);
}

LimitSurface::~LimitSurface() = default;

LimitPoint LimitSurface::evaluate(int face, glm::vec2 param) const {
  const Patches& p = *patches_;
  const Far::PatchTable::PatchHandle& handle = p.find(face, param);
  float w[kMaxPatchPoints], wu[kMaxPatchPoints], wv[kMaxPatchPoints];
  p.table->EvaluateBasis(handle, param.x, param.y, w, wu, wv);
  const Far::ConstIndexArray points = p.table->GetPatchVertices(handle);
  LimitPoint out;
  glm::vec3 du(0.0f), dv(0.0f);
  for (int i = 0; i < points.size(); ++i) {
    const glm::vec3& cv = p.points[size_t(points[i])].p;
    out.position += w[i] * cv;
    du += wu[i] * cv;
    dv += wv[i] * cv;
  }
  const glm::vec3 n = glm::cross(du, dv);
  const float length = glm::length(n);
  out.normal = length > 0.0f && std::isfinite(length) ? n / length : p.faces[size_t(face)];
  out.uv = p.uv_at(handle, param);
  return out;
}

glm::vec2 LimitSurface::uv(int face, glm::vec2 param) const {
  return patches_->uv_at(patches_->find(face, param), param);
}

}  // namespace mapray
