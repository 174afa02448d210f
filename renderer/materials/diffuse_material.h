// A Lambertian surface: albedo (linear RGB in [0, 1]) times an optional albedo texture.
#pragma once

#include <memory>

#include "renderer/materials/material.h"

namespace mapray {

class DiffuseMaterial final : public Material {
 public:
  // With a texture, the albedo multiplies it (glTF's base colour factor).
  DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture);

  HitFields hit_fields() const override { return texture_ ? kHitUv : 0u; }
  bool uses_footprint() const override { return texture_ && texture_->uses_footprint(); }
  bool lit_by_lights() const override { return true; }
  void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries, bool levels,
             std::span<Shading> shading) const override;

 private:
  glm::vec3 albedo_;
  std::shared_ptr<const Texture> texture_;
};

}  // namespace mapray
