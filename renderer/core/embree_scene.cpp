#include "renderer/core/embree_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "renderer/core/errors.h"

namespace mapray {

EmbreeDevice::EmbreeDevice(int threads) {
  std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw RuntimeFailure("cannot create an Embree device");
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeDevice::on_memory, this);
}

EmbreeDevice::~EmbreeDevice() {
  rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
  auto* device = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(device->error_mutex_);
  if (device->error_.empty())
    device->error_ = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

bool EmbreeDevice::on_memory(void* self, ssize_t bytes, bool /*post*/) {
  static_cast<EmbreeDevice*>(self)->allocated_bytes_ += bytes;
  return true;
}

void EmbreeDevice::check(const char* during) const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (error_.empty()) return;
  std::string message = error_ + " (during " + during + ")";
  error_.clear();
  throw RuntimeFailure(message);
}

EmbreeScene::EmbreeScene(EmbreeDevice& device) : device_(device) {
  bytes_before_ = device.allocated_bytes();
  scene_ = rtcNewScene(device.handle());
  device.check("rtcNewScene");
  // Context filter functions let all_hits() see every crossing without a per-geometry filter.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
}

void EmbreeScene::set_watertight() {
  rtcSetSceneFlags(scene_, rtcGetSceneFlags(scene_) | RTC_SCENE_FLAG_ROBUST);
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
}

unsigned EmbreeScene::attach(RTCGeometry geometry, uint64_t primitives) {
  rtcCommitGeometry(geometry);
  unsigned id = rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  device_.check("attaching geometry");
  ++geometry_count_;
  primitive_count_ += primitives;
  return id;
}

unsigned EmbreeScene::add_triangles(const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree-owned buffers: Embree pads them as its SIMD loads require.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, sizeof(float) * 3,
                                                               mesh.positions.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              sizeof(unsigned) * 3, mesh.triangles.size()));
  device_.check("allocating a triangle mesh");
  if (!mesh.positions.empty())
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  if (!mesh.triangles.empty())
    std::memcpy(indices, mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  return attach(geometry, mesh.triangles.size());
}

RTCGeometry shared_triangle_geometry(RTCDevice device, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             mesh.positions.data(), 0, sizeof(glm::vec3), mesh.positions.size());
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                             mesh.triangles.data(), 0, sizeof(glm::uvec3), mesh.triangles.size());
  return geometry;
}

unsigned EmbreeScene::add_shared_triangles(const TriangleMesh& mesh) {
  if (mesh.positions.empty() || mesh.triangles.empty()) return add_triangles(mesh);
  RTCGeometry geometry = shared_triangle_geometry(device_.handle(), mesh);
  device_.check("sharing a triangle mesh");
  return attach(geometry, mesh.triangles.size());
}

unsigned EmbreeScene::add_sphere(const glm::vec3& center, float radius) {
  RTCGeometry geometry = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, sizeof(float) * 4, 1));
  device_.check("allocating a sphere");
  point[0] = center.x;
  point[1] = center.y;
  point[2] = center.z;
  point[3] = radius;
  return attach(geometry, 1);
}

namespace {

void analytic_bounds(const RTCBoundsFunctionArguments* args) {
  glm::vec3 lower, upper;
  static_cast<const AnalyticSurface*>(args->geometryUserPtr)->bounds(lower, upper);
  *args->bounds_o = RTCBounds{lower.x, lower.y, lower.z, 0.0f, upper.x, upper.y, upper.z, 0.0f};
}

// Lane i of a packet as a single ray.
Ray lane_ray(RTCRayN* rays, unsigned n, unsigned i) {
  Ray ray;
  ray.origin = {RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i)};
  ray.direction = {RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i)};
  ray.tmin = RTCRayN_tnear(rays, n, i);
  ray.tmax = RTCRayN_tfar(rays, n, i);
  return ray;
}

RTCHit potential_hit(const AnalyticSurface::Crossing& c, unsigned geom_id, unsigned prim_id) {
  RTCHit hit{};
  hit.Ng_x = c.normal.x;
  hit.Ng_y = c.normal.y;
  hit.Ng_z = c.normal.z;
  hit.u = c.uv.x;
  hit.v = c.uv.y;
  hit.primID = prim_id;
  hit.geomID = geom_id;
  hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return hit;
}

// Each lane's crossings inside its interval, offered to the filters nearest first; the first
// one they accept is the lane's hit.
void analytic_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* surface = static_cast<const AnalyticSurface*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const Ray ray = lane_ray(rays, args->N, i);
    AnalyticSurface::Crossing crossings[AnalyticSurface::kMaxCrossings];
    const int count = surface->crossings(ray, crossings);
    for (int k = 0; k < count; ++k) {
      const AnalyticSurface::Crossing& c = crossings[k];
      if (!(c.t > ray.tmin && c.t < RTCRayN_tfar(rays, args->N, i))) continue;
      RTCRayHit single;
      single.ray = rtcGetRayFromRayN(rays, args->N, i);
      single.hit = potential_hit(c, args->geomID, args->primID);
      const float previous_tfar = single.ray.tfar;
      single.ray.tfar = c.t;
      int valid = -1;
      RTCFilterFunctionNArguments filter;
      filter.valid = &valid;
      filter.geometryUserPtr = args->geometryUserPtr;
      filter.context = args->context;
      filter.ray = reinterpret_cast<RTCRayN*>(&single.ray);
      filter.hit = reinterpret_cast<RTCHitN*>(&single.hit);
      filter.N = 1;
      rtcFilterIntersection(args, &filter);
      if (valid != -1) {
        single.ray.tfar = previous_tfar;
        continue;
      }
      RTCRayN_tfar(rays, args->N, i) = c.t;
      rtcCopyHitToHitN(hits, &single.hit, args->N, i);
      break;
    }
  }
}

void analytic_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto* surface = static_cast<const AnalyticSurface*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const Ray ray = lane_ray(args->ray, args->N, i);
    AnalyticSurface::Crossing crossings[AnalyticSurface::kMaxCrossings];
    const int count = surface->crossings(ray, crossings);
    for (int k = 0; k < count; ++k) {
      const AnalyticSurface::Crossing& c = crossings[k];
      if (!(c.t > ray.tmin && c.t < ray.tmax)) continue;
      RTCRay single = rtcGetRayFromRayN(args->ray, args->N, i);
      RTCHit hit = potential_hit(c, args->geomID, args->primID);
      single.tfar = c.t;
      int valid = -1;
      RTCFilterFunctionNArguments filter;
      filter.valid = &valid;
      filter.geometryUserPtr = args->geometryUserPtr;
      filter.context = args->context;
      filter.ray = reinterpret_cast<RTCRayN*>(&single);
      filter.hit = reinterpret_cast<RTCHitN*>(&hit);
      filter.N = 1;
      rtcFilterOcclusion(args, &filter);
      if (valid != -1) continue;
      RTCRayN_tfar(args->ray, args->N, i) = -kInfinity;
      break;
    }
  }
}

}  // namespace

unsigned EmbreeScene::add_analytic(const AnalyticSurface& surface) {
  RTCGeometry geometry = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, 1);
  rtcSetGeometryUserData(geometry, const_cast<AnalyticSurface*>(&surface));
  rtcSetGeometryBoundsFunction(geometry, &analytic_bounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, &analytic_intersect);
  rtcSetGeometryOccludedFunction(geometry, &analytic_occluded);
  device_.check("creating an analytic surface");
  return attach(geometry, 1);
}

void EmbreeScene::commit() {
  auto start = std::chrono::steady_clock::now();
  rtcCommitScene(scene_);
  device_.check("building the BVH");
  build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  memory_bytes_ =
      static_cast<uint64_t>(std::max<int64_t>(0, device_.allocated_bytes() - bytes_before_));
  RTCBounds bounds;
  rtcGetSceneBounds(scene_, &bounds);
  lower_ = {bounds.lower_x, bounds.lower_y, bounds.lower_z};
  upper_ = {bounds.upper_x, bounds.upper_y, bounds.upper_z};
}

namespace {

RTCRay to_rtc(const Ray& ray) {
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.tnear = ray.tmin;
  r.tfar = ray.tmax;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

HitRecord from_rtc(float t, const RTCHit& h) {
  HitRecord hit;
  hit.t = t;
  hit.geom_id = h.geomID;
  hit.prim_id = h.primID;
  hit.u = h.u;
  hit.v = h.v;
  hit.geometric_normal = {h.Ng_x, h.Ng_y, h.Ng_z};
  return hit;
}

// An intersect context that carries the collector to the filter callback.
struct AllHitsContext {
  RTCIntersectContext context;
  std::vector<HitRecord>* hits;
};

void collect_hit(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<const AllHitsContext*>(args->context);
  RTCRay ray = rtcGetRayFromRayN(args->ray, args->N, 0);
  RTCHit hit = rtcGetHitFromHitN(args->hit, args->N, 0);
  ctx->hits->push_back(from_rtc(ray.tfar, hit));
  args->valid[0] = 0;  // reject, so traversal goes on to the next crossing
}

}  // namespace

bool EmbreeScene::intersect(const Ray& ray, HitRecord& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit;
  rayhit.ray = to_rtc(ray);
  rayhit.ray.mask = camera_ray_mask_;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit = from_rtc(rayhit.ray.tfar, rayhit.hit);
  return true;
}

void EmbreeScene::set_visibility(unsigned geometry_id, Visibility visibility) {
  if (visibility == Visibility::kAll) return;
  const uint32_t bit = visibility == Visibility::kCameraOnly ? kCameraBit : kShadowBit;
  RTCGeometry geometry = rtcGetGeometry(scene_, geometry_id);
  rtcSetGeometryMask(geometry, bit);
  rtcCommitGeometry(geometry);
  (visibility == Visibility::kCameraOnly ? shadow_ray_mask_ : camera_ray_mask_) &= ~bit;
}

bool EmbreeScene::occluded(const Ray& ray) const {
  if (!(ray.tmax > ray.tmin)) return false;  // an empty interval holds no occluder
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = to_rtc(ray);
  r.mask = shadow_ray_mask_;
  rtcOccluded1(scene_, &context, &r);
  return r.tfar == -kInfinity;  // Embree sets tfar to -inf on a hit
}

void EmbreeScene::all_hits(const Ray& ray, std::vector<HitRecord>& hits) const {
  hits.clear();
  AllHitsContext ctx;
  rtcInitIntersectContext(&ctx.context);
  ctx.context.filter = &collect_hit;
  ctx.hits = &hits;
  RTCRayHit rayhit;
  rayhit.ray = to_rtc(ray);
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &ctx.context, &rayhit);
  std::sort(hits.begin(), hits.end(), [](const HitRecord& a, const HitRecord& b) {
    if (a.t != b.t) return a.t < b.t;
    if (a.geom_id != b.geom_id) return a.geom_id < b.geom_id;
    return a.prim_id < b.prim_id;
  });
  // One crossing of a surface can be reported twice: a ray through an edge or vertex that
  // triangles share hits each of them (at t equal to rounding). Counted once, as the surface
  // is crossed once; crossings of distinct surfaces are never this close.
  hits.erase(std::unique(hits.begin(), hits.end(),
                         [](const HitRecord& a, const HitRecord& b) {
                           return a.geom_id == b.geom_id &&
                                  std::abs(a.t - b.t) <= 1e-6f * std::max(1.0f, std::abs(a.t));
                         }),
             hits.end());
}

}  // namespace mapray
