// Reads one [textures.NAME] table: its type's keys, validated.
#pragma once

#include <string>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// Image files resolve against scene_dir. Throws SceneError.
TextureDesc read_texture(TableReader& r, const std::string& scene_dir);

}  // namespace mapray
