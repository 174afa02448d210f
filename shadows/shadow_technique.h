// How a light decides whether a shading point sees it. One technique per light, built before
// the frame. Exact shadow rays (ray_shadow.h) are the reference every other technique (shadow
// maps, shadow volumes, planar and projective shadows) is measured against.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/ray_log.h"
#include "renderer/core/shape.h"

namespace mapray {

// What a technique may know about its light: its shape and placement, enough to place a map
// or a volume. Each light type fills it (renderer/lights/); techniques read the properties,
// never a type name.
struct ShadowLight {
  glm::vec3 position{0.0f};                // where light leaves (an area light's centre)
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit: cone axis, travel, or an area's normal
  bool directional = false;                // parallel rays from infinitely far, along direction
  float cone_half_angle_rad = 0.0f;        // > 0: light leaves only inside this cone (a spot)
  glm::vec3 edge_u{0.0f}, edge_v{0.0f};    // an area light's full edge vectors (else zero)

  bool has_cone() const { return cone_half_angle_rad > 0.0f; }
  bool has_area() const { return edge_u != glm::vec3(0.0f) && edge_v != glm::vec3(0.0f); }
};

struct ShadowBuildContext {
  EmbreeDevice& device;      // for the geometry a technique builds (volumes, projections)
  const EmbreeScene& scene;  // the occluders, for rays and for rendering maps
  const std::vector<std::shared_ptr<const Shape>>& shapes;  // by Embree geometry ID
  ShadowLight light;
  glm::vec3 scene_lower{0.0f}, scene_upper{0.0f};
};

struct ShadingPoint {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f};    // unit, facing the incoming ray
  glm::vec3 shading_normal{0.0f};      // unit, facing the incoming ray
  glm::vec3 dp_dx{0.0f}, dp_dy{0.0f};  // the pixel footprint (zero when not traced)
  unsigned geometry_id = 0;            // which surface: receivers and occluders are named
  float spawn_offset = 0.0f;           // distance a ray leaving the point starts off it
  glm::vec3 view_origin{0.0f};         // where the ray that found the point started (the eye
                                       // for camera rays): shadow volumes count along it
};

// One point on the light that the shading point is tested against.
struct LightSample {
  glm::vec3 position{0.0f};  // on the light (unused for directional lights)
  glm::vec3 wi{0.0f};        // unit, from the shading point towards the light
  float distance = 0.0f;     // to the sample; infinity for directional lights
};

struct TechniqueStats {
  uint64_t memory_bytes = 0;
  uint64_t extra_primitives = 0;  // geometry the technique generated (volumes, projections)
  uint64_t light_view_rays = 0;   // rays traced from the light at build (maps, images)
  // What the technique found wrong with its input and will get wrong because of it (an open
  // mesh under shadow volumes): printed at build and written to compare's report.
  std::vector<std::string> warnings;
};

// Per-thread counters a query adds to, so ray counts stay exact for techniques that trace
// only sometimes (a hybrid's fallback).
struct ShadowQueryStats {
  uint64_t rays = 0;
  // When set, every ray traced is appended in the batch it was traced in (bench replays them).
  RayLog* log = nullptr;
};

// A technique's settings that the scene cannot satisfy (a planar receiver that is not a
// plane, a named object with no geometry): the scene builder reports it at the shadow table.
class ShadowSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ShadowTechnique {
 public:
  virtual ~ShadowTechnique() = default;
  // Built once per frame, before any query; build time is measured by the caller.
  virtual void build(const ShadowBuildContext& context) = 0;
  // visible[i] for points[i] towards samples[i]: 0 (shadowed) .. 1 (lit). Thread-safe after
  // build. Traced rays are added to stats. The batch seam: a technique may answer a span at
  // once (packets, SIMD); by default it loops over visibility_at.
  virtual void visibility(std::span<const ShadingPoint> points,
                          std::span<const LightSample> samples, std::span<float> visible,
                          ShadowQueryStats& stats) const {
    for (size_t i = 0; i < points.size(); ++i)
      visible[i] = visibility_at(points[i], samples[i], stats);
  }
  // One point.
  float visibility(const ShadingPoint& point, const LightSample& sample,
                   ShadowQueryStats& stats) const {
    return visibility_at(point, sample, stats);
  }
  virtual TechniqueStats stats() const = 0;
  // True for the ground-truth technique (exact rays): compare swaps every other one for it.
  virtual bool is_reference() const = 0;
  // False when the answer ignores the light sample (maps, volumes, projections built from one
  // light position): callers then ask once per shading point, not once per sample.
  virtual bool uses_light_sample() const { return true; }

 protected:
  virtual float visibility_at(const ShadingPoint& point, const LightSample& sample,
                              ShadowQueryStats& stats) const = 0;
};

}  // namespace mapray
