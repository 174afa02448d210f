#include "shadows/shadow_factory.h"

#include "shadows/hybrid_shadow.h"
#include "shadows/no_shadow.h"
#include "shadows/planar_shadow.h"
#include "shadows/projective_shadow.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_map.h"
#include "shadows/shadow_volume.h"

namespace mapray {

std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings) {
  switch (settings.method) {
    case ShadowMethod::kRay:
      return std::make_unique<RayShadow>();
    case ShadowMethod::kMap:
      return std::make_unique<ShadowMap>(settings);
    case ShadowMethod::kHybrid:
      return std::make_unique<HybridShadow>(settings);
    case ShadowMethod::kVolume:
      return std::make_unique<ShadowVolume>(settings);
    case ShadowMethod::kPlanar:
      return std::make_unique<PlanarShadow>(settings);
    case ShadowMethod::kProjective:
      return std::make_unique<ProjectiveShadow>(settings);
    case ShadowMethod::kNone:
      return std::make_unique<NoShadow>();
  }
  return nullptr;
}

uint64_t estimated_shadow_bytes(const ShadowSettings& settings, bool omnidirectional) {
  const uint64_t texels = uint64_t(settings.resolution) * uint64_t(settings.resolution);
  switch (settings.method) {
    case ShadowMethod::kMap:
    case ShadowMethod::kHybrid:
      return texels * sizeof(float) * (omnidirectional ? 6 : 1);
    case ShadowMethod::kProjective:
      return texels * sizeof(uint8_t);
    case ShadowMethod::kRay:
    case ShadowMethod::kVolume:
    case ShadowMethod::kPlanar:
    case ShadowMethod::kNone:
      return 0;
  }
  return 0;
}

}  // namespace mapray
