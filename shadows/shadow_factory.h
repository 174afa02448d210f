// Maps a scene's `shadow.method` name to a technique. Explicit, no self-registration.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

// The method names scene files may use.
const std::vector<std::string>& shadow_method_names();

// nullptr for an unknown method (the scene loader has already rejected those).
std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings);

}  // namespace mapray
