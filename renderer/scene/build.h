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
#include "renderer/core/embree_scene.h"
#include "renderer/core/shape.h"
#include "renderer/lights/light.h"
#include "renderer/materials/material.h"
#include "renderer/commands/render.h"
#include "renderer/scene/lightmap_history.h"
#include "renderer/scene/memory_ledger.h"
#include "renderer/scene/scene_desc.h"
#include "textures/environment/environment_map.h"
#include "textures/texture.h"

namespace mapray {

// A mesh's light map: its irradiance stands for the lights it holds wherever it covers a hit.
struct GeometryLightMap {
  std::shared_ptr<const LightMap> map;  // null: the geometry has none
  std::vector<uint8_t> holds_light;     // by index into BuiltScene::lights
  LightMap::Filter filter = LightMap::Filter::kBilinear;
};

struct BuiltScene {
  std::unique_ptr<EmbreeDevice> device;
  std::unique_ptr<EmbreeScene> scene;
  std::unique_ptr<Camera> camera;
  std::vector<std::shared_ptr<const Shape>> shapes;  // by Embree geometry ID
  std::vector<int> geometry_material;                // by Embree geometry ID: index into materials
  std::vector<std::shared_ptr<const Material>> materials;
  std::vector<std::unique_ptr<Light>> lights;
  // By Embree geometry ID; empty when no object has a light map.
  std::vector<GeometryLightMap> lightmaps;
  RenderDesc render;
  // What camera and mirror rays see when they leave the scene ([environment]); null: the
  // background colour.
  std::shared_ptr<const EnvironmentMap> environment;
  // Every environment map made (read or captured), by name.
  std::map<std::string, std::shared_ptr<const EnvironmentMap>> envmaps;
  // The film carries mirror_in_mirror (integrator.h; has_mirror_channel).
  bool mirror_channel = false;
  std::map<std::string, StructureStats> structures;
  std::map<std::string, Figures> figures;  // per approximation, by its name (approximation.h)
  // Textures read from grids (baked or from files) by name, whose lookups outside their
  // grid the frame counts.
  std::map<std::string, std::shared_ptr<const GridTexture>> grid_textures;
  double build_s = 0.0;
  // Where build_s went: the Embree device, the shapes (meshes made, placed and handed to
  // Embree), Embree's BVH build (rtcCommitScene), every light's shadow technique, and the light
  // maps.
  struct Times {
    double device_s = 0.0, shapes_s = 0.0, bvh_s = 0.0, shadows_s = 0.0, lightmaps_s = 0.0;
  } build_times;
};

// Throws SceneError for assets that turn out unreadable, RuntimeFailure for Embree errors.
// With `history`, light maps re-bake only what its changed lights can reach (or, with
// Rebake::kNone, keep its maps as they are), and it receives this build's maps. With `ledger`,
// every bake and light map is charged to it before it is made (SceneError past its budget).
std::unique_ptr<BuiltScene> build_scene(const SceneDesc& scene, int threads,
                                        LightMapHistory* history = nullptr,
                                        MemoryLedger* ledger = nullptr);

Camera make_camera(const CameraDesc& desc, int width, int height);

}  // namespace mapray
