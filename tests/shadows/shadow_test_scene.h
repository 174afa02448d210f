// A small scene for shadow-technique tests: named objects in one Embree scene (geometry ID =
// index into `geometry`, as the renderer builds it), shading points and light samples made by
// hand, and a technique-against-rays tally.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/shape.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray::test {

struct ShadowTestScene {
  EmbreeDevice device;
  EmbreeScene scene{device};
  std::vector<std::shared_ptr<const Shape>> shapes;  // by geometry ID

  // Object `name`: the mesh moved to world space. Returns its geometry ID.
  unsigned add_mesh(const std::string& name, TriangleMesh mesh,
                    const glm::mat4& world_from_object = glm::mat4(1.0f));
  unsigned add_floor(float size = 20.0f, const std::string& name = "floor");
  unsigned add_sphere(const std::string& name, const glm::vec3& center, float radius);
  unsigned add(std::shared_ptr<const Shape> shape);
  ShadowBuildContext context(const ShadowLight& light);
};

ShadowLight spot_light(const glm::vec3& position, const glm::vec3& look_at, float outer_deg);
ShadowLight point_light(const glm::vec3& position);
ShadowLight directional_light(const glm::vec3& direction);

// A point seen from a camera 5 units away (its spawn offset), normal as given.
ShadingPoint shading_point(const glm::vec3& p, const glm::vec3& normal, unsigned geometry_id = 0);
LightSample light_sample(const ShadowLight& light, const glm::vec3& p);

// `count` random points on the floor (geometry `floor_id`, y = 0, normal +y) in
// [-half, half]^2, drawn from a generator seeded with `seed`.
std::vector<ShadingPoint> floor_points(float half, int count, unsigned seed,
                                       unsigned floor_id = 0);

// The first hits of an n x n grid of camera rays, as the integrator turns hits into points:
// normals facing the eye, spheres' points on the analytic surface, view_origin = eye.
std::vector<ShadingPoint> camera_points(const ShadowTestScene& s, const glm::vec3& eye,
                                        const glm::vec3& look_at, float fov_deg, int n);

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
// The same against exact rays built on the scene.
Tally tally_against_rays(const ShadowTechnique& technique, ShadowTestScene& s,
                         const ShadowLight& light, const std::vector<ShadingPoint>& points);

}  // namespace mapray::test
