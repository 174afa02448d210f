#include "renderer/shapes/box.h"

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/value_checks.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/primitives.h"

namespace mapray {

std::shared_ptr<const ShapeDesc> BoxDesc::read(ShapeReading& reading) {
  auto desc = std::make_shared<BoxDesc>();
  TableReader& r = reading.table;
  desc->size = r.vec3("size", desc->size, length_range());
  for (int i = 0; i < 3; ++i)
    check_scaled_length(r, "size", i, desc->size[i], reading.transform.scale[i]);
  desc->subdivisions =
      static_cast<int>(r.integer("subdivisions", desc->subdivisions, 1, kMaxSubdivisions));
  return desc;
}

void BoxDesc::build(const ObjectDesc& object, ShapeSink& sink) const {
  const glm::mat4 world_from_object = object.transform.world_from_object();
  TriangleMesh mesh = make_box(size, subdivisions);
  mesh.transform(world_from_object);
  sink.add(std::make_shared<const MeshShape>(object.name, world_from_object, std::move(mesh)));
}

uint64_t BoxDesc::estimated_bytes() const {
  return 12 * uint64_t(subdivisions) * uint64_t(subdivisions) * kEstimatedBytesPerTriangle;
}

}  // namespace mapray
