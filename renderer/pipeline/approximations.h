// The approximations a scene uses, and its reference: the list compare, sweep and bench read
// (each entry an Approximation, scene/approximation.h), gathered from every family's records.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "renderer/scene/approximation.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

// The textures the objects' materials read (albedo, bump) and, with `with_heights`, their
// displacement heights; with the texture each texgen among them feeds.
std::set<std::string> textures_in_use(const SceneDesc& scene, bool with_heights);

// In a stable order: lights (shadows, then projectors' slides), textures, environment maps,
// materials' bumps, then objects, each by name.
std::vector<Approximation> approximations(const SceneDesc& scene);

// The scene with every approximation in use swapped for its reference, or with `only` that
// one (UsageError naming the choices when no approximation has that name). Samples per pixel:
// `reference_spp` when given; else with `only`, the scene's own (so that the error measured
// is that approximation's alone, on the same sample positions); else render.reference_spp,
// or kDefaultReferenceSpp (at least the scene's) when anything approximates. Pure: the input
// is untouched.
SceneDesc to_reference(const SceneDesc& scene, std::optional<int> reference_spp = std::nullopt,
                       const std::optional<std::string>& only = std::nullopt);

// The reference with every displaced object's shadows cast by its undisplaced surface (the
// same refinement without the heights) while the camera sees the displaced one: what a bump
// map misses because the displaced surface shadows itself can be told apart.
SceneDesc with_undisplaced_shadows(const SceneDesc& reference);

}  // namespace mapray
