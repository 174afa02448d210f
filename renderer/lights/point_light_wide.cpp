// A point light's samples W queries at a time (point_light.h): the scalar sample's arithmetic
// lane by lane, operation for operation (simd_lanes.h), in AVX-512 (16 lanes) or AVX2 (8 lanes)
// code chosen at run time. Its divisions and square root, one of each per sample in the scalar
// loop, are what the wide loop shares across its lanes.
#include <cmath>

#include "renderer/core/simd_lanes.h"
#include "renderer/lights/point_light.h"

#pragma GCC diagnostic ignored "-Wpsabi"  // the lane helpers always inline

namespace mapray {

template <int W>
[[gnu::always_inline]] inline void PointLight::wide_samples(const LightQuery* queries,
                                                            LightAnswer* answers) const {
  using F = typename Lanes<W>::F;
  using I = typename Lanes<W>::I;
  F px, py, pz;
  for (int l = 0; l < W; ++l) {
    px[l] = queries[l].p.x, py[l] = queries[l].p.y, pz[l] = queries[l].p.z;
  }
  // sample_towards(): the way to the light, its length.
  const F tx = position_.x - px, ty = position_.y - py, tz = position_.z - pz;
  const F dist2 = (tx * tx + ty * ty) + tz * tz;
  const I reached = dist2 > 0.0f;
  F dist;
  for (int l = 0; l < W; ++l) dist[l] = std::sqrt(dist2[l]);
  const F wx = tx / dist, wy = ty / dist, wz = tz / dist;
  // light_weight(intensity, 1, dist2): the largest float where the scale overflows.
  const F scale = 1.0f / dist2;
  const F rx = light_weight_lanes<F, I>(intensity_.x, scale);
  const F ry = light_weight_lanes<F, I>(intensity_.y, scale);
  const F rz = light_weight_lanes<F, I>(intensity_.z, scale);
  for (int l = 0; l < W; ++l) {
    LightAnswer& a = answers[l];
    a.reached = reached[l] != 0;
    if (!a.reached) continue;  // as the scalar loop: the rest of the answer is not written
    a.sample.position = position_;
    a.sample.wi = {wx[l], wy[l], wz[l]};
    a.sample.distance = dist[l];
    a.weight = {rx[l], ry[l], rz[l]};
  }
}

[[gnu::target("avx512f")]] void PointLight::wide_samples_16(const LightQuery* queries,
                                                            LightAnswer* answers) const {
  wide_samples<16>(queries, answers);
}

[[gnu::target("avx2")]] void PointLight::wide_samples_8(const LightQuery* queries,
                                                        LightAnswer* answers) const {
  wide_samples<8>(queries, answers);
}

}  // namespace mapray
