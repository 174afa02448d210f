// `type = "plane"`: a flat quad in the object's xz plane, normal +y, centred at the origin,
// uv (0,0) at (-x, -z); keys `size` (extent in x and z) and `subdivisions` (quads per edge,
// for benchmarks). Built as a flat-faced MeshShape.
#pragma once

#include <memory>

#include "renderer/shapes/shape_desc.h"

namespace mapray {

struct PlaneDesc final : ShapeDesc {
  glm::vec2 size{1.0f};
  int subdivisions = 1;

  void build(const ObjectDesc& object, ShapeSink& sink) const override;
  uint64_t estimated_bytes() const override;
  static std::shared_ptr<const ShapeDesc> read(ShapeReading& reading);
};

}  // namespace mapray
