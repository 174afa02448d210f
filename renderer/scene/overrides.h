// `--set path=value` edits, spliced into the parsed TOML document before anything is read, so
// that an override is validated exactly like the line it replaces.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

namespace mapray {

// One `--set path=value` from the command line. The value is TOML (`50`, `[1, 2, 3]`,
// `"ray"`); a bare word that is not valid TOML is taken as a string (`--set x.method=ray`).
struct Override {
  std::string path;
  std::string value;
};

// "lights.key.intensity=50" → {path, value}. Throws UsageError when there is no '=' or no path.
Override parse_override(const std::string& argument);

// Applies each override in order; their nodes keep the source "--set PATH" for messages.
// Throws SceneError for a path through a non-table or a value that does not parse.
void apply_overrides(toml::table& document, const std::vector<Override>& overrides);

}  // namespace mapray
