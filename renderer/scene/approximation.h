// One approximation a scene uses, as its record declares it: its name (the scene table it
// configures), its setting and the reference's, whether it already is the reference, how
// to_reference rewrites it, and whether it answers timed lookups. compare, sweep and bench
// read the list of them (renderer/pipeline/approximations.h) and the Figures keyed by the
// same names instead of knowing the families.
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

// The names approximations() uses, for the builder's Figures.
std::string light_shadow_name(const std::string& light);
std::string light_slide_name(const std::string& light);
std::string texture_name(const std::string& texture);
std::string object_textures_name(const std::string& object);
std::string displacement_name(const std::string& object);
std::string bump_name(const std::string& material);
std::string envmap_name(const std::string& envmap);
std::string lightmap_name(const std::string& object);

}  // namespace mapray
