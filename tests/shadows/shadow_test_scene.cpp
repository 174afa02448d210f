#include "tests/shadows/shadow_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/scene/primitives.h"

namespace mapray::test {

void ShadowTestScene::add_mesh(TriangleMesh mesh, const glm::mat4& world_from_object,
                               const std::string& name) {
  mesh.transform(world_from_object);
  const unsigned id = scene.add_triangles(mesh);
  if (geometry.size() <= id) geometry.resize(id + 1);
  geometry[id].kind = SurfaceGeometry::Kind::kTriangles;
  geometry[id].object = name;
  geometry[id].mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
}

void ShadowTestScene::add_floor(float size, const std::string& name) {
  add_mesh(make_plane({size, size}, 1), glm::mat4(1.0f), name);
}

void ShadowTestScene::add_sphere(const glm::vec3& center, float radius, const std::string& name) {
  const unsigned id = scene.add_sphere(center, radius);
  if (geometry.size() <= id) geometry.resize(id + 1);
  geometry[id].kind = SurfaceGeometry::Kind::kSphere;
  geometry[id].object = name;
  geometry[id].center = center;
  geometry[id].radius = radius;
}

ShadowBuildContext ShadowTestScene::context(const ShadowLight& light) {
  return ShadowBuildContext{device, scene, geometry, light, scene.bounds_lower(),
                            scene.bounds_upper()};
}

ShadowLight spot_light(const glm::vec3& position, const glm::vec3& look_at, float outer_deg) {
  ShadowLight light;
  light.kind = ShadowLight::Kind::kSpot;
  light.position = position;
  light.direction = glm::normalize(look_at - position);
  light.outer_angle_rad = glm::radians(outer_deg);
  return light;
}

ShadowLight point_light(const glm::vec3& position) {
  ShadowLight light;
  light.kind = ShadowLight::Kind::kPoint;
  light.position = position;
  return light;
}

ShadingPoint shading_point(const glm::vec3& p, const glm::vec3& normal, unsigned geometry_id) {
  ShadingPoint point;
  point.position = p;
  point.geometric_normal = normal;
  point.shading_normal = normal;
  point.geometry_id = geometry_id;
  point.spawn_offset = spawn_offset(p, 5.0f);
  return point;
}

LightSample light_sample(const ShadowLight& light, const glm::vec3& p) {
  LightSample sample;
  if (light.kind == ShadowLight::Kind::kDirectional) {
    sample.wi = -light.direction;
    sample.distance = kInfinity;
  } else {
    sample.position = light.position;
    sample.distance = glm::length(light.position - p);
    sample.wi = (light.position - p) / sample.distance;
  }
  return sample;
}

Tally tally(const ShadowTechnique& technique, const ShadowTechnique& ray, const ShadowLight& light,
            const std::vector<ShadingPoint>& points) {
  Tally t;
  ShadowQueryStats technique_stats, ray_stats;
  for (const ShadingPoint& point : points) {
    const LightSample sample = light_sample(light, point.position);
    const float v = technique.visibility(point, sample, technique_stats);
    const float v_ray = ray.visibility(point, sample, ray_stats);
    EXPECT_FALSE(std::isnan(v));
    ++t.points;
    if (v_ray < 0.5f) ++t.ray_shadowed;
    if (v < 0.5f) ++t.technique_shadowed;
    if (std::abs(v - v_ray) >= 0.5f) (v_ray > 0.5f ? t.false_shadow : t.false_lit)++;
  }
  t.technique_rays = technique_stats.rays;
  return t;
}

}  // namespace mapray::test
