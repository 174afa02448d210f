// Every approximation a scene uses, declared in one place: its name (the scene table it
// configures), its setting and the reference's, whether it already is the reference, how
// to_reference rewrites it, and whether it answers timed lookups. compare, sweep and bench
// read this list (and the Figures keyed by the same names) instead of knowing the families.
//
// A new family (a bump level, a baked grid, an environment map) adds one declare_* function
// to approximation.cpp.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "renderer/scene/figures.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

struct Approximation {
  std::string name;       // "lights.spot.shadow", "textures.wood", "objects.crate"
  std::string setting;    // as configured, e.g. "method = \"map\""
  std::string reference;  // the reference's, e.g. "method = \"ray\""
  bool is_reference = false;
  // False when nothing an object renders reads it (a texture no object's material uses).
  bool in_use = true;
  // Whether its queries are timed against the reference's alone (Figures::lookups).
  bool has_lookups = false;
  // Rewrites this setting of `scene` into the reference's; nothing else changes.
  std::function<void(SceneDesc&)> swap_for_reference;
  // Whether it refines geometry (Figures::refinement: a displacement's).
  bool has_refinement = false;
  // Whether it may store a grid (Figures::grid: a solid texture's bake).
  bool has_grid = false;
  // Whether it is a projector's shadow method (Figures::projector).
  bool has_projector = false;
  // Whether it is a light map (Figures::lightmap).
  bool has_lightmap = false;

  FigureGroups figure_groups() const {
    return {has_lookups, has_refinement, has_grid, has_projector, has_lightmap};
  }
};

// `key = "name"`: a setting as the scene writes it, for Approximation::setting and reference.
template <typename T>
std::string setting(const char* key, const NamedValues<T>& names, T value) {
  return std::string(key) + " = \"" + std::string(name_of(names, value)) + "\"";
}

// The setting of a displacement refined as finely as its reference is.
inline constexpr const char* kSubPixelSetting = "edges at most 0.25 pixels (the reference)";

// The textures the objects' materials read (albedo, bump) and, with `with_heights`, their
// displacement heights; with the texture each texgen among them feeds.
std::set<std::string> textures_in_use(const SceneDesc& scene, bool with_heights);

// In a stable order: lights (shadows, then projectors' slides), textures, environment maps,
// materials' bumps, then objects, each by name.
std::vector<Approximation> approximations(const SceneDesc& scene);

// The names approximations() uses, for the builder's Figures.
std::string light_shadow_name(const std::string& light);
std::string light_slide_name(const std::string& light);
std::string texture_name(const std::string& texture);
std::string object_textures_name(const std::string& object);
std::string displacement_name(const std::string& object);
std::string bump_name(const std::string& material);
std::string envmap_name(const std::string& envmap);
std::string lightmap_name(const std::string& object);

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
