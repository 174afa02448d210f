#include "renderer/core/shape.h"

#include <utility>

namespace mapray {

Shape::Shape(std::string object, const glm::mat4& world_from_object)
    : object_(std::move(object)),
      world_from_object_(world_from_object),
      object_from_world_(glm::inverse(world_from_object)) {}

HitDifferential hit_footprint(const TracedRay& traced, float t, const glm::vec3& n) {
  return traced.diff.valid ? transfer_to_hit(traced.ray, traced.diff, t, n)
                           : cone_footprint(traced.ray, traced.cone, t, n);
}

}  // namespace mapray
