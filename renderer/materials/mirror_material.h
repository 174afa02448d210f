// A perfect mirror: reflectance (linear RGB in [0, 1]) along the mirrored direction.
#pragma once

#include "renderer/materials/material.h"

namespace mapray {

class MirrorMaterial final : public Material {
 public:
  explicit MirrorMaterial(const glm::vec3& reflectance) : reflectance_(reflectance) {}

  HitFields hit_fields() const override { return 0u; }
  bool uses_footprint() const override { return false; }
  bool lit_by_lights() const override { return false; }
  void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery>, bool,
             std::span<Shading> shading) const override {
    for (size_t i = 0; i < hits.size(); ++i) {
      shading[i].scattering = Scattering::kMirror;
      shading[i].reflectance = reflectance_;
    }
  }

 private:
  glm::vec3 reflectance_;
};

}  // namespace mapray
