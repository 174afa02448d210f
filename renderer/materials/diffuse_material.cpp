#include "renderer/materials/diffuse_material.h"

namespace mapray {

DiffuseMaterial::DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture)
    : albedo_(albedo), texture_(std::move(texture)) {}

void DiffuseMaterial::shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries,
                            bool levels, std::span<Shading> shading) const {
  for (size_t i = 0; i < hits.size(); ++i) {
    Shading& s = shading[i];
    s.scattering = Scattering::kDiffuse;
    s.albedo = albedo_;
    if (!texture_) continue;
    s.textured = true;
    if (levels) s.level = texture_->level(queries[i]);
    s.albedo = albedo_ * texture_->eval(queries[i]);
  }
}

}  // namespace mapray
