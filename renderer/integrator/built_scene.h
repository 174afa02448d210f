// A scene built for rendering, as the integrator reads it: the Embree BVH, world-space shapes,
// materials with their textures, lights with their shadow techniques, the camera, and what
// building each part cost. renderer/pipeline/build.h makes it from a scene description.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/camera.h"
#include "renderer/core/embree_scene.h"
#include "renderer/core/shape.h"
#include "renderer/lights/light.h"
#include "renderer/materials/material.h"
#include "renderer/scene/figures.h"
#include "renderer/scene/scene_desc.h"
#include "textures/environment/environment_map.h"
#include "textures/lightmap/light_map.h"
#include "textures/solid/grid_texture.h"

namespace mapray {

// What one structure (a BVH, a shadow map, a baked grid) holds and took to build.
struct StructureStats {
  uint64_t memory_bytes = 0;
  double build_s = 0.0;
};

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

}  // namespace mapray
