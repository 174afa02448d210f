// A light's shadow settings as techniques read them: the scene's `shadow` table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/named_values.h"

namespace mapray {

struct ShadowTechniqueType;
// A technique, as its entry in the factory's list (shadow_factory.h): a new technique is its
// file and one line there.
using ShadowMethod = const ShadowTechniqueType*;
// The technique of scene name `name` ("ray", "map", ...); std::logic_error for a name no
// technique has.
ShadowMethod shadow_method(std::string_view name);
// Exact shadow rays: what compare swaps every other method for.
ShadowMethod reference_shadow_method();
// "none" (one texel) | "pcf" (percentage-closer, pcf_size^2) | "pcss" (rect lights: PCF over
// the penumbra estimated from the blockers' depth)
enum class ShadowFilter { kPcf, kNone, kPcss };
// "zpass" counts crossings from the eye to the point, "zfail" from the point away from the eye
// to infinity.
enum class VolumeCounting { kZpass, kZfail };

// The scene's names of each option, in the order the docs list them.
const NamedValues<ShadowMethod>& shadow_method_names();  // the techniques' (shadow_factory.cpp)
const NamedValues<ShadowFilter>& shadow_filter_names();
const NamedValues<VolumeCounting>& volume_counting_names();

struct ShadowSettings {
  ShadowMethod method = reference_shadow_method();
  // Shadow maps (methods "map" and "hybrid"); resolution also sizes "projective" images:
  int resolution = 2048;       // texels per side (per cube face for point lights)
  float constant_bias = 0.0f;  // world units subtracted from the compared depth
  float slope_bias = 1.0f;     // texels of depth per unit tan(angle to the light)
  float normal_offset = 1.0f;  // texels the lookup point moves along the surface normal
  ShadowFilter filter = ShadowFilter::kPcf;
  int pcf_size = 5;  // odd kernel width in texels
  // Hybrid: a lookup is unsure (and traced) when it is fractional or a tap's stored depth is
  // within band * max(total bias, texel size) of its threshold.
  float band = 0.5f;
  // Shadow volumes (method "volume").
  VolumeCounting counting = VolumeCounting::kZpass;
  // The objects that cast (volume: empty is every object; planar: empty is every object but
  // the receiver; projective: required) and those that receive (planar: exactly one, flat;
  // projective: empty is every object that is not an occluder).
  std::vector<std::string> occluders, receivers;
  // Planar shadows: the plane they fall on (with it, the one receiver); read for every method.
  std::string receiver;
};

}  // namespace mapray
