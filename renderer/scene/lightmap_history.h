// What a sequence of frames (renderer/commands/frames.h) keeps of its light maps from one build
// to the next, so that the next frame re-bakes only the luxels a changed light can reach
// (renderer/pipeline/lightmap_bake.h), or none at all (a stale map, to measure staleness).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "renderer/scene/scene_desc.h"
#include "textures/lightmap/light_map.h"

namespace mapray {

enum class Rebake { kFull, kPartial, kNone };
inline const NamedValues<Rebake>& rebake_names() {  // the default (partial) first
  static const NamedValues<Rebake> names{
      {"partial", Rebake::kPartial}, {"full", Rebake::kFull}, {"none", Rebake::kNone}};
  return names;
}

struct LightMapHistory {
  Rebake rebake = Rebake::kPartial;
  // Set before a build: the lights whose settings differ from the previous build's, when only
  // lights (or render settings) changed; nullopt: anything may have changed (the camera too,
  // which shadow volumes count from), and every map is baked whole.
  std::optional<std::set<std::string>> changed_lights;
  // Kept by the build: each mesh's map (by object and shape), and the lights it was baked under.
  std::map<std::string, std::shared_ptr<const LightMap>> maps;
  LightTable lights;
};

}  // namespace mapray
