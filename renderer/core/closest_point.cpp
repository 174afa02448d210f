#include "renderer/core/closest_point.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mapray {

namespace {

struct Search {
  const TriangleMesh* mesh;
  glm::vec3 best{0.0f};
  float best_d2 = std::numeric_limits<float>::infinity();
};

bool visit(RTCPointQueryFunctionArguments* args) {
  Search& search = *static_cast<Search*>(args->userPtr);
  const glm::uvec3 t = search.mesh->triangles[args->primID];
  const std::vector<glm::vec3>& v = search.mesh->positions;
  const glm::vec3 p(args->query->x, args->query->y, args->query->z);
  const glm::vec3 q = closest_on_triangle(p, v[t.x], v[t.y], v[t.z]);
  const glm::vec3 d = q - p;
  const float d2 = glm::dot(d, d);
  if (!(d2 < search.best_d2)) return false;
  search.best_d2 = d2;
  search.best = q;
  args->query->radius = std::sqrt(d2);
  return true;
}

}  // namespace

glm::vec3 closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c) {
  // Which Voronoi region of the triangle p lies in: a vertex, an edge or the face.
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const glm::vec3 normal = glm::cross(ab, ac);
  if (!(glm::dot(normal, normal) > 0.0f)) {  // degenerate: the closest corner will do
    const float da = glm::length(p - a), db = glm::length(p - b), dc = glm::length(p - c);
    return da <= db && da <= dc ? a : (db <= dc ? b : c);
  }
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denominator = va + vb + vc;
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

ClosestPoint::ClosestPoint(const EmbreeDevice& device, std::shared_ptr<const TriangleMesh> mesh)
    : mesh_(std::move(mesh)) {
  if (!mesh_ || mesh_->triangles.empty())
    throw std::invalid_argument("ClosestPoint: the mesh has no triangles");
  scene_ = rtcNewScene(device.handle());
  // Embree-owned copies, padded as its SIMD loads require (the callback reads mesh_ itself).
  RTCGeometry geometry = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<glm::vec3*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              sizeof(glm::vec3), mesh_->positions.size()));
  auto* indices = static_cast<glm::uvec3*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              sizeof(glm::uvec3), mesh_->triangles.size()));
  try {
    device.check("allocating a closest-point query");
  } catch (...) {
    rtcReleaseGeometry(geometry);
    rtcReleaseScene(scene_);
    throw;
  }
  std::copy(mesh_->positions.begin(), mesh_->positions.end(), vertices);
  std::copy(mesh_->triangles.begin(), mesh_->triangles.end(), indices);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  try {
    device.check("building a closest-point query");
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

ClosestPoint::~ClosestPoint() {
  rtcReleaseScene(scene_);
}

glm::vec3 ClosestPoint::closest(const glm::vec3& p) const {
  RTCPointQuery query;
  query.x = p.x;
  query.y = p.y;
  query.z = p.z;
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  Search search{mesh_.get()};
  rtcPointQuery(scene_, &query, &context, visit, &search);
  return search.best;
}

}  // namespace mapray
