// Reads one [envmaps.NAME] table: an environment map's layout, its source (a file, or a
// capture of the scene) and its filter.
#pragma once

#include <string>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// Throws SceneError.
EnvmapDesc read_envmap(TableReader& r, const std::string& scene_dir);

}  // namespace mapray
