// A rect light's samples W queries at a time (rect_light.h): sample_one_point's arithmetic lane
// by lane, operation for operation (simd_lanes.h), in AVX-512 (16 lanes) or AVX2 (8 lanes) code
// chosen at run time. A shading point asks for all its strata at once, so the spans are long.
#include <cmath>

#include "renderer/core/simd_lanes.h"
#include "renderer/lights/rect_light.h"

#pragma GCC diagnostic ignored "-Wpsabi"  // the lane helpers always inline

namespace mapray {

template <int W>
[[gnu::always_inline]] inline void RectLight::wide_samples(const LightQuery* queries,
                                                           LightAnswer* answers) const {
  using F = typename Lanes<W>::F;
  using I = typename Lanes<W>::I;
  F px, py, pz, ux, uy;
  I index;
  for (int l = 0; l < W; ++l) {
    const LightQuery& q = queries[l];
    px[l] = q.p.x, py[l] = q.p.y, pz[l] = q.p.z;
    ux[l] = q.u.x, uy[l] = q.u.y;
    index[l] = q.index;
  }
  // stratified_sample(): the stratum's cell, jittered.
  const I col = index % strata_.x, row = index / strata_.x;
  const F sx = (__builtin_convertvector(col, F) + ux) / static_cast<float>(strata_.x);
  const F sy = (__builtin_convertvector(row, F) + uy) / static_cast<float>(strata_.y);
  // The point on the light: position + (s - 0.5) edge_u + (t - 0.5) edge_v, left to right.
  const F a = sx - 0.5f, b = sy - 0.5f;
  const F qx = (position_.x + a * edge_u_.x) + b * edge_v_.x;
  const F qy = (position_.y + a * edge_u_.y) + b * edge_v_.y;
  const F qz = (position_.z + a * edge_u_.z) + b * edge_v_.z;
  const F tx = qx - px, ty = qy - py, tz = qz - pz;
  const F dist2 = (tx * tx + ty * ty) + tz * tz;
  F dist;
  for (int l = 0; l < W; ++l) dist[l] = std::sqrt(dist2[l]);
  const F wx = tx / dist, wy = ty / dist, wz = tz / dist;
  const F cos_light = ((-wx) * axis_.x + (-wy) * axis_.y) + (-wz) * axis_.z;
  // As the scalar returns: nothing where the point is the sample or behind the emitter.
  const I reached = (dist2 > 0.0f) & ~(cos_light <= 0.0f);
  // light_weight(radiance, cos_light area, dist2 samples).
  const F scale = (cos_light * area_) / (dist2 * static_cast<float>(sample_count()));
  const F rx = light_weight_lanes<F, I>(radiance_.x, scale);
  const F ry = light_weight_lanes<F, I>(radiance_.y, scale);
  const F rz = light_weight_lanes<F, I>(radiance_.z, scale);
  for (int l = 0; l < W; ++l) {
    LightAnswer& answer = answers[l];
    answer = LightAnswer{};
    if (!reached[l]) continue;
    answer.sample.position = {qx[l], qy[l], qz[l]};
    answer.sample.wi = {wx[l], wy[l], wz[l]};
    answer.sample.distance = dist[l];
    answer.weight = {rx[l], ry[l], rz[l]};
    answer.reached = true;
  }
}

[[gnu::target("avx512f")]] void RectLight::wide_samples_16(const LightQuery* queries,
                                                           LightAnswer* answers) const {
  wide_samples<16>(queries, answers);
}

[[gnu::target("avx2")]] void RectLight::wide_samples_8(const LightQuery* queries,
                                                       LightAnswer* answers) const {
  wide_samples<8>(queries, answers);
}

}  // namespace mapray
