#include "renderer/shapes/box.h"
#include "renderer/shapes/cylinder.h"
#include "renderer/shapes/gltf_mesh.h"
#include "renderer/shapes/mesh_shape.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/shapes/sphere.h"

namespace mapray {

uint64_t ShapeDesc::estimated_cage_triangles() const {
  return estimated_bytes() / kEstimatedBytesPerTriangle;
}

const NamedValues<const ShapeType*>& shape_types() {
  static const ShapeType plane{"plane", false, false, &PlaneDesc::read};
  static const ShapeType sphere{"sphere", true, false, &SphereDesc::read};
  static const ShapeType box{"box", false, false, &BoxDesc::read};
  static const ShapeType mesh{"mesh", false, true, &GltfMeshDesc::read};
  static const ShapeType cylinder{"cylinder", true, false, &CylinderDesc::read};
  static const NamedValues<const ShapeType*> types = {{plane.name, &plane},
                                                      {sphere.name, &sphere},
                                                      {box.name, &box},
                                                      {mesh.name, &mesh},
                                                      {cylinder.name, &cylinder}};
  return types;
}

}  // namespace mapray
