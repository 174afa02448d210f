// Reads one [envmaps.NAME] table: an environment map's layout, its source (a file, or a
// capture of the scene) and its filter.
#pragma once

#include <map>
#include <string>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// Throws SceneError.
EnvmapDesc read_envmap(TableReader& r, const std::string& scene_dir);

// The [environment] table: `map` names one of `envmaps`, which must be read from a file (a
// captured map is made from the scene it would surround). Throws SceneError.
EnvironmentDesc read_environment(TableReader& r, const std::map<std::string, EnvmapDesc>& envmaps);

}  // namespace mapray
