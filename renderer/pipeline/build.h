// SceneDesc → the structures a frame needs: Embree BVH, world-space meshes, materials with
// their textures, lights with their shadow techniques, the camera.
//
// Lazy: only objects' materials are built, only those materials' textures are loaded, and
// only lights get shadow techniques. Nothing a scene declares but does not use is built.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/camera.h"
#include "renderer/integrator/built_scene.h"
#include "renderer/scene/lightmap_history.h"
#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/scene_desc.h"
#include "textures/environment/environment_map.h"
#include "textures/texture.h"

namespace mapray {

// Throws SceneError for assets that turn out unreadable, RuntimeFailure for Embree errors.
// With `history`, light maps re-bake only what its changed lights can reach (or, with
// Rebake::kNone, keep its maps as they are), and it receives this build's maps. With `ledger`,
// every bake and light map is charged to it before it is made (SceneError past its budget).
std::unique_ptr<BuiltScene> build_scene(const SceneDesc& scene, int threads,
                                        LightMapHistory* history = nullptr,
                                        MemoryLedger* ledger = nullptr);

Camera make_camera(const CameraDesc& desc, int width, int height);

}  // namespace mapray
