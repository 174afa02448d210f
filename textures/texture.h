// A colour texture evaluated at a hit, filtered over the hit's footprint.
#pragma once

#include <glm/glm.hpp>

namespace mapray {

// The footprint is computed once per hit by the integrator (from ray differentials) and handed
// to every lookup; no texture recomputes it.
struct TextureQuery {
  glm::vec2 uv{0.0f};
  glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};
  glm::vec3 p{0.0f};
  glm::vec3 dp_dx{0.0f}, dp_dy{0.0f};
};

class Texture {
 public:
  virtual ~Texture() = default;
  // Linear RGB.
  virtual glm::vec3 eval(const TextureQuery& query) const = 0;
  // The continuous mip level the lookup used (0 for unfiltered lookups), for the LOD AOV.
  virtual float level(const TextureQuery&) const { return 0.0f; }
  // Bytes held (pixels, pyramids), for the memory report.
  virtual size_t memory_bytes() const = 0;
};

}  // namespace mapray
