#include "renderer/integrator/block_film.h"

#include <algorithm>
#include <cmath>

#include "renderer/integrator/film_channels.h"

namespace mapray {

namespace {

// The finishing loops, one channel over n pixels each, for the widest vectors the processor
// has (the compiler vectorises each clone for its target; every clone rounds alike, since
// nothing here contracts into a fused multiply-add). A lane never divides by zero: where
// finish_pixel would skip a division, the lane divides by one and the result is selected away.
[[gnu::target_clones("avx512f", "avx2", "default")]] void finish_lanes(
    int n, int spp, const double* radiance, const int* tallies, float* channel_sums,
    int channels, const int* light_samples, int lights, bool mirror_channel, float* rgbc) {
  constexpr int kStride = BlockFilm::kMaxPixels;
  const double spp_d = static_cast<double>(spp);
  const float inv_spp = 1.0f / static_cast<float>(spp);
  const int* hits = tallies;
  const int* shaded = tallies + kStride;
  const int* textured = tallies + 2 * kStride;
  for (int k = 0; k < 3; ++k)
    for (int p = 0; p < n; ++p)
      rgbc[k * kStride + p] = static_cast<float>(radiance[k * kStride + p] / spp_d);
  for (int p = 0; p < n; ++p) rgbc[3 * kStride + p] = static_cast<float>(shaded[p]) * inv_spp;
  if (channels <= kDepth) return;  // a colour-only film

  const auto sums = [&](int c) { return channel_sums + (c - kDepth) * kStride; };
  float* depth = sums(kDepth);
  float* nx = sums(kNormalX);
  float* ny = sums(kNormalY);
  float* nz = sums(kNormalZ);
  for (int p = 0; p < n; ++p) {
    const bool hit = hits[p] > 0;
    const float inv_hits = 1.0f / static_cast<float>(hit ? hits[p] : 1);
    depth[p] = hit ? depth[p] * inv_hits : depth[p];
    // glm::length: sqrt((x x + y y) + z z); glm's n /= length divides each component.
    const float length = std::sqrt((nx[p] * nx[p] + ny[p] * ny[p]) + nz[p] * nz[p]);
    const bool scale = hit && length > 0.0f;
    const float divisor = scale ? length : 1.0f;
    nx[p] = scale ? nx[p] / divisor : nx[p];
    ny[p] = scale ? ny[p] / divisor : ny[p];
    nz[p] = scale ? nz[p] / divisor : nz[p];
  }
  float* lod = sums(kLod);
  for (int p = 0; p < n; ++p) {
    const bool divide = shaded[p] > 0 && textured[p] > 0;
    const float divisor = static_cast<float>(divide ? textured[p] : 1);
    lod[p] = divide ? lod[p] / divisor : lod[p];
  }
  for (int l = 0; l < lights; ++l) {
    float* visible = sums(kFirstLight + l);
    float* reachable = sums(kFirstLight + lights + l);
    const float samples = static_cast<float>(light_samples[l]);
    for (int p = 0; p < n; ++p) {
      const bool lit = shaded[p] > 0;
      const float inv_shaded = 1.0f / static_cast<float>(lit ? shaded[p] : 1);
      const bool reaches = reachable[p] > 0.0f;
      const float v = visible[p] / (reaches ? reachable[p] : 1.0f);
      visible[p] = lit ? (reaches ? v : 0.0f) : visible[p];
      reachable[p] = lit ? reachable[p] * (inv_shaded / samples) : reachable[p];
    }
  }
  if (mirror_channel) {
    float* mirror = sums(channels - 1);
    for (int p = 0; p < n; ++p) mirror[p] *= inv_spp;
  }
}

}  // namespace

void BlockFilm::start(int pixels, int channels) {
  pixels_ = pixels;
  channels_ = channels;
  std::fill(radiance_.begin(), radiance_.end(), 0.0);
  channels_sums_.assign(static_cast<size_t>(std::max(channels - kDepth, 0)) * kMaxPixels, 0.0f);
  std::fill(tallies_.begin(), tallies_.end(), 0);
}

PixelSums BlockFilm::take(int p, SampleNode node) {
  PixelSums sums;
  sums.node = node;
  for (int k = 0; k < 3; ++k) {
    sums.radiance[k] = radiance(k)[p];
    radiance(k)[p] = 0.0;
  }
  sums.tally = {primary_hits()[p], shaded()[p], textured()[p]};
  primary_hits()[p] = shaded()[p] = textured()[p] = 0;
  sums.channels.resize(channels_ - kDepth);
  for (int c = kDepth; c < channels_; ++c) {
    sums.channels[c - kDepth] = channel(c)[p];
    channel(c)[p] = 0.0f;
  }
  return sums;
}

void BlockFilm::put(int p, const PixelSums& sums) {
  for (int k = 0; k < 3; ++k) radiance(k)[p] = sums.radiance[k];
  primary_hits()[p] = sums.tally.primary_hits;
  shaded()[p] = sums.tally.shaded;
  textured()[p] = sums.tally.textured;
  for (int c = kDepth; c < channels_; ++c) channel(c)[p] = sums.channels[c - kDepth];
}

void BlockFilm::finish(const PixelFinish& finish, float* const* outs) {
  finish_lanes(pixels_, finish.spp, radiance_.data(), tallies_.data(), channels_sums_.data(),
               channels_, finish.light_samples.data(),
               static_cast<int>(finish.light_samples.size()), finish.mirror_channel,
               finished_.data());
  const int finished = std::min(channels_, int(kDepth));  // R, G, B (and coverage)
  for (int p = 0; p < pixels_; ++p) {
    float* out = outs[p];
    for (int c = 0; c < finished; ++c) out[c] = finished_[c * kMaxPixels + p];
    for (int c = kDepth; c < channels_; ++c) out[c] = channel(c)[p];
  }
}

}  // namespace mapray
