// A light's shadow settings as techniques read them: the scene's `shadow` table.
#pragma once

#include <string>
#include <vector>

namespace mapray {

struct ShadowSettings {
  std::string method = "ray";  // a name from shadow_method_names()
  // Shadow maps (methods "map" and "hybrid"); resolution also sizes "projective" images:
  int resolution = 2048;       // texels per side (per cube face for point lights)
  float constant_bias = 0.0f;  // world units subtracted from the compared depth
  float slope_bias = 1.0f;     // texels of depth per unit tan(angle to the light)
  float normal_offset = 1.0f;  // texels the lookup point moves along the surface normal
  // "none" (one texel) | "pcf" (percentage-closer, pcf_size²) | "pcss" (rect lights: PCF over
  // the penumbra estimated from the blockers' depth)
  std::string filter = "pcf";
  int pcf_size = 5;  // odd kernel width in texels
  // Hybrid: a lookup is unsure (and traced) when it is fractional or a tap's stored depth is
  // within band * max(total bias, texel size) of its threshold.
  float band = 0.5f;
  // Shadow volumes (method "volume"): "zpass" counts crossings from the eye to the point,
  // "zfail" from the point away from the eye to infinity.
  std::string counting = "zpass";
  // The objects that cast (volume: empty is every object; planar: empty is every object but
  // the receiver; projective: required) and those that receive (planar: exactly one, flat;
  // projective: empty is every object that is not an occluder).
  std::vector<std::string> occluders, receivers;
};

}  // namespace mapray
