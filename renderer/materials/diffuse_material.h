// A Lambertian surface: albedo (linear RGB in [0, 1]) times an optional albedo texture, with
// an optional bump map (textures/bump.h) in its normal slot.
#pragma once

#include <memory>

#include "renderer/materials/material.h"
#include "textures/bump.h"

namespace mapray {

class DiffuseMaterial final : public Material {
 public:
  // With a texture, the albedo multiplies it (glTF's base colour factor).
  DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture,
                  BumpMap bump = {});

  HitFields hit_fields() const override;
  bool uses_footprint() const override;
  bool lit_by_lights() const override { return true; }
  void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries, bool levels,
             std::span<Shading> shading) const override;

 private:
  glm::vec3 albedo_;
  std::shared_ptr<const Texture> texture_;
  BumpMap bump_;  // bump_.height null: none
};

}  // namespace mapray
