#include "renderer/shapes/plane.h"

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/primitives.h"

namespace mapray {

std::shared_ptr<const ShapeDesc> PlaneDesc::read(ShapeReading& reading) {
  auto desc = std::make_shared<PlaneDesc>();
  TableReader& r = reading.table;
  const glm::vec3 scale = reading.transform.scale;
  desc->size = r.vec2("size", desc->size, length_range());
  // The plane spans x and z.
  check_scaled_length(r, "size", 0, desc->size.x, scale.x);
  check_scaled_length(r, "size", 1, desc->size.y, scale.z);
  desc->subdivisions =
      static_cast<int>(r.integer("subdivisions", desc->subdivisions, 1, kMaxSubdivisions));
  return desc;
}

void PlaneDesc::build(const ObjectDesc& object, ShapeSink& sink) const {
  const glm::mat4 world_from_object = object.transform.world_from_object();
  TriangleMesh mesh = make_plane(size, subdivisions);
  mesh.transform(world_from_object);
  sink.add(std::make_shared<const MeshShape>(object.name, world_from_object, std::move(mesh)));
}

uint64_t PlaneDesc::estimated_bytes() const {
  return 2 * uint64_t(subdivisions) * uint64_t(subdivisions) * kEstimatedBytesPerTriangle;
}

}  // namespace mapray
