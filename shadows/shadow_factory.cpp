#include "shadows/shadow_factory.h"

#include "shadows/hybrid_shadow.h"
#include "shadows/planar_shadow.h"
#include "shadows/projective_shadow.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_map.h"
#include "shadows/shadow_volume.h"

namespace mapray {

const std::vector<std::string>& shadow_method_names() {
  static const std::vector<std::string> names = {"ray",    "map",    "hybrid",
                                                 "volume", "planar", "projective"};
  return names;
}

std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings) {
  if (settings.method == "ray") return std::make_unique<RayShadow>();
  if (settings.method == "map") return std::make_unique<ShadowMap>(settings);
  if (settings.method == "hybrid") return std::make_unique<HybridShadow>(settings);
  if (settings.method == "volume") return std::make_unique<ShadowVolume>(settings);
  if (settings.method == "planar") return std::make_unique<PlanarShadow>(settings);
  if (settings.method == "projective") return std::make_unique<ProjectiveShadow>(settings);
  return nullptr;
}

}  // namespace mapray
