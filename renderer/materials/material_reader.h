// Reads one [materials.NAME] table: its type's keys, validated.
#pragma once

#include <string>
#include <vector>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// An albedo that names a texture must name one of texture_names, a mirror's environment map
// one of envmap_names. Throws SceneError.
MaterialDesc read_material(TableReader& r, const std::vector<std::string>& texture_names,
                           const std::vector<std::string>& envmap_names);

}  // namespace mapray
