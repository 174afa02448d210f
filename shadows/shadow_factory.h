// The shadow techniques, one line each in shadow_factory.cpp: the scene's `shadow.method` name,
// how the technique is made and what it stores before it is built. Explicit, no
// self-registration. A new technique is its file pair, its ShadowMethod value and its line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct ShadowTechniqueType {
  std::string_view name;  // the scene's `shadow.method = "..."`
  std::unique_ptr<ShadowTechnique> (*make)(const ShadowSettings& settings) = nullptr;
  uint64_t (*estimated_bytes)(const ShadowSettings& settings, bool omnidirectional) = nullptr;
  // What the method requires of the settings beyond their ranges: the message when a key it
  // needs is missing, else empty. Null: nothing.
  std::string (*missing_keys)(const ShadowSettings& settings) = nullptr;
};

// Every method's type (shadow_method_names() is their names).
const std::vector<ShadowTechniqueType>& shadow_technique_types();

// The technique of `settings.method`.
std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings);

// The bytes the technique will store, known before it is built (for the memory budget): a
// depth map one float per texel (six faces around a point light: `omnidirectional`), a
// projective image one byte per texel; exact rays store nothing, and the geometry of volumes
// and planar shadows is of the order of the meshes', which are estimated with them.
uint64_t estimated_shadow_bytes(const ShadowSettings& settings, bool omnidirectional);

// The message when settings.method needs a key the settings lack (planar: `receiver`,
// projective: `occluders`), else empty.
std::string missing_shadow_keys(const ShadowSettings& settings);

}  // namespace mapray
