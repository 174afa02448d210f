// A Lambertian surface: albedo (linear RGB in [0, 1]) times an optional albedo texture, with
// an optional normal map (textures/normal_map.h, a glTF file's) and an optional bump map
// (textures/bump.h, applied after it) in its normal slot.
#pragma once

#include <memory>

#include "renderer/materials/material.h"
#include "textures/bump.h"
#include "textures/normal_map.h"

namespace mapray {

class DiffuseMaterial final : public Material {
 public:
  // With a texture, the albedo multiplies it (glTF's base colour factor).
  DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture,
                  BumpMap bump = {}, NormalMap normal_map = {});

  HitFields hit_fields() const override;
  bool uses_footprint() const override;
  bool lit_by_lights() const override { return true; }
  void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries, bool levels,
             std::span<Shading> shading) const override;

 private:
  glm::vec3 albedo_;
  std::shared_ptr<const Texture> texture_;
  BumpMap bump_;          // bump_.height null: none
  NormalMap normal_map_;  // normal_map_.texture null: none
};

}  // namespace mapray
