// Embree's displaced subdivision surfaces; see embree_subdivision.h.
#include "renderer/shapes/embree_subdivision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "renderer/core/errors.h"
#include "renderer/shapes/adaptive_tessellation.h"

namespace mapray {

namespace {

// An Embree-owned buffer of `count` items of `components` T each (Embree pads it as its SIMD
// loads require).
template <typename T>
T* new_buffer(RTCGeometry geometry, RTCBufferType type, unsigned slot, RTCFormat format,
              size_t count, size_t components = 1) {
  void* buffer =
      rtcSetNewGeometryBuffer(geometry, type, slot, format, sizeof(T) * components, count);
  if (!buffer) {
    throw RuntimeFailure("Embree refused a subdivision surface buffer (type " +
                         std::to_string(int(type)) + ", slot " + std::to_string(slot) + ")");
  }
  return static_cast<T*>(buffer);
}

// The vertex attribute slots: the texture uv (face-varying) and the displacement directions.
constexpr unsigned kUvSlot = 0, kDirectionSlot = 1;

glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

glm::vec2 texture_uv(RTCGeometry geometry, unsigned face, float u, float v) {
  glm::vec2 uv(0.0f);
  rtcInterpolate0(geometry, face, u, v, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, kUvSlot, &uv.x, 2);
  return uv;
}

// Each cage vertex's normal: its faces' normals weighted by their angles there (zero where
// they cancel).
std::vector<glm::vec3> cage_vertex_normals(const PolygonMesh& cage) {
  std::vector<glm::vec3> normals(cage.positions.size(), glm::vec3(0.0f));
  size_t first = 0;
  for (int size : cage.face_sizes) {
    const auto corner = [&](int k) {
      return size_t(cage.face_vertices[first + size_t((k + size) % size)]);
    };
    glm::vec3 face(0.0f);  // Newell's normal: any polygon, any winding
    for (int k = 0; k < size; ++k)
      face += glm::cross(cage.positions[corner(k)], cage.positions[corner(k + 1)]);
    face = unit_or(face, glm::vec3(0.0f));
    for (int k = 0; k < size; ++k) {
      const glm::vec3& p = cage.positions[corner(k)];
      const glm::vec3 a = unit_or(cage.positions[corner(k + 1)] - p, glm::vec3(0.0f));
      const glm::vec3 b = unit_or(cage.positions[corner(k - 1)] - p, glm::vec3(0.0f));
      normals[corner(k)] += std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f)) * face;
    }
    first += size_t(size);
  }
  for (glm::vec3& n : normals) n = unit_or(n, glm::vec3(0.0f));
  return normals;
}

// The direction a point is displaced along. Not Embree's Ng: its patches around
// extraordinary vertices (a pole's fan most of all) do not agree on the normal along the
// edges they share, so points displaced along Ng part there and the shell cracks (a pole's Ng
// may also be zero). The cage's vertex normals, subdivided over the vertex topology as Embree
// subdivides the positions, agree wherever the positions do. Ng (each patch's own) is only the
// fallback where the cage's normals cancel.
glm::vec3 displacement_direction(RTCGeometry geometry, const PatchPoint& at,
                                 const glm::vec3& ng) {
  glm::vec3 n(0.0f);
  rtcInterpolate0(geometry, at.face, at.u, at.v, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE,
                  kDirectionSlot, &n.x, 3);
  return unit_or(n, unit_or(ng, glm::vec3(0.0f)));
}

// Embree's callback while it tessellates: each point moved along its direction. A point on a
// patch's border is first put where every patch sharing it puts it (embree_patch_seams.h), so
// that the shell has no sliver there.
void displace_points(const RTCDisplacementFunctionNArguments* args) {
  const auto* shape = static_cast<const EmbreeSubdivisionShape*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    const PatchPoint at = shape->seams().canonical(args->primID, args->u[i], args->v[i]);
    glm::vec3 p(args->P_x[i], args->P_y[i], args->P_z[i]);
    if (at.shared)
      rtcInterpolate0(args->geometry, at.face, at.u, at.v, RTC_BUFFER_TYPE_VERTEX, 0, &p.x, 3);
    const glm::vec2 uv = texture_uv(args->geometry, at.face, at.u, at.v);
    const glm::vec3 n = displacement_direction(
        args->geometry, at, glm::vec3(args->Ng_x[i], args->Ng_y[i], args->Ng_z[i]));
    float h = shape->height_at(uv, p);
    if (!std::isfinite(h)) h = 0.0f;  // the callback cannot report an error: no displacement
    args->P_x[i] = p.x + h * n.x;
    args->P_y[i] = p.y + h * n.y;
    args->P_z[i] = p.z + h * n.z;
  }
}

// The cage's uv, on a topology of its own (uv seams are boundaries there), and its
// displacement directions, on the vertex topology (smooth across uv seams), as the vertex
// attributes in kUvSlot and kDirectionSlot. Four floats an item: Embree's loads read them all.
void add_vertex_attributes(RTCGeometry geometry, const PolygonMesh& cage) {
  rtcSetGeometryTopologyCount(geometry, 2);
  rtcSetGeometryVertexAttributeCount(geometry, 2);
  auto* uv_indices = new_buffer<unsigned>(geometry, RTC_BUFFER_TYPE_INDEX, 1, RTC_FORMAT_UINT,
                                          cage.face_vertices.size());
  std::copy(cage.face_uvs.begin(), cage.face_uvs.end(), uv_indices);
  rtcSetGeometrySubdivisionMode(geometry, 1, RTC_SUBDIVISION_MODE_PIN_CORNERS);
  rtcSetGeometryVertexAttributeTopology(geometry, kUvSlot, 1);
  auto* uvs = new_buffer<glm::vec4>(geometry, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, kUvSlot,
                                    RTC_FORMAT_FLOAT2, cage.uvs.size());
  for (size_t t = 0; t < cage.uvs.size(); ++t) uvs[t] = glm::vec4(cage.uvs[t], 0.0f, 0.0f);
  rtcSetGeometryVertexAttributeTopology(geometry, kDirectionSlot, 0);
  auto* directions = new_buffer<glm::vec4>(geometry, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE,
                                           kDirectionSlot, RTC_FORMAT_FLOAT3, cage.positions.size());
  const std::vector<glm::vec3> normals = cage_vertex_normals(cage);
  for (size_t v = 0; v < normals.size(); ++v) directions[v] = glm::vec4(normals[v], 0.0f);
}

}  // namespace

EmbreeSubdivisionShape::EmbreeSubdivisionShape(std::string object,
                                               const glm::mat4& world_from_object, PolygonMesh cage,
                                               std::vector<float> levels,
                                               EmbreeDisplacement displacement)
    : Shape(std::move(object), world_from_object),
      cage_(std::move(cage)),
      levels_(std::move(levels)),
      displacement_(std::move(displacement)),
      cage_triangles_(std::make_shared<const TriangleMesh>(triangulate(cage_))),
      seams_(cage_, levels_) {}

float EmbreeSubdivisionShape::height_at(glm::vec2 uv, const glm::vec3& position) const {
  const TextureQuery query =
      point_query(uv, position, glm::vec3(object_from_world() * glm::vec4(position, 1.0f)));
  float h = displacement_.scale * displacement_.height->eval_scalar(query);
  if (displacement_.bump_height)
    h += displacement_.bump_scale * displacement_.bump_height->eval_scalar(query);
  return h;
}

unsigned EmbreeSubdivisionShape::add_to(EmbreeScene& scene) const {
  RTCGeometry geometry = rtcNewGeometry(scene.device(), RTC_GEOMETRY_TYPE_SUBDIVISION);
  const size_t faces = cage_.face_count(), corners = cage_.face_vertices.size();
  auto* sizes = new_buffer<unsigned>(geometry, RTC_BUFFER_TYPE_FACE, 0, RTC_FORMAT_UINT, faces);
  std::copy(cage_.face_sizes.begin(), cage_.face_sizes.end(), sizes);
  auto* indices =
      new_buffer<unsigned>(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, corners);
  std::copy(cage_.face_vertices.begin(), cage_.face_vertices.end(), indices);
  // Four floats a vertex, the fourth zero: Embree's subdivision kernels load and check all four.
  auto* vertices = new_buffer<glm::vec4>(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                         cage_.positions.size());
  for (size_t v = 0; v < cage_.positions.size(); ++v)
    vertices[v] = glm::vec4(cage_.positions[v], 0.0f);
  auto* levels = new_buffer<float>(geometry, RTC_BUFFER_TYPE_LEVEL, 0, RTC_FORMAT_FLOAT, corners);
  std::copy(levels_.begin(), levels_.end(), levels);
  const float sharp = std::numeric_limits<float>::infinity();
  if (!cage_.creases.empty()) {
    auto* pairs = new_buffer<unsigned>(geometry, RTC_BUFFER_TYPE_EDGE_CREASE_INDEX, 0,
                                       RTC_FORMAT_UINT2, cage_.creases.size(), 2);
    for (size_t c = 0; c < cage_.creases.size(); ++c) {
      pairs[2 * c] = unsigned(cage_.creases[c].first);
      pairs[2 * c + 1] = unsigned(cage_.creases[c].second);
    }
    std::fill_n(new_buffer<float>(geometry, RTC_BUFFER_TYPE_EDGE_CREASE_WEIGHT, 0, RTC_FORMAT_FLOAT,
                                  cage_.creases.size()),
                cage_.creases.size(), sharp);
  }
  if (!cage_.corners.empty()) {
    auto* vertex = new_buffer<unsigned>(geometry, RTC_BUFFER_TYPE_VERTEX_CREASE_INDEX, 0,
                                        RTC_FORMAT_UINT, cage_.corners.size());
    std::copy(cage_.corners.begin(), cage_.corners.end(), vertex);
    std::fill_n(new_buffer<float>(geometry, RTC_BUFFER_TYPE_VERTEX_CREASE_WEIGHT, 0,
                                  RTC_FORMAT_FLOAT, cage_.corners.size()),
                cage_.corners.size(), sharp);
  }
  rtcSetGeometrySubdivisionMode(geometry, 0, RTC_SUBDIVISION_MODE_PIN_CORNERS);
  add_vertex_attributes(geometry, cage_);
  rtcSetGeometryUserData(geometry, const_cast<EmbreeSubdivisionShape*>(this));
  rtcSetGeometryDisplacementFunction(geometry, &displace_points);
  if (rtcGetDeviceError(scene.device()) != RTC_ERROR_NONE)
    throw RuntimeFailure("Embree refused the subdivision surface of object '" + object() + "'");
  const unsigned id =
      scene.add_geometry(geometry, static_cast<uint64_t>(estimated_triangles(cage_, levels_)));
  geometry_ = rtcGetGeometry(scene.handle(), id);
  return id;
}

void EmbreeSubdivisionShape::fill(std::span<const TracedRay> rays, HitFields fields,
                                  std::span<SurfaceHit> hits) const {
  for (size_t i = 0; i < rays.size(); ++i) fill_one(rays[i], fields, hits[i]);
}

void EmbreeSubdivisionShape::fill_one(const TracedRay& traced, HitFields fields,
                                      SurfaceHit& hit) const {
  const Ray& ray = traced.ray;
  const HitRecord& record = traced.record;
  hit.shape = this;
  hit.t = record.t;
  hit.position = ray.origin + record.t * ray.direction;
  // Embree's normal of the tessellated triangle (flat across it), facing the ray.
  const glm::vec3 ng = unit_or(record.geometric_normal, -ray.direction);
  const float side = glm::dot(ng, ray.direction) > 0.0f ? -1.0f : 1.0f;
  hit.geometric_normal = hit.shading_normal = side * ng;
  if (traced.diff.valid || traced.cone.valid) hit.dp = hit_footprint(traced, record.t, ng);
  const unsigned face = record.prim_id;
  if (fields & kHitUv) hit.uv = texture_uv(geometry_, face, record.u, record.v);
  if (fields & kHitTangents) {
    // The undisplaced limit surface's frame: its normal says which side is outside.
    glm::vec3 p, n;
    float dpdu[3], dpdv[3];
    rtcInterpolate1(geometry_, face, record.u, record.v, RTC_BUFFER_TYPE_VERTEX, 0, &p.x, dpdu,
                    dpdv, 3);
    hit.dpdu = glm::vec3(dpdu[0], dpdu[1], dpdu[2]);
    hit.dpdv = glm::vec3(dpdv[0], dpdv[1], dpdv[2]);
    n = glm::cross(hit.dpdu, hit.dpdv);
    hit.front_face = glm::dot(n, ray.direction) < 0.0f;
  }
  fill_object_point(fields, hit);
}

size_t EmbreeSubdivisionShape::memory_bytes() const {
  return cage_.memory_bytes() + levels_.size() * sizeof(float) + cage_triangles_->memory_bytes() +
         seams_.memory_bytes();
}

std::vector<float> uniform_edge_levels(const PolygonMesh& cage, int level) {
  return std::vector<float>(cage.face_vertices.size(), std::ldexp(1.0f, level));
}

std::vector<float> screen_edge_levels(const PolygonMesh& cage, const Camera& camera,
                                      float max_edge_pixels) {
  std::vector<float> levels;
  levels.reserve(cage.face_vertices.size());
  const float margin = kOutOfViewMargin * float(camera.width());
  size_t first = 0;
  for (int size : cage.face_sizes) {
    for (int k = 0; k < size; ++k) {
      const glm::vec3& a = cage.positions[size_t(cage.face_vertices[first + size_t(k)])];
      const glm::vec3& b =
          cage.positions[size_t(cage.face_vertices[first + size_t((k + 1) % size)])];
      const float pixels = camera.may_see_segment(a, b, margin)
                               ? camera.projected_pixels(a, b)
                               : camera.segment_pixels(a, b) / kOutOfViewCoarsening;
      levels.push_back(std::clamp(std::ceil(pixels / max_edge_pixels), 1.0f, 4096.0f));
    }
    first += size_t(size);
  }
  return levels;
}

double estimated_triangles(const PolygonMesh& cage, const std::vector<float>& levels) {
  double triangles = 0.0;
  size_t first = 0;
  for (int size : cage.face_sizes) {
    double mean = 0.0;
    for (int k = 0; k < size; ++k) mean += levels[first + size_t(k)] / size;
    triangles += (size == 4 ? 2.0 : 0.5 * size) * mean * mean;
    first += size_t(size);
  }
  return triangles;
}

}  // namespace mapray
