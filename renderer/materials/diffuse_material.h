// `type = "diffuse"`: a Lambertian surface, keys `albedo` (linear RGB in [0, 1], or a texture's
// name) and `bump = { texture, scale, terminator }` (the approximation; its reference displaces
// every object of the material by the same height, refined below the pixels). The material
// multiplies an optional albedo texture, with an optional normal map (textures/normal_map.h, a
// glTF file's) and an optional bump map (textures/bump.h, applied after it) in its normal slot.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderer/materials/material.h"
#include "renderer/materials/material_desc.h"
#include "textures/bump.h"
#include "textures/normal_map.h"

namespace mapray {

// A colour that is either a constant or a named texture.
struct ColorParam {
  glm::vec3 value{0.8f};
  std::string texture;  // empty: constant
  FileLoc loc;
};

// A bump map: the height texture's name, empty for none.
struct BumpDesc {
  std::string texture;
  float scale = 1.0f;
  BumpTerminator terminator = BumpTerminator::kChiang;
  FileLoc loc;
};

struct DiffuseMaterialDesc final : MaterialDesc {
  ColorParam albedo;
  BumpDesc bump;

  std::shared_ptr<const Material> make(const MaterialContext& context) const override;
  void declare_approximation(const SceneDesc& scene,
                             std::vector<Approximation>& out) const override;
  std::vector<std::string> textures() const override;
  // A height field is no albedo.
  void check_textures(const TextureTable& textures) const override;
  static std::shared_ptr<MaterialDesc> read(MaterialReading& reading);
};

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
