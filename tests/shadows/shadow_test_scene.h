// A small scene for shadow-technique tests: named objects in one Embree scene (geometry ID =
// index into `geometry`, as the renderer builds it), shading points and light samples made by
// hand, and a technique-against-rays tally.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/surface_geometry.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray::test {

struct ShadowTestScene {
  EmbreeDevice device;
  EmbreeScene scene{device};
  std::vector<SurfaceGeometry> geometry;

  // The mesh, moved to world space, as object `name`.
  void add_mesh(TriangleMesh mesh, const glm::mat4& world_from_object = glm::mat4(1.0f),
                const std::string& name = "mesh");
  void add_floor(float size = 20.0f, const std::string& name = "floor");
  void add_sphere(const glm::vec3& center, float radius, const std::string& name = "sphere");
  ShadowBuildContext context(const ShadowLight& light);
};

ShadowLight spot_light(const glm::vec3& position, const glm::vec3& look_at, float outer_deg);
ShadowLight point_light(const glm::vec3& position);

// A point seen from a camera 5 units away (its spawn offset), normal as given.
ShadingPoint shading_point(const glm::vec3& p, const glm::vec3& normal, unsigned geometry_id = 0);
LightSample light_sample(const ShadowLight& light, const glm::vec3& p);

struct Tally {
  int points = 0;
  int false_shadow = 0;  // ray lit, technique < 0.5
  int false_lit = 0;     // ray shadowed, technique >= 0.5
  int ray_shadowed = 0;
  int technique_shadowed = 0;
  uint64_t technique_rays = 0;
  double mismatch() const { return double(false_shadow + false_lit) / points; }
};

// Every point through both (no NaN allowed).
Tally tally(const ShadowTechnique& technique, const ShadowTechnique& ray, const ShadowLight& light,
            const std::vector<ShadingPoint>& points);

}  // namespace mapray::test
