// Builds every object's light map once the scene's lights and their shadow techniques exist:
// the atlas of each of its meshes (textures/lightmap/lightmap_atlas.h), baked whole or, along a
// frame sequence, only where a changed light reaches (lightmap_bake.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/shape.h"
#include "renderer/pipeline/build.h"

namespace mapray {

// `object_shapes`: each object's shapes, as built. Fills scene.lightmaps, its figures and
// structures, and `history` (when given) with this build's maps. Each map is charged to
// `ledger` (when given) once its atlas is laid out, before its irradiance is allocated. Throws
// SceneError at the lightmap table for an atlas beyond kMaxLightMapLuxels or the ledger's
// budget.
void build_lightmaps(
    const SceneDesc& desc,
    const std::map<std::string, std::vector<std::shared_ptr<const Shape>>>& object_shapes,
    int threads, BuiltScene& scene, LightMapHistory* history, MemoryLedger* ledger = nullptr);

}  // namespace mapray
