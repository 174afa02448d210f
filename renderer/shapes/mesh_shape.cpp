#include "renderer/shapes/mesh_shape.h"

#include <cmath>
#include <utility>

#include "renderer/core/plane_basis.h"

namespace mapray {

namespace {

// dp/du and dp/dv of a triangle from its edges and their uv deltas (pbrt's construction);
// a frame around the normal where the uvs are degenerate.
void uv_tangents(const glm::vec3& e1, const glm::vec3& e2, const glm::vec2& duv1,
                 const glm::vec2& duv2, const glm::vec3& n, glm::vec3& dpdu, glm::vec3& dpdv) {
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;
  if (std::abs(det) > 1e-12f && std::isfinite(det)) {
    const float inv = 1.0f / det;
    dpdu = (duv2.y * e1 - duv1.y * e2) * inv;
    dpdv = (duv1.x * e2 - duv2.x * e1) * inv;
    if (all_finite(dpdu) && all_finite(dpdv)) return;
  }
  dpdu = glm::normalize(glm::cross(axis_not_parallel_to(n), n));
  dpdv = glm::cross(n, dpdu);
}

// The hit triangle where fill_one reads vertex data: its vertices, the hit's barycentrics
// (b1, b2), its edges from vertex 0, and the barycentric change across the footprint.
struct TrianglePoint {
  glm::uvec3 tri;
  float b1, b2;
  glm::vec3 e1, e2;
  glm::vec2 bx{0.0f}, by{0.0f};  // zero without a footprint
};

// Sets hit.position from the vertices (the barycentric point, not the ray's).
TrianglePoint triangle_point(const TriangleMesh& mesh, const HitRecord& record, bool footprint,
                             SurfaceHit& hit) {
  TrianglePoint at;
  at.tri = mesh.triangles[record.prim_id];
  at.b1 = record.u, at.b2 = record.v;
  const glm::vec3& p0 = mesh.positions[at.tri.x];
  at.e1 = mesh.positions[at.tri.y] - p0, at.e2 = mesh.positions[at.tri.z] - p0;
  hit.position = p0 + at.b1 * at.e1 + at.b2 * at.e2;
  if (footprint) {
    PlaneBasis edges(at.e1, at.e2);
    at.bx = edges.coordinates(hit.dp.dp_dx);
    at.by = edges.coordinates(hit.dp.dp_dy);
  }
  return at;
}

// The vertex normals' differences along the edges and the factor that turns a change of the
// interpolated normal into one of the unit shading normal (zero: flat, or a vanishing normal).
struct NormalChange {
  glm::vec3 dn1{0.0f}, dn2{0.0f};
  glm::vec3 scale{0.0f};
};

// The interpolated vertex normal as the shading normal, on the ray's side, with its change
// across the footprint.
NormalChange smooth_normal(const TriangleMesh& mesh, const TrianglePoint& at, bool footprint,
                           SurfaceHit& hit) {
  NormalChange change;
  const glm::vec3& n0 = mesh.normals[at.tri.x];
  change.dn1 = mesh.normals[at.tri.y] - n0, change.dn2 = mesh.normals[at.tri.z] - n0;
  glm::vec3 n = n0 + at.b1 * change.dn1 + at.b2 * change.dn2;
  float length = glm::length(n);
  if (length > 1e-12f) {
    glm::vec3 unit = n / length;
    // Keep the interpolated normal on the side the ray came from.
    float shading_side = glm::dot(unit, hit.geometric_normal) < 0.0f ? -1.0f : 1.0f;
    hit.shading_normal = shading_side * unit;
    // d(n/|n|) = (dn - (n.dn) n) / |n|
    auto derive = [&](const glm::vec2& b) {
      glm::vec3 dn = b.x * change.dn1 + b.y * change.dn2;
      return shading_side * (dn - glm::dot(unit, dn) * unit) / length;
    };
    if (footprint) {
      hit.dn_dx = derive(at.bx);
      hit.dn_dy = derive(at.by);
    }
    change.scale = glm::vec3(shading_side / length);
  }
  return change;
}

// The uv deltas along the edges (for tangents) and, with fill_uv, the hit's uv and its change
// across the footprint.
void interpolate_uv(const TriangleMesh& mesh, const TrianglePoint& at, bool fill_uv,
                    SurfaceHit& hit, glm::vec2& duv1, glm::vec2& duv2) {
  const glm::vec2& uv0 = mesh.uvs[at.tri.x];
  duv1 = mesh.uvs[at.tri.y] - uv0, duv2 = mesh.uvs[at.tri.z] - uv0;
  if (fill_uv) {
    hit.uv = uv0 + at.b1 * duv1 + at.b2 * duv2;
    hit.duv_dx = at.bx.x * duv1 + at.bx.y * duv2;
    hit.duv_dy = at.by.x * duv1 + at.by.y * duv2;
  }
}

// dp/du, dp/dv, and the shading normal's change along u and v: the barycentric change along
// them, through the vertex normals' differences (zero on flat-faced meshes).
void fill_tangents(const TrianglePoint& at, const glm::vec2& duv1, const glm::vec2& duv2,
                   const NormalChange& normal_change, SurfaceHit& hit) {
  uv_tangents(at.e1, at.e2, duv1, duv2, hit.geometric_normal, hit.dpdu, hit.dpdv);
  const PlaneBasis edges(at.e1, at.e2);
  const glm::vec3 unit = hit.shading_normal;
  auto derive = [&](const glm::vec3& dp) {
    const glm::vec2 b = edges.coordinates(dp);
    const glm::vec3 dn = b.x * normal_change.dn1 + b.y * normal_change.dn2;
    return normal_change.scale * (dn - glm::dot(unit, dn) * unit);
  };
  hit.dndu = derive(hit.dpdu);
  hit.dndv = derive(hit.dpdv);
}

}  // namespace

MeshShape::MeshShape(std::string object, const glm::mat4& world_from_object, TriangleMesh mesh)
    : Shape(std::move(object), world_from_object) {
  // Embree reads vertices with 16-byte loads, so the array must stay readable 4 bytes past
  // its last vertex: keep spare capacity behind it.
  if (mesh.positions.capacity() < mesh.positions.size() + 1) {
    std::vector<glm::vec3> padded;
    padded.reserve(mesh.positions.size() + 1);
    padded.assign(mesh.positions.begin(), mesh.positions.end());
    mesh.positions = std::move(padded);
  }
  mesh_ = std::make_shared<const TriangleMesh>(std::move(mesh));
}

unsigned MeshShape::add_to(EmbreeScene& scene) const {
  return scene.add_shared_triangles(*mesh_);
}

void MeshShape::fill(std::span<const TracedRay> rays, HitFields fields,
                     std::span<SurfaceHit> hits) const {
  for (size_t i = 0; i < rays.size(); ++i) fill_one(rays[i], fields, hits[i]);
}

void MeshShape::fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const {
  const Ray& ray = traced.ray;
  const HitRecord& record = traced.record;
  hit.shape = this;
  hit.t = record.t;
  // Embree's geometric normal and the ray give the point without touching the mesh arrays;
  // vertex data (cache misses on big meshes) are read only for smooth normals or textures.
  glm::vec3 ng = record.geometric_normal;
  float ng_length = glm::length(ng);
  ng = ng_length > 0.0f ? ng / ng_length : -ray.direction;
  float side = glm::dot(ng, ray.direction) > 0.0f ? -1.0f : 1.0f;
  hit.geometric_normal = hit.shading_normal = side * ng;
  const bool footprint = traced.diff.valid || traced.cone.valid;
  if (footprint) hit.dp = hit_footprint(traced, record.t, ng);
  const TriangleMesh& mesh = *mesh_;
  const bool smooth = !mesh.normals.empty();
  const bool uvs = (fields & kHitUv) && !mesh.uvs.empty();
  const bool tangents = (fields & kHitTangents) != 0;
  if (!smooth && !uvs && !tangents) {
    hit.position = ray.origin + record.t * ray.direction;
    fill_object_point(fields, hit);
    return;
  }
  const TrianglePoint at = triangle_point(mesh, record, footprint, hit);
  fill_object_point(fields, hit);
  const NormalChange normal_change =
      smooth ? smooth_normal(mesh, at, footprint, hit) : NormalChange{};
  glm::vec2 duv1(0.0f), duv2(0.0f);
  if (!mesh.uvs.empty() && (uvs || tangents)) interpolate_uv(mesh, at, uvs, hit, duv1, duv2);
  if (!tangents) return;
  fill_tangents(at, duv1, duv2, normal_change, hit);
  hit.front_face = glm::dot(glm::cross(at.e1, at.e2), ray.direction) < 0.0f;
  if (mesh.tangents.empty()) return;
  const glm::vec4& t0 = mesh.tangents[at.tri.x];
  const glm::vec3 t = glm::vec3(t0) + at.b1 * glm::vec3(mesh.tangents[at.tri.y] - t0) +
                      at.b2 * glm::vec3(mesh.tangents[at.tri.z] - t0);
  hit.tangent = glm::vec4(t, t0.w);
}

}  // namespace mapray
