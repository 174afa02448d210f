// `type = "mirror"`: a perfect mirror, keys `reflectance` (linear RGB in [0, 1]) and
// `reflection = { method, map }`: along the mirrored direction, traced (the reference) or looked
// up in an environment map (textures/environment/environment_map.h) instead. The environment
// map declares the approximation (pipeline/approximations.cpp), since the map is what it costs.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "renderer/materials/material.h"
#include "renderer/materials/material_desc.h"
#include "textures/environment/environment_map.h"

namespace mapray {

// How a mirror finds what it reflects: a traced ray (the reference) or an environment map.
enum class ReflectionMethod { kRay, kEnvmap };

struct MirrorMaterialDesc final : MaterialDesc {
  glm::vec3 reflectance{1.0f};
  ReflectionMethod reflection = ReflectionMethod::kRay;
  std::string envmap;  // [envmaps.NAME]: kEnvmap's, or kept beside kRay for a sweep
  FileLoc reflection_loc;

  std::shared_ptr<const Material> make(const MaterialContext& context) const override;
  std::string reflection_map() const override;
  std::shared_ptr<const MaterialDesc> with_traced_reflections() const override;
  static std::shared_ptr<MaterialDesc> read(MaterialReading& reading);
};

class MirrorMaterial final : public Material {
 public:
  explicit MirrorMaterial(const glm::vec3& reflectance) : reflectance_(reflectance) {}
  // Reflections read `map` instead of being traced (set before the frame).
  void set_environment(std::shared_ptr<const EnvironmentMap> map) { map_ = std::move(map); }

  HitFields hit_fields() const override { return 0u; }
  // A trilinear map reads the reflected ray's footprint.
  bool uses_footprint() const override {
    return map_ && map_->filter() == EnvironmentMap::Filter::kTrilinear;
  }
  bool lit_by_lights() const override { return false; }
  void shade(std::span<SurfaceHit> hits, std::span<const TextureQuery>, bool,
             std::span<Shading> shading) const override {
    for (size_t i = 0; i < hits.size(); ++i) {
      shading[i].scattering = Scattering::kMirror;
      shading[i].reflectance = reflectance_;
      shading[i].environment = map_.get();
      shading[i].material = this;
    }
  }
  // The mirrored ray, from just off the surface, with its differential or cone reflected.
  void scatter(std::span<const SurfaceHit> hits, std::span<const uint32_t> which,
               std::span<TracedRay> rays) const override;

 private:
  glm::vec3 reflectance_;
  std::shared_ptr<const EnvironmentMap> map_;
};

}  // namespace mapray
