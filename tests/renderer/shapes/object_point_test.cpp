// Every shape reports the hit's object-space point (what a solid texture reads, so that it
// follows its object): moving an object and the ray together leaves it unchanged, and it is
// the world point taken back through the object's transform.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/shapes/cylinder.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"

namespace mapray {
namespace {

using MakeShape = std::function<std::shared_ptr<const Shape>(const glm::mat4&)>;

SurfaceHit hit_of(const MakeShape& make, const glm::mat4& world_from_object, const Ray& ray) {
  EmbreeDevice device(1);
  EmbreeScene scene(device);
  const std::shared_ptr<const Shape> shape = make(world_from_object);
  shape->add_to(scene);
  scene.commit();
  TracedRay traced{ray, {}, {}, {}};
  EXPECT_TRUE(scene.intersect(ray, traced.record));
  SurfaceHit hit;
  shape->fill({&traced, 1}, kHitObjectPoint, {&hit, 1});
  return hit;
}

TEST(ObjectPoint, FollowsTheObject) {
  const std::vector<std::pair<const char*, MakeShape>> shapes = {
      {"sphere", [](const glm::mat4& m) { return std::make_shared<SphereShape>("s", m, 1.0f); }},
      {"cylinder",
       [](const glm::mat4& m) {
         return std::make_shared<CylinderShape>("c", m, 1.0f, 2.0f, true);
       }},
      {"box", [](const glm::mat4& m) {
         TriangleMesh mesh = make_box(glm::vec3(2.0f), 1);
         mesh.transform(m);
         return std::make_shared<MeshShape>("b", m, std::move(mesh));
       }}};
  const glm::vec3 offset(5.0f, -2.0f, 3.0f);
  const glm::mat4 moved =
      glm::rotate(glm::translate(glm::mat4(1.0f), offset), 0.7f, glm::vec3(0.0f, 1.0f, 0.0f));
  const Ray ray{{0.3f, 0.2f, 6.0f}, {0.0f, 0.0f, -1.0f}};
  for (const auto& [name, make] : shapes) {
    const SurfaceHit here = hit_of(make, glm::mat4(1.0f), ray);
    // The same ray in the moved object's frame.
    const Ray there{glm::vec3(moved * glm::vec4(ray.origin, 1.0f)),
                    glm::vec3(moved * glm::vec4(ray.direction, 0.0f))};
    const SurfaceHit moved_hit = hit_of(make, moved, there);
    EXPECT_NEAR(glm::length(moved_hit.object_point - here.object_point), 0.0f, 1e-5f) << name;
    EXPECT_NEAR(glm::length(here.object_point - here.position), 0.0f, 1e-6f) << name;
    const glm::vec3 back = glm::vec3(glm::inverse(moved) * glm::vec4(moved_hit.position, 1.0f));
    EXPECT_NEAR(glm::length(moved_hit.object_point - back), 0.0f, 1e-5f) << name;
  }
}

}  // namespace
}  // namespace mapray
