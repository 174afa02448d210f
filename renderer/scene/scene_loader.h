// TOML scene files → validated SceneDesc. Every error is a SceneError carrying file:line:col.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/scene/approximation.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

// One `--set path=value` from the command line. The value is TOML (`50`, `[1, 2, 3]`,
// `"ray"`); a bare word that is not valid TOML is taken as a string (`--set x.method=ray`).
struct Override {
  std::string path;
  std::string value;
};

// "lights.key.intensity=50" → {path, value}. Throws UsageError when there is no '=' or no path.
Override parse_override(const std::string& argument);

// Reads, applies overrides (validated exactly like the file; their errors point at the
// `--set` argument), validates and returns the description. Throws SceneError.
SceneDesc load_scene(const std::string& path, const std::vector<Override>& overrides = {});

// Same, from TOML text (tests); `path` names it in messages and anchors relative assets.
SceneDesc load_scene_from_string(const std::string& toml_text, const std::string& path,
                                 const std::vector<Override>& overrides = {});

}  // namespace mapray
