// Maps a scene's `shadow.method` name to a technique. Explicit, no self-registration.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

// Every method has one; the enum leaves no name unmatched.
std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings);

}  // namespace mapray
