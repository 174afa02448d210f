#include "renderer/materials/material_reader.h"

#include "renderer/scene/value_checks.h"

namespace mapray {

namespace {

void read_bump(TableReader& r, const std::vector<std::string>& texture_names, BumpDesc& bump) {
  bump.loc = r.loc();
  bump.texture = r.required_string("texture");
  check_reference(r, "texture", bump.texture, texture_names, "texture");
  bump.scale = static_cast<float>(r.number("scale", bump.scale, Range::closed(-1e6, 1e6)));
  bump.terminator = r.choice("terminator", bump.terminator, bump_terminator_names());
  r.finish();
}

void read_reflection(TableReader& r, const std::vector<std::string>& envmap_names,
                     MaterialDesc& material) {
  material.reflection_loc = r.loc();
  material.reflection = r.required_choice<ReflectionMethod>(
      "method", {{"ray", ReflectionMethod::kRay}, {"envmap", ReflectionMethod::kEnvmap}});
  if (material.reflection == ReflectionMethod::kEnvmap) {
    material.envmap = r.required_string("map");
    check_reference(r, "map", material.envmap, envmap_names, "environment map");
  } else if (r.get("map")) {
    // A traced reflection keeps the map named (a sweep or the reference switches methods).
    material.envmap = r.string("map", "");
    check_reference(r, "map", material.envmap, envmap_names, "environment map");
  }
  r.finish();
}

}  // namespace

MaterialDesc read_material(TableReader& r, const std::vector<std::string>& texture_names,
                           const std::vector<std::string>& envmap_names) {
  MaterialDesc material;
  material.loc = r.loc();
  material.type = r.required_choice<MaterialType>(
      "type", {{"diffuse", MaterialType::kDiffuse}, {"mirror", MaterialType::kMirror}});
  switch (material.type) {
    case MaterialType::kDiffuse: {
      material.albedo.loc = r.loc_of("albedo");
      const toml::node* albedo = r.get("albedo");
      if (albedo && albedo->is_string()) {
        material.albedo.texture = albedo->as_string()->get();
        check_reference(r, "albedo", material.albedo.texture, texture_names, "texture");
      } else if (albedo && !albedo->is_array()) {
        r.fail(*albedo,
               "expected [r, g, b] or a texture name for 'albedo', got " + type_name(*albedo));
      } else {
        material.albedo.value = r.vec3("albedo", material.albedo.value, Range::closed(0, 1));
      }
      if (std::optional<TableReader> bump = r.table("bump"))
        read_bump(*bump, texture_names, material.bump);
      break;
    }
    case MaterialType::kMirror:
      material.reflectance = r.vec3("reflectance", material.reflectance, Range::closed(0, 1));
      if (std::optional<TableReader> reflection = r.table("reflection"))
        read_reflection(*reflection, envmap_names, material);
      break;
  }
  r.finish();
  return material;
}

}  // namespace mapray
