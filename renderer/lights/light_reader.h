// Reads one [lights.NAME] table: its type's keys and its shadow technique's settings.
#pragma once

#include <string>
#include <vector>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// Shadow settings that name objects (occluders, receivers) must name some of object_names.
// Throws SceneError.
LightDesc read_light(TableReader& r, const std::vector<std::string>& object_names,
                     const std::string& scene_dir);

}  // namespace mapray
