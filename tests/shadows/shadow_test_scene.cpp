#include "tests/shadows/shadow_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"

namespace mapray::test {

unsigned ShadowTestScene::add_mesh(const std::string& name, TriangleMesh mesh,
                                   const glm::mat4& world_from_object) {
  mesh.transform(world_from_object);
  return add(std::make_shared<const MeshShape>(name, world_from_object, std::move(mesh)));
}

unsigned ShadowTestScene::add_floor(float size, const std::string& name) {
  return add_mesh(name, make_plane({size, size}, 1));
}

unsigned ShadowTestScene::add_sphere(const std::string& name, const glm::vec3& center,
                                     float radius) {
  return add(
      std::make_shared<const SphereShape>(name, glm::translate(glm::mat4(1.0f), center), radius));
}

unsigned ShadowTestScene::add(std::shared_ptr<const Shape> shape) {
  const unsigned id = shape->add_to(scene);
  if (shapes.size() <= id) shapes.resize(id + 1);
  shapes[id] = std::move(shape);
  return id;
}

ShadowBuildContext ShadowTestScene::context(const ShadowLight& light) {
  return ShadowBuildContext{
      device, scene, shapes, light, scene.bounds_lower(), scene.bounds_upper()};
}

ShadowLight spot_light(const glm::vec3& position, const glm::vec3& look_at, float outer_deg) {
  ShadowLight light;
  light.position = position;
  light.direction = glm::normalize(look_at - position);
  light.cone_half_angle_rad = glm::radians(outer_deg);
  return light;
}

ShadowLight point_light(const glm::vec3& position) {
  ShadowLight light;
  light.position = position;
  return light;
}

ShadowLight directional_light(const glm::vec3& direction) {
  ShadowLight light;
  light.directional = true;
  light.direction = glm::normalize(direction);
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

std::vector<ShadingPoint> floor_points(float half, int count, unsigned seed, unsigned floor_id) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half, half);
  std::vector<ShadingPoint> points;
  for (int k = 0; k < count; ++k)
    points.push_back(shading_point({u(rng), 0.0f, u(rng)}, {0, 1, 0}, floor_id));
  return points;
}

LightSample light_sample(const ShadowLight& light, const glm::vec3& p) {
  LightSample sample;
  if (light.directional) {
    sample.wi = -light.direction;
    sample.distance = kInfinity;
  } else {
    sample.position = light.position;
    sample.distance = glm::length(light.position - p);
    sample.wi = (light.position - p) / sample.distance;
  }
  return sample;
}

std::vector<ShadingPoint> camera_points(const ShadowTestScene& s, const glm::vec3& eye,
                                        const glm::vec3& look_at, float fov_deg, int n) {
  const glm::vec3 forward = glm::normalize(look_at - eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, axis_not_parallel_to(forward)));
  const glm::vec3 up = glm::cross(right, forward);
  const float tan_half = std::tan(0.5f * glm::radians(fov_deg));
  std::vector<ShadingPoint> points;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x = (2.0f * (i + 0.5f) / n - 1.0f) * tan_half;
      const float y = (1.0f - 2.0f * (j + 0.5f) / n) * tan_half;
      Ray ray;
      ray.origin = eye;
      ray.direction = glm::normalize(forward + x * right + y * up);
      TracedRay traced{ray, RayDifferential{}, RayCone{}, HitRecord{}};
      if (!s.scene.intersect(ray, traced.record)) continue;
      SurfaceHit hit;
      s.shapes[traced.record.geom_id]->fill({&traced, 1}, 0, {&hit, 1});
      ShadingPoint point;
      point.position = hit.position;
      point.geometric_normal = point.shading_normal = hit.geometric_normal;
      point.geometry_id = traced.record.geom_id;
      point.spawn_offset = spawn_offset(point.position, hit.t);
      point.view_origin = eye;
      points.push_back(point);
    }
  }
  return points;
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

Tally tally_against_rays(const ShadowTechnique& technique, ShadowTestScene& s,
                         const ShadowLight& light, const std::vector<ShadingPoint>& points) {
  RayShadow ray;
  ray.build(s.context(light));
  return tally(technique, ray, light, points);
}

}  // namespace mapray::test
