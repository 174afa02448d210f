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
  static const NamedValues<const MaterialType*> named = [] {
    NamedValues<const MaterialType*> out;
    for (const MaterialType& type : types) out.emplace_back(type.name, &type);
    return out;
  }();
  return named;
}

}  // namespace mapray
