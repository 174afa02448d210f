#include "renderer/pipeline/approximations.h"

#include <algorithm>
#include <set>

#include "renderer/lights/light_desc.h"
#include "renderer/materials/material_desc.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/textures/texture_desc.h"

namespace mapray {

namespace {

// A light's shadow method: exact rays are the reference. And each light's own besides
// (renderer/lights/): a projector's slide filter.
void declare_lights(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, light] : scene.lights) {
    const ShadowMethod method = light->shadow.method;
    out.push_back({light_shadow_name(name), setting("method", shadow_method_names(), method),
                   setting("method", shadow_method_names(), reference_shadow_method()),
                   method == reference_shadow_method(), true, true, [name](SceneDesc& s) {
                     std::shared_ptr<LightDesc> traced = s.lights.at(name)->clone();
                     traced->shadow.method = reference_shadow_method();
                     s.lights.at(name) = traced;
                   }});
    out.back().has_projector = light->projects_slide();
  }
  for (const auto& [name, light] : scene.lights) light->declare_approximation(out);
}

// Each texture's own (renderer/textures/): a filter against its reference filter, supersampled
// by the reference's pixel samples, or a bake against the exact function.
void declare_textures(const SceneDesc& scene, std::vector<Approximation>& out) {
  const std::set<std::string> used = textures_in_use(scene, false);
  for (const auto& [name, texture] : scene.textures)
    texture->declare_approximation(used.count(name) > 0, out);
}

// Each shape's own (renderer/shapes/): a glTF mesh's base-colour textures.
void declare_shapes(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, object] : scene.objects)
    if (object.shape) object.shape->declare_approximation(name, object, out);
}



// How finely a displacement is refined, as its keys read.
std::string refinement_setting(const DisplacementDesc& displacement) {
  if (displacement.max_edge_pixels > 0.0f) {
    return "max_edge_pixels = " + exact_decimal(displacement.max_edge_pixels) +
           (displacement.flat_stretch > 1.0f
                ? ", flat_stretch = " + exact_decimal(displacement.flat_stretch)
                : "");
  }
  return "level = " + std::to_string(displacement.level);
}

std::string level_setting(const DisplacementDesc& displacement) {
  if (displacement.sub_pixel) return kSubPixelSetting;
  const bool embree = displacement.method == DisplacementMethod::kEmbreeSubdiv;
  return (embree ? "method = \"embree_subdiv\", " : "") + refinement_setting(displacement);
}

// Each material's own (renderer/materials/): a bump against the displacement it imitates.
void declare_materials(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, material] : scene.materials) material->declare_approximation(scene, out);
}

// Displacement at a level: the reference refines until every edge is below a quarter pixel.
void declare_displacements(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, object] : scene.objects) {
    if (object.displacement.texture.empty()) continue;
    out.push_back({displacement_name(name), level_setting(object.displacement), kSubPixelSetting,
                   object.displacement.sub_pixel, true, false,
                   [name](SceneDesc& s) { s.objects.at(name).displacement.sub_pixel = true; }});
    out.back().has_refinement = true;
  }
}

}  // namespace

namespace {

// An environment map stands for the reflections its mirrors would trace: the reference traces
// them (method = "ray" on every material that reads it). As the background (a file's map, the
// scene's surroundings themselves), its reference is the map at level 0, supersampled.
void declare_envmaps(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, map] : scene.envmaps) {
    const bool background = scene.environment.map == name;
    const bool mirrors = !envmap_users(scene, name).empty();
    const bool in_use = mirrors || background;
    const bool exact = !mirrors && (!background || map.filter == EnvironmentMap::Filter::kBilinear);
    const std::string source =
        map.file.empty() ? "resolution = " + std::to_string(map.resolution) : "file";
    out.push_back({envmap_name(name),
                   setting("layout", environment_layout_names(), map.layout) + ", " + source +
                       ", " + setting("filter", EnvironmentMap::filter_names(), map.filter),
                   std::string("traced reflections (method = \"ray\")") +
                       (background ? "; the background at level 0 (filter = \"bilinear\")" : ""),
                   exact, in_use, false, [name](SceneDesc& s) {
                     for (auto& [material_name, material] : s.materials)
                       if (material->reflection_map() == name)
                         material = material->with_traced_reflections();
                     if (s.environment.map == name)
                       s.envmaps.at(name).filter = EnvironmentMap::Filter::kBilinear;
                   }});
  }
}

}  // namespace

namespace {

// A light map stands for the lights it holds, sampled per shading point: its reference drops
// the map.
void declare_lightmaps(const SceneDesc& scene, std::vector<Approximation>& out) {
  for (const auto& [name, object] : scene.objects) {
    const LightMapDesc& map = object.lightmap;
    if (!map.enabled) continue;
    const std::string size = map.luxel_size > 0.0f
                                 ? "luxel_size = " + exact_decimal(map.luxel_size)
                                 : "resolution = " + std::to_string(map.resolution);
    out.push_back({lightmap_name(name),
                   size + ", samples = " + std::to_string(map.samples) + ", " +
                       setting("filter", LightMap::filter_names(), map.filter),
                   "its lights sampled per shading point (no light map)", false, true, false,
                   [name](SceneDesc& s) { s.objects.at(name).lightmap.enabled = false; }});
    out.back().has_lightmap = true;
  }
}

}  // namespace

std::set<std::string> textures_in_use(const SceneDesc& scene, bool with_heights) {
  std::set<std::string> used;
  auto note = [&](const std::string& name) {
    const auto found = scene.textures.find(name);
    if (found == scene.textures.end()) return;
    used.insert(name);
    // A texgen reads the texture it feeds (never another texgen).
    if (const std::string fed = found->second->fed_texture(); scene.textures.count(fed))
      used.insert(fed);
  };
  for (const auto& [name, object] : scene.objects) {
    if (with_heights) note(object.displacement.texture);
    const auto material = scene.materials.find(object.material);
    if (material == scene.materials.end()) continue;
    for (const std::string& texture : material->second->textures()) note(texture);
  }
  return used;
}

std::vector<Approximation> approximations(const SceneDesc& scene) {
  std::vector<Approximation> out;
  declare_lights(scene, out);
  declare_textures(scene, out);
  declare_envmaps(scene, out);
  declare_materials(scene, out);
  declare_shapes(scene, out);
  declare_displacements(scene, out);
  declare_lightmaps(scene, out);
  return out;
}

SceneDesc with_undisplaced_shadows(const SceneDesc& reference) {
  SceneDesc out = reference;
  for (auto& [name, object] : out.objects) {
    if (!object.displacement.texture.empty()) object.undisplaced_shadows = true;
  }
  return out;
}

SceneDesc to_reference(const SceneDesc& scene, std::optional<int> reference_spp,
                       const std::optional<std::string>& only) {
  SceneDesc reference = scene;
  const std::vector<Approximation> all = approximations(scene);
  bool approximates = false, found = false;
  for (const Approximation& a : all) {
    if (only && a.name != *only) continue;
    found = true;
    approximates |= a.in_use && !a.is_reference;
    a.swap_for_reference(reference);
  }
  if (only && !found) {
    std::vector<std::string> names;
    for (const Approximation& a : all) names.push_back(a.name);
    throw UsageError("--only " + *only + ": no approximation of that name in the scene" +
                     (names.empty()
                          ? std::string(" (it has none)")
                          : did_you_mean(*only, names) + " (it has: " + join(names) + ")"));
  }
  if (reference_spp) {
    reference.render.spp = *reference_spp;
  } else if (only) {
    // The same samples: the difference is the approximation's alone.
  } else if (scene.render.reference_spp) {
    reference.render.spp = *scene.render.reference_spp;
  } else if (approximates) {
    // A supersampled reference: its own noise must stay below the error it measures.
    reference.render.spp = std::max(kDefaultReferenceSpp, scene.render.spp);
  }
  return reference;
}

}  // namespace mapray
