// No depth test at all (`shadow = { method = "none" }`): every point the light reaches is lit.
//
// What a projector is without a shadow map (the lecture's projective texturing alone): its
// image falls on every surface along its rays, not only the first, and a projector light
// without it also projects behind itself (renderer/lights/projector_light.h). Measured against
// exact rays like every other technique: its false-lit points are the occluded points it
// lights.
#pragma once

#include "shadows/shadow_technique.h"

namespace mapray {

class NoShadow final : public ShadowTechnique {
 public:
  void build(const ShadowBuildContext&) override {}
  void visibility(std::span<const ShadingPoint> points, std::span<const LightSample>,
                  std::span<float> visible, ShadowQueryStats&) const override {
    for (size_t i = 0; i < points.size(); ++i) visible[i] = 1.0f;
  }
  using ShadowTechnique::visibility;
  TechniqueStats stats() const override { return {}; }
  bool is_reference() const override { return false; }
  bool uses_light_sample() const override { return false; }

 protected:
  float visibility_at(const ShadingPoint&, const LightSample&, ShadowQueryStats&) const override {
    return 1.0f;
  }
};

}  // namespace mapray
