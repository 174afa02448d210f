// Batches of rays through Embree's 16-wide packet queries (rtcIntersect16 / rtcOccluded16)
// with the coherent flag: the renderer's camera, shadow and mirror rays, and bench's replay of
// them, go through exactly these calls.
#include <embree3/rtcore.h>

#include <algorithm>

#include "renderer/core/embree_scene.h"

namespace mapray {

namespace {

constexpr int kLanes = EmbreeScene::kPacketSize;

void init_coherent(RTCIntersectContext& context) {
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
}

// Lane i of a packet from a ray.
template <typename Packet>
void load_lane(Packet& packet, int i, const Ray& ray, uint32_t mask) {
  packet.org_x[i] = ray.origin.x;
  packet.org_y[i] = ray.origin.y;
  packet.org_z[i] = ray.origin.z;
  packet.dir_x[i] = ray.direction.x;
  packet.dir_y[i] = ray.direction.y;
  packet.dir_z[i] = ray.direction.z;
  packet.tnear[i] = ray.tmin;
  packet.tfar[i] = ray.tmax;
  packet.time[i] = 0.0f;
  packet.mask[i] = mask;
  packet.id[i] = 0;
  packet.flags[i] = 0;
}

// An unused lane: a ray whose interval is empty. Embree on a processor without 16-wide vectors
// (AVX2) splits a 16-wide query through its ray-stream path, which does not read `valid` but
// skips lanes whose tnear exceeds tfar; it asserts that every other lane is a valid ray, which
// uninitialised memory need not be.
template <typename Packet>
void load_unused_lane(Packet& packet, int i) {
  load_lane(packet, i, Ray{glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 1.0f, 0.0f}, 0u);
}

}  // namespace

// The packets of n rays, ray(i) the i-th, hit(i) where its hit goes: rtcIntersect16 over
// coherent packets of kLanes, or one rtcIntersect1 for a batch of one.
template <typename RayAt, typename HitAt>
void EmbreeScene::intersect_packets(size_t n, RayAt&& ray_at, HitAt&& hit_at) const {
  if (n == 1) {
    HitRecord& hit = hit_at(0);
    hit = HitRecord{};
    intersect(ray_at(0), hit);
    return;
  }
  for (size_t first = 0; first < n; first += kLanes) {
    const int lanes = static_cast<int>(std::min<size_t>(kLanes, n - first));
    alignas(64) int valid[kLanes];
    alignas(64) RTCRayHit16 packet;
    for (int i = 0; i < kLanes; ++i) {
      valid[i] = i < lanes ? -1 : 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      if (i < lanes) {
        load_lane(packet.ray, i, ray_at(first + i), camera_ray_mask_);
      } else {
        load_unused_lane(packet.ray, i);
      }
    }
    RTCIntersectContext context;
    init_coherent(context);
    rtcIntersect16(valid, scene_, &context, &packet);
    for (int i = 0; i < lanes; ++i) {
      HitRecord& hit = hit_at(first + i);
      hit.geom_id = packet.hit.geomID[i];
      if (hit.geom_id == RTC_INVALID_GEOMETRY_ID) {
        hit = HitRecord{};
        continue;
      }
      hit.t = packet.ray.tfar[i];
      hit.prim_id = packet.hit.primID[i];
      hit.u = packet.hit.u[i];
      hit.v = packet.hit.v[i];
      hit.geometric_normal = {packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]};
    }
  }
}

void EmbreeScene::intersect_batch(std::span<const Ray> rays, std::span<HitRecord> hits) const {
  intersect_packets(
      rays.size(), [&](size_t i) -> const Ray& { return rays[i]; },
      [&](size_t i) -> HitRecord& { return hits[i]; });
}

void EmbreeScene::intersect_traced(std::span<TracedRay> traced,
                                   std::span<const uint32_t> which) const {
  intersect_packets(
      which.size(), [&](size_t k) -> const Ray& { return traced[which[k]].ray; },
      [&](size_t k) -> HitRecord& { return traced[which[k]].record; });
}

void EmbreeScene::occluded_batch(std::span<const Ray> rays, std::span<uint8_t> occluded) const {
  if (rays.size() == 1) {
    occluded[0] = this->occluded(rays[0]);
    return;
  }
  for (size_t first = 0; first < rays.size(); first += kLanes) {
    const int n = static_cast<int>(std::min<size_t>(kLanes, rays.size() - first));
    alignas(64) int valid[kLanes];
    alignas(64) RTCRay16 packet;
    for (int i = 0; i < kLanes; ++i) {
      // An empty interval holds no occluder (as occluded() answers): its lane stays invalid.
      const bool live = i < n && rays[first + i].tmax > rays[first + i].tmin;
      valid[i] = live ? -1 : 0;
      if (live) {
        load_lane(packet, i, rays[first + i], shadow_ray_mask_);
      } else {
        load_unused_lane(packet, i);
      }
    }
    RTCIntersectContext context;
    init_coherent(context);
    rtcOccluded16(valid, scene_, &context, &packet);
    for (int i = 0; i < n; ++i) occluded[first + i] = valid[i] != 0 && packet.tfar[i] == -kInfinity;
  }
}

}  // namespace mapray
