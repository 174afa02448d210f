#include "renderer/materials/diffuse_material.h"

#include "renderer/core/math_constants.h"

namespace mapray {

DiffuseMaterial::DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture,
                                 BumpMap bump, NormalMap normal_map)
    : albedo_(albedo),
      texture_(std::move(texture)),
      bump_(std::move(bump)),
      normal_map_(std::move(normal_map)) {}

HitFields DiffuseMaterial::hit_fields() const {
  HitFields fields = texture_ ? kHitUv : 0u;
  if (bump_.height || normal_map_.texture) fields |= kHitUv | kHitTangents;
  for (const Texture* t : {texture_.get(), bump_.height.get(), normal_map_.texture.get()})
    if (t && t->uses_object_point()) fields |= kHitObjectPoint;
  return fields;
}

bool DiffuseMaterial::uses_footprint() const {
  return (texture_ && texture_->uses_footprint()) ||
         (bump_.height && bump_.height->uses_footprint()) ||
         (normal_map_.texture && normal_map_.texture->uses_footprint());
}

void DiffuseMaterial::shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries,
                            bool levels, std::span<Shading> shading) const {
  for (size_t i = 0; i < hits.size(); ++i) {
    Shading& s = shading[i];
    s.scattering = Scattering::kDiffuse;
    s.brdf = albedo_ * kInvPi;  // Lambertian
    if (normal_map_.texture || bump_.height) s.smooth_normal = hits[i].shading_normal;
    if (normal_map_.texture) {
      hits[i].shading_normal = mapped_normal(normal_map_, hits[i], queries[i]);
      s.bump_shadowing = true;
    }
    if (bump_.height) {
      hits[i].shading_normal = bumped_normal(bump_, hits[i], queries[i]);
      s.bump_shadowing = bump_.terminator == BumpTerminator::kChiang;
    }
    if (!texture_) continue;
    s.textured = true;
    if (levels) s.level = texture_->level(queries[i]);
    s.brdf = albedo_ * texture_->eval(queries[i]) * kInvPi;
  }
}

}  // namespace mapray
