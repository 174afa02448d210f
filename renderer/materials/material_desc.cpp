#include "renderer/materials/material_desc.h"

#include "renderer/scene/approximation.h"
#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

void MaterialDesc::declare_approximation(const SceneDesc&, std::vector<Approximation>&) const {}

void MaterialDesc::check_textures(const TextureTable&) const {}

std::shared_ptr<const MaterialDesc> read_material(TableReader& table, const std::string& name,
                                                  const std::vector<std::string>& texture_names,
                                                  const std::vector<std::string>& envmap_names) {
  const MaterialType* type = table.required_choice<const MaterialType*>("type", material_types());
  MaterialReading reading{table, texture_names, envmap_names};
  std::shared_ptr<MaterialDesc> material = type->read(reading);
  material->name = name;
  material->loc = table.loc();
  table.finish();
  return material;
}

std::vector<std::string> envmap_users(const SceneDesc& scene, const std::string& name) {
  std::vector<std::string> users;
  for (const auto& [object_name, object] : scene.objects) {
    const auto material = scene.materials.find(object.material);
    if (material != scene.materials.end() && material->second->reflection_map() == name)
      users.push_back(object_name);
  }
  return users;
}

}  // namespace mapray
