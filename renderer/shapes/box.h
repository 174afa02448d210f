// `type = "box"`: an axis-aligned box centred at the object's origin, wound outwards, each face
// with its own uv square; keys `size` (extent in x, y, z) and `subdivisions` (quads per face
// edge). Built as a flat-faced MeshShape.
#pragma once

#include <memory>

#include "renderer/shapes/shape_desc.h"

namespace mapray {

struct BoxDesc final : ShapeDesc {
  glm::vec3 size{1.0f};
  int subdivisions = 1;

  void build(const ObjectDesc& object, ShapeSink& sink) const override;
  uint64_t estimated_bytes() const override;
  static std::shared_ptr<const ShapeDesc> read(ShapeReading& reading);
};

}  // namespace mapray
