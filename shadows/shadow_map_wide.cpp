// Shadow-map lookups W points at a time (shadow_map.h): the common case of a single perspective
// map (a spot light), one tap or a PCF kernel inside the map, as loops over the lanes that the
// compiler turns into AVX-512 (16 lanes) or AVX2 (8 lanes) code, chosen at run time. A lane the
// common case does not cover (off the map's edge, a receiver the kernel's linear depths do not
// fit) takes the scalar lookup.
//
// Every lane does the scalar lookup's arithmetic operation for operation, in the same order
// (glm's: a matrix times a vector is (m0 x + m1 y) + (m2 z + m3 w), a dot product (x + y) + z),
// and this file is compiled without floating-point contraction (no fused multiply-adds), so a
// lane's answer is the scalar answer bit for bit (a test checks every path against it).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "shadows/shadow_map.h"

// The lane helpers take and return vectors but always inline into the wide functions, so the
// ABI GCC warns about never applies.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace mapray {

template <int W>
[[gnu::always_inline]] inline void ShadowMap::wide_lookups(const ShadingPoint* points, int count,
                                                           float unsure_band, float* visible,
                                                           uint8_t* unsure) const {
  using F = typename Lanes<W>::F;
  using I = typename Lanes<W>::I;
  const Face& face = faces_[0];
  const glm::mat4& L = face.light_from_world;
  const glm::mat3& R = face.light_rotation;
  const glm::mat4& C = face.clip_from_world;
  const int n = resolution_;
  const int r = pcf_radius_;

  F px, py, pz, nx, ny, nz;
  I live;
  for (int l = 0; l < W; ++l) {
    const ShadingPoint& point = points[l < count ? l : 0];
    px[l] = point.position.x, py[l] = point.position.y, pz[l] = point.position.z;
    nx[l] = point.geometric_normal.x, ny[l] = point.geometric_normal.y;
    nz[l] = point.geometric_normal.z;
    live[l] = l < count ? -1 : 0;
  }
  // project(): the point in the light's view, turned to it, offset along its normal.
  const I finite = (px - px == 0.0f) & (py - py == 0.0f) & (pz - pz == 0.0f);
  const F vx = (L[0][0] * px + L[1][0] * py) + (L[2][0] * pz + L[3][0] * 1.0f);
  const F vy = (L[0][1] * px + L[1][1] * py) + (L[2][1] * pz + L[3][1] * 1.0f);
  const F vz = (L[0][2] * px + L[1][2] * py) + (L[2][2] * pz + L[3][2] * 1.0f);
  const F tx = -vx, ty = -vy, tz = -vz;
  const F length2 = (tx * tx + ty * ty) + tz * tz;
  F wx = (R[0][0] * nx + R[1][0] * ny) + R[2][0] * nz;
  F wy = (R[0][1] * nx + R[1][1] * ny) + R[2][1] * nz;
  F wz = (R[0][2] * nx + R[1][2] * ny) + R[2][2] * nz;
  F n_dot_l = (wx * tx + wy * ty) + wz * tz;
  const I away = n_dot_l < 0.0f;
  const F sx = away ? -nx : nx, sy = away ? -ny : ny, sz = away ? -nz : nz;
  wx = away ? -wx : wx, wy = away ? -wy : wy, wz = away ? -wz : wz;
  n_dot_l = away ? -n_dot_l : n_dot_l;
  const F texel = face.texel_per_depth * max_of<F>(-vz, F{} + 0.0f);
  const F offset = normal_offset_ * texel;
  const F qx = vx + wx * offset, qy = vy + wy * offset, qz = vz + wz * offset;
  const F ax = px + sx * offset, ay = py + sy * offset, az = pz + sz * offset;
  const F cx = (C[0][0] * ax + C[1][0] * ay) + (C[2][0] * az + C[3][0] * 1.0f);
  const F cy = (C[0][1] * ax + C[1][1] * ay) + (C[2][1] * az + C[3][1] * 1.0f);
  const F cw = (C[0][3] * ax + C[1][3] * ay) + (C[2][3] * az + C[3][3] * 1.0f);
  const F ndc_x = cx / cw, ndc_y = cy / cw;
  const F sin2 = max_of<F>(F{} + 0.0f, length2 - n_dot_l * n_dot_l);
  const F depth2 = (qx * qx + qy * qy) + qz * qz;
  F sin_length, depth;
  for (int l = 0; l < W; ++l) {
    sin_length[l] = std::sqrt(sin2[l]);
    depth[l] = std::sqrt(depth2[l]);
  }
  const F tan_theta =
      n_dot_l > 0.0f ? min_of<F>(sin_length / n_dot_l, F{} + kMaxBiasTan) : F{} + kMaxBiasTan;
  const I projected = live & finite & (length2 > 0.0f) & (cw > 0.0f) &
                      (abs_of<F, I>(ndc_x) <= 1.0f) & (abs_of<F, I>(ndc_y) <= 1.0f);
  const F bias = constant_bias_ + slope_bias_ * texel * tan_theta;
  // lookup()'s band: unsure_band * max(total bias, texel), when the hybrid asks.
  const F band = unsure ? unsure_band * max_of(bias, texel) : F{} + 0.0f;

  // The centre texel.
  const F fi_raw = (ndc_x + 1.0f) * 0.5f * static_cast<float>(n);
  const F fj_raw = (ndc_y + 1.0f) * 0.5f * static_cast<float>(n);
  F fi, fj;
  for (int l = 0; l < W; ++l) {
    fi[l] = projected[l] ? std::floor(fi_raw[l]) : 0.0f;
    fj[l] = projected[l] ? std::floor(fj_raw[l]) : 0.0f;
  }
  I ci = __builtin_convertvector(fi, I), cj = __builtin_convertvector(fj, I);
  ci = ci < 0 ? 0 : ci, cj = cj < 0 ? 0 : cj;
  ci = ci > n - 1 ? n - 1 : ci, cj = cj > n - 1 ? n - 1 : cj;
  const float* map = face.depth.data();

  if (r == 0) {  // one tap
    F stored;
    for (int l = 0; l < W; ++l) stored[l] = map[static_cast<size_t>(cj[l]) * n + ci[l]];
    const F threshold = depth - bias;
    const F result = stored >= threshold ? F{} + 1.0f : F{} + 0.0f;
    const I near = abs_of<F, I>(stored - threshold) < band;
    for (int l = 0; l < count; ++l) visible[l] = projected[l] ? result[l] : 1.0f;
    if (unsure) {
      for (int l = 0; l < count; ++l) unsure[l] = projected[l] && near[l];
    }
    return;
  }

  // kernel_lookup(): the receiver plane's depth per tap, linear across the kernel.
  const float scale = 2.0f / n;
  const F plane_offset = (qx * wx + qy * wy) + qz * wz;
  const F w = -qz;
  const I tilted = plane_offset < -1e-6f * w;
  const F k = face.tan_half_fov * w;
  const F ratio = depth / plane_offset;
  const F gx = tilted ? k * (qx / depth - wx * ratio) : F{} + 0.0f;
  const F gy = tilted ? k * (qy / depth - wy * ratio) : F{} + 0.0f;
  const F max_change = (r + 1) * 1.5f * texel * kMaxBiasTan;
  const F step_i = gx * scale, step_j = gy * scale;
  const F fci = __builtin_convertvector(ci, F), fcj = __builtin_convertvector(cj, F);
  const F centre_depth = depth + gx * ((fci + 0.5f) * scale - 1.0f - ndc_x) +
                         gy * ((fcj + 0.5f) * scale - 1.0f - ndc_y);
  const I inside = (ci >= r) & (ci + r < n) & (cj >= r) & (cj + r < n);
  const F spread = (abs_of<F, I>(step_i) + abs_of<F, I>(step_j)) * static_cast<float>(r);
  const I common = projected & inside & (abs_of<F, I>(centre_depth - depth) + spread <= max_change);
  const F first = centre_depth - (step_i + step_j) * static_cast<float>(r) - bias;
  // Lanes off the common case read a harmless corner and are answered by the scalar lookup.
  const I corner = common ? (cj - r) * n + (ci - r) : I{} + 0;
  I lit = I{} + 0;
  I near = I{} + 0;  // a tap within the band of its threshold (0 or -1)
  for (int j = 0; j <= 2 * r; ++j) {
    const F row_first = first + step_j * static_cast<float>(j);
    for (int t = 0; t <= 2 * r; ++t) {
      const F threshold = row_first + step_i * static_cast<float>(t);
      F stored;
      for (int l = 0; l < W; ++l) stored[l] = map[static_cast<size_t>(corner[l]) + j * n + t];
      lit -= stored >= threshold;  // a passing lane is -1
      if (unsure) near |= abs_of<F, I>(stored - threshold) < band;
    }
  }
  const int taps = (2 * r + 1) * (2 * r + 1);
  for (int l = 0; l < count; ++l) {
    Lookup answer{1.0f, false};
    if (common[l]) {
      answer.visibility = static_cast<float>(lit[l]) / static_cast<float>(taps);
      answer.unsure = unsure && (near[l] != 0 || (lit[l] != 0 && lit[l] != taps));
    } else if (projected[l]) {
      answer = lookup(points[l], unsure ? unsure_band : -1.0f);
    }
    visible[l] = answer.visibility;
    if (unsure) unsure[l] = answer.unsure;
  }
}

[[gnu::target("avx512f")]] void ShadowMap::wide_lookups_16(const ShadingPoint* points, int count,
                                                           float unsure_band, float* visible,
                                                           uint8_t* unsure) const {
  wide_lookups<16>(points, count, unsure_band, visible, unsure);
}

[[gnu::target("avx2")]] void ShadowMap::wide_lookups_8(const ShadingPoint* points, int count,
                                                       float unsure_band, float* visible,
                                                       uint8_t* unsure) const {
  wide_lookups<8>(points, count, unsure_band, visible, unsure);
}

}  // namespace mapray
