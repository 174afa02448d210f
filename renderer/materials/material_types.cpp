#include "renderer/materials/diffuse_material.h"
#include "renderer/materials/material_desc.h"
#include "renderer/materials/mirror_material.h"

namespace mapray {

// One line per type.
const NamedValues<const MaterialType*>& material_types() {
  static const MaterialType types[] = {
      {"diffuse", &DiffuseMaterialDesc::read},
      {"mirror", &MirrorMaterialDesc::read},
  };
  static const NamedValues<const MaterialType*> named = named_types(types);
  return named;
}

}  // namespace mapray
