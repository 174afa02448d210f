// RAII wrappers for an Embree 3 device and scene: triangle meshes and analytic spheres, with
// closest-hit, any-hit (occlusion) and all-hits queries.
//
// Embree's error callback only records the error; the wrapper throws RuntimeFailure after the
// call returns, so no exception crosses Embree's C API.
#pragma once

#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"
#include "renderer/core/ray.h"

namespace mapray {

class EmbreeDevice {
 public:
  // threads = 0: Embree's default (all cores).
  explicit EmbreeDevice(int threads = 0);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }
  // Throws RuntimeFailure if Embree reported an error since the last check.
  void check(const char* during) const;
  // Bytes Embree currently holds, from its memory monitor.
  int64_t allocated_bytes() const { return allocated_bytes_.load(); }

 private:
  static void on_error(void* self, RTCError code, const char* message);
  static bool on_memory(void* self, ssize_t bytes, bool post);

  RTCDevice device_ = nullptr;
  mutable std::mutex error_mutex_;
  mutable std::string error_;
  std::atomic<int64_t> allocated_bytes_{0};
};

struct HitRecord {
  float t = kInfinity;
  unsigned geom_id = RTC_INVALID_GEOMETRY_ID;
  unsigned prim_id = RTC_INVALID_GEOMETRY_ID;
  float u = 0.0f, v = 0.0f;          // barycentrics of vertices 1 and 2 (triangles)
  glm::vec3 geometric_normal{0.0f};  // unnormalised, as Embree reports it
};

// A ray, its footprint, and the closest hit Embree reported along it.
struct TracedRay {
  Ray ray;
  RayDifferential diff;
  RayCone cone;
  HitRecord record;
};

// A surface Embree cannot intersect by itself (its user geometry): it reports where the line of
// a ray crosses it, nearest first, and Embree keeps the first one inside the ray's interval that
// its filters accept (so all_hits and occlusion queries see it like any other geometry).
class AnalyticSurface {
 public:
  static constexpr int kMaxCrossings = 4;
  struct Crossing {
    float t = 0.0f;
    glm::vec3 normal{0.0f};  // outward, any length
    glm::vec2 uv{0.0f};      // reported as the hit's u, v
  };
  virtual ~AnalyticSurface() = default;
  virtual void bounds(glm::vec3& lower, glm::vec3& upper) const = 0;
  // The line's crossings in increasing t (any t, the caller clips); at most kMaxCrossings.
  // Must not throw: it runs inside Embree's traversal.
  virtual int crossings(const Ray& ray, Crossing* out) const noexcept = 0;
};

// An Embree triangle geometry reading the mesh's own arrays (which must outlive it and stay
// readable 4 bytes past the last vertex); the caller commits, attaches and releases it.
RTCGeometry shared_triangle_geometry(RTCDevice device, const TriangleMesh& mesh);

class EmbreeScene {
 public:
  explicit EmbreeScene(EmbreeDevice& device);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Geometry IDs are dense and in insertion order (0, 1, 2, ...).
  // A copy of the mesh's arrays, owned by Embree.
  unsigned add_triangles(const TriangleMesh& mesh);
  // Embree reads the mesh's own arrays, which must outlive the scene and stay readable 4
  // bytes past the last vertex (Embree's 16-byte loads): no second copy of a big mesh.
  unsigned add_shared_triangles(const TriangleMesh& mesh);
  unsigned add_sphere(const glm::vec3& center, float radius);
  // A geometry the caller made on device() and set up: committed, attached and released
  // (the scene keeps it; rtcGetGeometry(handle(), id) finds it again). `primitives`: about
  // how many it makes (primitive_count()).
  unsigned add_geometry(RTCGeometry geometry, uint64_t primitives) {
    return attach(geometry, primitives);
  }
  RTCDevice device() const { return device_.handle(); }
  // The surface must outlive the scene.
  unsigned add_analytic(const AnalyticSurface& surface);
  // Trades some speed (Embree's single rays about 15% slower) for ray-triangle tests that
  // cannot slip between two triangles sharing an edge (RTC_SCENE_FLAG_ROBUST): without it, a
  // ray that meets an edge exactly, as a camera ray in the plane of a cage edge does, can miss
  // both. Before commit.
  void set_watertight();
  // Builds the BVH. Queries are valid only after commit.
  void commit();

  bool intersect(const Ray& ray, HitRecord& hit) const;
  bool occluded(const Ray& ray) const;
  // The same for a batch, traced as coherent packets of kPacketSize (embree_packets.cpp):
  // hits[i] for rays[i] (geom_id RTC_INVALID_GEOMETRY_ID on a miss), occluded[i] 0 or 1. A
  // batch of one is a single-ray query.
  static constexpr int kPacketSize = 16;
  void intersect_batch(std::span<const Ray> rays, std::span<HitRecord> hits) const;
  // The batch of traced[which[k]], k = 0, 1, ...: the same packets as intersect_batch of their
  // rays in that order, each hit written into its record (no copy of the rays or hits between).
  void intersect_traced(std::span<TracedRay> traced, std::span<const uint32_t> which) const;
  void occluded_batch(std::span<const Ray> rays, std::span<uint8_t> occluded) const;

  // Which rays see a geometry: all (the default), only camera and mirror rays (intersect),
  // or only shadow rays (occluded): a reference whose shadows come from another surface than
  // the one seen (a displaced object's undisplaced one). Before commit.
  enum class Visibility { kAll, kCameraOnly, kShadowOnly };
  void set_visibility(unsigned geometry_id, Visibility visibility);
  // Every surface crossing in (tmin, tmax), sorted by t (an intersection filter keeps the
  // traversal going). For shadow volumes' crossing counts and similar queries.
  void all_hits(const Ray& ray, std::vector<HitRecord>& hits) const;

  RTCScene handle() const { return scene_; }
  uint64_t memory_bytes() const { return memory_bytes_; }  // BVH and geometry buffers
  double build_s() const { return build_s_; }
  glm::vec3 bounds_lower() const { return lower_; }
  glm::vec3 bounds_upper() const { return upper_; }
  unsigned geometry_count() const { return geometry_count_; }
  // The primitives of every geometry: triangles, spheres, analytic surfaces (one each), and
  // what add_geometry was told.
  uint64_t primitive_count() const { return primitive_count_; }

 private:
  // intersect_batch and intersect_traced: ray_at(i) and hit_at(i) name the i-th ray and its hit.
  template <typename RayAt, typename HitAt>
  void intersect_packets(size_t n, RayAt&& ray_at, HitAt&& hit_at) const;
  unsigned attach(RTCGeometry geometry, uint64_t primitives);

  EmbreeDevice& device_;
  RTCScene scene_ = nullptr;
  unsigned geometry_count_ = 0;
  uint64_t primitive_count_ = 0;
  int64_t bytes_before_ = 0;
  uint64_t memory_bytes_ = 0;
  double build_s_ = 0.0;
  glm::vec3 lower_{0.0f}, upper_{0.0f};
  // Embree ray masks: every geometry has all bits but camera-only (kCameraBit) and
  // shadow-only (kShadowBit) ones, and each kind of ray leaves out the other's bit.
  static constexpr uint32_t kCameraBit = 2, kShadowBit = 4;
  uint32_t camera_ray_mask_ = 0xFFFFFFFFu;
  uint32_t shadow_ray_mask_ = 0xFFFFFFFFu;
};

}  // namespace mapray
