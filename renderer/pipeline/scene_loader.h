// TOML scene files → validated SceneDesc. Every error is a SceneError carrying file:line:col.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/scene/approximation.h"
#include "renderer/scene/overrides.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

// Reads, applies overrides (validated exactly like the file; their errors point at the
// `--set` argument), validates and returns the description. Throws SceneError.
SceneDesc load_scene(const std::string& path, const std::vector<Override>& overrides = {});

// Same, from TOML text (tests); `path` names it in messages and anchors relative assets.
SceneDesc load_scene_from_string(const std::string& toml_text, const std::string& path,
                                 const std::vector<Override>& overrides = {});

}  // namespace mapray
