#include "renderer/pipeline/lightmap_build.h"

#include <algorithm>
#include <limits>

#include "renderer/core/text.h"
#include "renderer/lights/light_desc.h"
#include "renderer/pipeline/lightmap_bake.h"
#include "renderer/scene/approximation.h"

namespace mapray {

namespace {

// World units per luxel: the asked size, or the object's largest side over its resolution.
float luxel_size_of(const LightMapDesc& map,
                    const std::vector<std::shared_ptr<const Shape>>& shapes) {
  if (map.luxel_size > 0.0f) return map.luxel_size;
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
  for (const auto& shape : shapes) {
    for (const glm::vec3& p : shape->triangles()->positions)
      lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(0.0f));
  const float largest = std::max({extent.x, extent.y, extent.z});
  return largest > 0.0f ? largest / float(map.resolution) : 1.0f;
}

// The mesh's own TEXCOORD_1 layout (at `resolution` texels a side, or at texels of about
// luxel_size), or generated charts.
LightMapAtlas atlas_for(const LightMapDesc& desc, std::shared_ptr<const TriangleMesh> mesh,
                        float luxel_size, double max_luxels) {
  if (desc.charts == LightMapDesc::Charts::kGenerated || mesh->lightmap_uvs.empty())
    return LightMapAtlas(std::move(mesh), luxel_size, max_luxels);
  const double size =
      desc.resolution > 0 ? desc.resolution : LightMapAtlas::lightmap_uv_size(*mesh, luxel_size);
  if (size * size > max_luxels) throw LightMapTooLarge(size * size);
  return LightMapAtlas::from_lightmap_uvs(std::move(mesh), static_cast<int>(size), max_luxels);
}

bool same_atlas(const LightMapAtlas& a, const LightMapAtlas& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         a.charts().size() == b.charts().size() &&
         a.mesh().triangles.size() == b.mesh().triangles.size();
}

unsigned geometry_id_of(const BuiltScene& scene, const Shape* shape) {
  for (unsigned id = 0; id < scene.shapes.size(); ++id)
    if (scene.shapes[id].get() == shape) return id;
  return 0;
}

// What a partial re-bake of a map holding `held` may keep, with the old lights it made.
struct PartialRebake {
  LightMapRebake rebake;
  std::vector<std::unique_ptr<Light>> old_lights;
};

PartialRebake partial_rebake(const LightMap& previous, const std::vector<const Light*>& held,
                             const LightMapHistory& history) {
  PartialRebake out;
  out.rebake.previous = &previous;
  for (const std::string& name : *history.changed_lights) {
    for (const Light* light : held)
      if (light->name() == name) out.rebake.after.push_back(light);
    const auto old = history.lights.find(name);
    if (old == history.lights.end()) continue;
    // A light it held before (the held set comes from [objects], which did not change).
    if (std::find_if(held.begin(), held.end(), [&](const Light* l) { return l->name() == name; }) ==
        held.end())
      continue;
    out.old_lights.push_back(old->second->make());
    out.rebake.before.push_back(out.old_lights.back().get());
  }
  return out;
}

}  // namespace

void build_lightmaps(
    const SceneDesc& desc,
    const std::map<std::string, std::vector<std::shared_ptr<const Shape>>>& object_shapes,
    int threads, BuiltScene& scene, LightMapHistory* history, MemoryLedger* ledger) {
  std::map<std::string, std::shared_ptr<const LightMap>> built;
  for (const auto& [name, object] : desc.objects) {
    const LightMapDesc& desc_map = object.lightmap;
    // A displaced object (a bump's reference displaces its objects) is sampled: its surface is
    // not the one the map would chart.
    if (!desc_map.enabled || !object.displacement.texture.empty()) continue;
    const auto found = object_shapes.find(name);
    if (found == object_shapes.end()) continue;
    const std::vector<std::shared_ptr<const Shape>>& shapes = found->second;
    std::vector<uint8_t> holds(scene.lights.size(), 0);
    std::vector<const Light*> held;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
      const Light* light = scene.lights[l].get();
      if (std::find(desc_map.lights.begin(), desc_map.lights.end(), light->name()) ==
          desc_map.lights.end())
        continue;
      holds[l] = 1;
      held.push_back(light);
    }
    std::vector<std::string> held_names;
    for (const Light* light : held) held_names.push_back(light->name());
    const float luxel_size = luxel_size_of(desc_map, shapes);
    Figures& figures = scene.figures[lightmap_name(name)];
    LightMapFigures& f = figures.lightmap.emplace();
    f.luxel_size = luxel_size;
    for (size_t k = 0; k < shapes.size(); ++k) {
      const Shape* shape = shapes[k].get();
      const std::string key = name + "#" + std::to_string(k);
      std::shared_ptr<LightMap> map;
      try {
        const double max_luxels = kMaxLightMapValues / double(std::max<size_t>(1, held.size()));
        LightMapAtlas atlas = atlas_for(desc_map, shape->triangles(), luxel_size, max_luxels);
        if (ledger) {
          ledger->charge(desc_map.loc, "the light map of object '" + name + "'",
                         LightMap::bytes_for(atlas, held_names.size()),
                         "give it a larger 'luxel_size' or a smaller 'resolution'");
        }
        map = std::make_shared<LightMap>(std::move(atlas), held_names);
      } catch (const LightMapUvOverlap& e) {
        throw SceneError(
            desc_map.loc,
            "object '" + name + "': its TEXCOORD_1 does not lay out a light map: its " +
                "triangles cover the atlas " + format_number(e.coverage, "%.3g") +
                " times over (overlapping or tiling uv); give it charts = " + "\"generated\"");
      } catch (const LightMapTooLarge& e) {
        const std::string per_light =
            held.size() > 1 ? " for each of its " + std::to_string(held.size()) + " lights" : "";
        throw SceneError(desc_map.loc, "object '" + name + "': a light map of luxel size " +
                                           format_number(luxel_size) + " needs " +
                                           format_number(e.luxels, "%.3g") + " luxels" + per_light +
                                           ", above " + format_number(kMaxLightMapValues, "%.3g") +
                                           " in all; give it a larger 'luxel_size' or a "
                                           "smaller 'resolution'");
      }
      // The previous frame's map, when only lights (or render settings) changed since: the
      // same mesh, so the same atlas.
      std::shared_ptr<const LightMap> previous;
      if (history && history->changed_lights) {
        const auto kept = history->maps.find(key);
        if (kept != history->maps.end() && same_atlas(kept->second->atlas(), map->atlas()))
          previous = kept->second;
      }
      LightMapBakeSettings settings;
      settings.samples = desc_map.samples;
      settings.threads = threads;
      settings.geometry_id = geometry_id_of(scene, shape);
      settings.view_origin = desc.camera.position;
      LightMapBakeStats stats;
      std::shared_ptr<const LightMap> result = map;
      if (previous && history->rebake == Rebake::kNone && previous->lights() == held_names) {
        result = previous;  // stale on purpose
        stats.luxels = previous->atlas().baked_luxel_count();
      } else if (previous && history->rebake == Rebake::kPartial) {
        const PartialRebake partial = partial_rebake(*previous, held, *history);
        stats = bake_light_map(*map, held, settings, &partial.rebake);
      } else {
        stats = bake_light_map(*map, held, settings);
      }
      built[key] = result;
      if (scene.lightmaps.size() < scene.shapes.size()) scene.lightmaps.resize(scene.shapes.size());
      scene.lightmaps[settings.geometry_id] = {result, holds, desc_map.filter};
      f.charts += result->atlas().charts().size();
      f.luxels += stats.luxels;
      f.atlas_luxels += result->atlas().luxel_count();
      f.baked_luxels += stats.baked;
      f.shadow_rays += stats.shadow_rays;
      f.bake_s += stats.bake_s;
      figures.memory_bytes += result->memory_bytes();
    }
    figures.build_s = f.bake_s;
    scene.structures["lightmap." + name] = {figures.memory_bytes, f.bake_s};
  }
  if (history) {
    history->maps = std::move(built);
    history->lights = desc.lights;
  }
}

}  // namespace mapray
