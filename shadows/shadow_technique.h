// How a light decides whether a shading point sees it. One technique per light, built before
// the frame. Exact shadow rays (ray_shadow.h) are the reference every other technique (shadow
// maps, shadow volumes, planar and projective shadows) is measured against.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"

namespace mapray {

// What a technique may know about its light: enough to place a map or a volume.
struct ShadowLight {
  enum class Kind { kPoint, kSpot, kDirectional, kRect };
  Kind kind = Kind::kPoint;
  glm::vec3 position{0.0f};                // point, spot, rect centre
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit: spot axis, directional travel, rect normal
  float outer_angle_rad = 0.0f;            // spot cone half-angle
  glm::vec3 edge_u{0.0f}, edge_v{0.0f};    // rect: full edge vectors
};

struct ShadowBuildContext {
  const EmbreeScene& scene;  // the occluders (the whole scene)
  ShadowLight light;
  glm::vec3 scene_lower{0.0f}, scene_upper{0.0f};
};

struct ShadingPoint {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f};  // unit, facing the incoming ray
  glm::vec3 shading_normal{0.0f};    // unit, facing the incoming ray
};

// One point on the light that the shading point is tested against.
struct LightSample {
  glm::vec3 position{0.0f};  // on the light (ignored for directional lights)
  glm::vec3 wi{0.0f};        // unit, from the shading point towards the light
  float distance = 0.0f;     // to the sample; infinity for directional lights
};

struct TechniqueStats {
  uint64_t memory_bytes = 0;
  double build_s = 0.0;
  uint64_t extra_primitives = 0;  // geometry the technique generated (volumes, projections)
};

class ShadowTechnique {
 public:
  virtual ~ShadowTechnique() = default;
  virtual void build(const ShadowBuildContext& context) = 0;
  // 0 (shadowed) .. 1 (lit). Thread-safe after build.
  virtual float visibility(const ShadingPoint& point, const LightSample& sample) const = 0;
  virtual TechniqueStats stats() const = 0;
  // True for the ground-truth technique (exact rays): compare swaps every other one for it.
  virtual bool is_reference() const = 0;
  // Shadow rays traced, for ray counts in reports (0 for lookup-only techniques).
  virtual bool traces_rays() const = 0;
};

}  // namespace mapray
