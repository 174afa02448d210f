// A light's shadow settings as techniques read them: the scene's `shadow` table.
#pragma once

#include <string>

namespace mapray {

struct ShadowSettings {
  std::string method = "ray";  // a name from shadow_method_names()
  // Shadow maps (method "map"):
  int resolution = 2048;       // texels per side (per cube face for point lights)
  float constant_bias = 0.0f;  // world units subtracted from the compared depth
  float slope_bias = 1.0f;     // texels of depth per unit tan(angle to the light)
  float normal_offset = 1.0f;  // texels the lookup point moves along the surface normal
  std::string filter = "pcf";  // "none" (one texel) | "pcf" (percentage-closer, pcf_size²)
  int pcf_size = 5;            // odd kernel width in texels
};

}  // namespace mapray
