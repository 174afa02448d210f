// Maps a scene's `shadow.method` name to a technique. Explicit, no self-registration.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

// Every method has one; the enum leaves no name unmatched.
std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings);

// The bytes the technique will store, known before it is built (for the memory budget): a
// depth map one float per texel (six faces around a point light: `omnidirectional`), a
// projective image one byte per texel; exact rays store nothing, and the geometry of volumes
// and planar shadows is of the order of the meshes', which are estimated with them.
uint64_t estimated_shadow_bytes(const ShadowSettings& settings, bool omnidirectional);

}  // namespace mapray
