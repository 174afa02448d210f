#include "renderer/parts/pixel_sums.h"

#include "renderer/integrator.h"

namespace mapray {

PixelSums add_pixel_sums(const PixelSums& left, const PixelSums& right) {
  PixelSums sum = left;
  sum.radiance += right.radiance;
  sum.tally.primary_hits += right.tally.primary_hits;
  sum.tally.shaded += right.tally.shaded;
  sum.tally.textured += right.tally.textured;
  for (size_t c = 0; c < sum.channels.size(); ++c) sum.channels[c] += right.channels[c];
  return sum;
}

int PixelFinish::channel_count() const {
  return film_channel_count(light_samples.size(), mirror_channel);
}

void finish_pixel(const PixelFinish& finish, const glm::dvec3& sum, const PixelTally& tally,
                  float* out) {
  const int spp = finish.spp;
  float inv_spp = 1.0f / static_cast<float>(spp);
  out[kR] = static_cast<float>(sum.x / spp);
  out[kG] = static_cast<float>(sum.y / spp);
  out[kB] = static_cast<float>(sum.z / spp);
  out[kCoverage] = static_cast<float>(tally.shaded) * inv_spp;
  if (tally.primary_hits > 0) {
    float inv_hits = 1.0f / static_cast<float>(tally.primary_hits);
    out[kDepth] *= inv_hits;
    glm::vec3 n(out[kNormalX], out[kNormalY], out[kNormalZ]);
    float length = glm::length(n);
    if (length > 0.0f) n /= length;
    out[kNormalX] = n.x;
    out[kNormalY] = n.y;
    out[kNormalZ] = n.z;
  }
  if (tally.shaded > 0) {
    float inv_shaded = 1.0f / static_cast<float>(tally.shaded);
    if (tally.textured > 0) out[kLod] /= static_cast<float>(tally.textured);
    const size_t lights = finish.light_samples.size();
    float* visible = out + kFirstLight;
    float* reachable = visible + lights;
    for (size_t l = 0; l < lights; ++l) {
      visible[l] = reachable[l] > 0.0f ? visible[l] / reachable[l] : 0.0f;
      reachable[l] *= inv_shaded / static_cast<float>(finish.light_samples[l]);
    }
  }
  if (finish.mirror_channel) out[finish.channel_count() - 1] *= inv_spp;
}

}  // namespace mapray
