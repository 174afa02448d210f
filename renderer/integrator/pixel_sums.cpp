#include "renderer/integrator/pixel_sums.h"

#include <cstring>

#include "renderer/integrator/integrator.h"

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

size_t pixel_sums_words(size_t channels) {
  return 6 + (channels - kDepth) + 3;
}

void encode_pixel_sums(const PixelSums& sums, uint32_t* out) {
  for (int k = 0; k < 3; ++k) {
    uint64_t bits;
    std::memcpy(&bits, &sums.radiance[k], sizeof(bits));
    out[2 * k] = static_cast<uint32_t>(bits);
    out[2 * k + 1] = static_cast<uint32_t>(bits >> 32);
  }
  out += 6;
  for (const float value : sums.channels) std::memcpy(out++, &value, sizeof(float));
  out[0] = static_cast<uint32_t>(sums.tally.primary_hits);
  out[1] = static_cast<uint32_t>(sums.tally.shaded);
  out[2] = static_cast<uint32_t>(sums.tally.textured);
}

PixelSums decode_pixel_sums(const uint32_t* in, size_t channels) {
  PixelSums sums;
  for (int k = 0; k < 3; ++k) {
    const uint64_t bits = uint64_t(in[2 * k]) | (uint64_t(in[2 * k + 1]) << 32);
    std::memcpy(&sums.radiance[k], &bits, sizeof(bits));
  }
  in += 6;
  sums.channels.resize(channels - kDepth);
  for (float& value : sums.channels) std::memcpy(&value, in++, sizeof(float));
  sums.tally = {static_cast<int>(in[0]), static_cast<int>(in[1]), static_cast<int>(in[2])};
  return sums;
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
