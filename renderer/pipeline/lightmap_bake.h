// Bakes a light map (textures/lightmap/light_map.h): per luxel, the direct irradiance from the
// lights it holds, each seen through its own shadow technique (exact rays by default),
// averaged over samples x samples stratified points of the luxel's square (clamped onto its
// chart), one layer per light. Parallel over atlas rows and deterministic: a luxel's points and
// light samples come from its own stream, so its value never depends on threads or on which other
// luxels are baked.
//
// A partial re-bake (the lecture's "dynamically adapted") bakes again only what a change can
// alter. Each light has its own layer of the map: an unchanged light's layer is kept whole; a
// changed light's is baked again at the luxels it can reach as it was or as it is, and kept
// elsewhere. A light that cannot reach any of a luxel's points (outside a spot's cone, behind a
// rect light, or a point, spot or direction the chart faces away from) adds exactly nothing
// there, before and after, so every kept luxel is the full re-bake's, bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/lights/light.h"
#include "textures/lightmap/light_map.h"

namespace mapray {

struct LightMapBakeSettings {
  int samples = 4;  // per luxel side
  int threads = 1;
  unsigned geometry_id = 0;     // the mesh's, for shadow techniques that tell receivers apart
  glm::vec3 view_origin{0.0f};  // the camera's position, as a shading point seen by it has
};

// What a partial re-bake may keep: `previous`, baked on the same atlas, and the lights whose
// change decides what it cannot keep, as they were (`before`) and as they are (`after`).
struct LightMapRebake {
  const LightMap* previous = nullptr;
  std::vector<const Light*> before, after;
};

struct LightMapBakeStats {
  uint64_t luxels = 0;  // in the charts and their gutters
  uint64_t baked = 0;   // of them, baked (all but those a partial re-bake kept)
  uint64_t shadow_rays = 0;
  double bake_s = 0.0;
};

// Fills map's luxels from `lights` (their shadow techniques built), in that order.
LightMapBakeStats bake_light_map(LightMap& map, std::span<const Light* const> lights,
                                 const LightMapBakeSettings& settings,
                                 const LightMapRebake* rebake = nullptr);

}  // namespace mapray
