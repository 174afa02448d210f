// EWA (Heckbert 1989) over one texel grid; see ewa.h for the method and its failure modes.
#include "textures/ewa.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "textures/texture_filter.h"

namespace mapray {

namespace {

// The Gaussian weight exp(-alpha Q) - exp(-alpha), alpha = 2 (the boundary Q = 1 at two
// standard deviations), as (1 - Q) times a cubic fitted by least squares on [0, 1]: within
// 5.2e-4 of it (0.06% of the peak), exactly 0 on the boundary and continuous, so texels entering
// or leaving the ellipse as it moves change nothing abruptly (a stepwise table makes the average
// jump by fractions of a texel's weight, visible at small radii), and cheaper per texel than a
// table read (no float-int conversions). Q >= 1 (outside) weighs 0.
float gaussian_weight(float q) {
  q = std::min(q, 1.0f);
  const float cubic = ((-0.24734478f * q + 0.76782519f) * q - 1.12026383f) * q + 0.86414960f;
  return (1.0f - q) * cubic;
}

// Sums the weighted texels of an ellipse line by line. Lines run along the `inner` axis (x for
// rows, y for columns) and are stepped along the `outer` one: Q = qi ti^2 + qx ti to + qo to^2
// with ti, to the offsets from the centre (ci, co) in grid texels.
struct EllipseWalk {
  float ci, co;        // centre along the inner and outer axes
  float qi, qx, qo;    // the quadratic form in (inner, outer)
  float outer_extent;  // half the ellipse's size along the outer axis
  int inner_size, outer_size;
  int inner_stride, outer_stride;  // texels between neighbours along each axis
};

struct WeightedSum {
  glm::vec3 sum{0.0f};
  float weight = 0.0f;
  int count = 0;
};

WeightedSum walk_ellipse(const glm::vec3* texels, const EllipseWalk& e, WrapMode wrap) {
  WeightedSum result;
  const float inv_2a = 0.5f / e.qi;
  const float ddq = 2.0f * e.qi;
  const int o_first = int(std::ceil(e.co - e.outer_extent));
  const int o_last = int(std::floor(e.co + e.outer_extent));
  for (int o = o_first; o <= o_last; ++o) {
    const float to = float(o) - e.co;
    // Along the line Q = qi ti^2 + (qx to) ti + qo to^2; its span where Q < 1:
    const float bq = e.qx * to;
    const float cq = e.qo * to * to;
    const float disc = bq * bq - 4.0f * e.qi * (cq - 1.0f);
    if (!(disc > 0.0f)) continue;
    const float root = std::sqrt(disc);
    const int i_first = int(std::ceil(e.ci + (-bq - root) * inv_2a));
    const int i_last = int(std::floor(e.ci + (-bq + root) * inv_2a));
    if (i_last < i_first) continue;
    result.count += i_last - i_first + 1;
    const glm::vec3* line =
        texels + size_t(wrap_texel_index(o, e.outer_size, wrap)) * size_t(e.outer_stride);
    const float ti = float(i_first) - e.ci;
    float q = (e.qi * ti + bq) * ti + cq;
    float dq = e.qi * (2.0f * ti + 1.0f) + bq;  // Q(ti + 1) - Q(ti), itself growing by ddq
    if (i_first >= 0 && i_last < e.inner_size) {
      // The common case: the span lies inside the grid, no wrapping per texel.
      const glm::vec3* t = line + size_t(i_first) * size_t(e.inner_stride);
      for (int i = i_first; i <= i_last; ++i, t += e.inner_stride) {
        const float w = gaussian_weight(q);
        result.sum += w * *t;
        result.weight += w;
        q += dq;
        dq += ddq;
      }
    } else {
      for (int i = i_first; i <= i_last; ++i) {
        const float w = gaussian_weight(q);
        result.sum +=
            w * line[size_t(wrap_texel_index(i, e.inner_size, wrap)) * size_t(e.inner_stride)];
        result.weight += w;
        q += dq;
        dq += ddq;
      }
    }
  }
  return result;
}

float sanitize(float v) {
  if (std::isnan(v)) return 0.0f;
  return std::clamp(v, -kEwaMaxFootprintTexels, kEwaMaxFootprintTexels);
}

}  // namespace

EwaEllipse ewa_ellipse(glm::vec2 a, glm::vec2 b, float max_anisotropy) {
  a = {sanitize(a.x), sanitize(a.y)};
  b = {sanitize(b.x), sanitize(b.y)};
  // M M^T with M = [a b]: its eigenvalues are the squared semi-axes, its determinant det(M)^2.
  const float p = a.x * a.x + b.x * b.x;
  const float q = a.x * a.y + b.x * b.y;
  const float r = a.y * a.y + b.y * b.y;
  const float half_diff = 0.5f * (p - r);
  const float d = std::sqrt(half_diff * half_diff + q * q);
  const float major_sq = 0.5f * (p + r) + d;
  EwaEllipse e;
  if (!(major_sq > 0.0f)) return e;  // a zero footprint
  e.major_radius = std::sqrt(major_sq);
  // The product of the semi-axes is |det M|; this avoids the cancellation in (p + r) / 2 - d.
  const float area = std::abs(a.x * b.y - a.y * b.x);
  e.minor_radius = std::min(area / e.major_radius, e.major_radius);
  // Two forms of the major eigenvector, (major_sq - r, q) and (q, major_sq - p); the longer is
  // the one without cancellation.
  const glm::vec2 v1(d + half_diff, q);
  const glm::vec2 v2(q, d - half_diff);
  const glm::vec2 v = glm::dot(v1, v1) >= glm::dot(v2, v2) ? v1 : v2;
  const float len_sq = glm::dot(v, v);
  e.major_axis = len_sq > 0.0f ? v / std::sqrt(len_sq) : glm::vec2(1.0f, 0.0f);
  e.minor_radius = std::max(e.minor_radius, e.major_radius / max_anisotropy);
  return e;
}

glm::vec3 ewa_average(const TexelGrid& grid, glm::vec2 grid_per_level0, glm::vec2 s,
                      const EwaEllipse& ellipse, WrapMode wrap, int* texels_read) {
  // The ellipse in grid texels. With equal scales (every level of a power-of-two image) it is
  // the same ellipse scaled; otherwise its principal semi-axes, mapped per axis, are conjugate
  // semi-axes of the mapped ellipse, whose principal ones are found again.
  const glm::vec2 g = grid_per_level0;
  EwaEllipse mapped;
  if (g.x == g.y) {
    mapped = {ellipse.major_axis, g.x * ellipse.major_radius, g.x * ellipse.minor_radius};
  } else {
    const glm::vec2 e2_level0(-ellipse.major_axis.y, ellipse.major_axis.x);
    mapped =
        ewa_ellipse(g * (ellipse.major_radius * ellipse.major_axis),
                    g * (ellipse.minor_radius * e2_level0), std::numeric_limits<float>::infinity());
  }
  // At least one grid texel in every direction: then the ellipse holds the disc of radius 1
  // around its centre, and every point lies within sqrt(1/2) of a texel centre (Q <= 1/2).
  const float major = std::max(mapped.major_radius, 1.0f);
  const float minor = std::max(mapped.minor_radius, 1.0f);
  const glm::vec2 e1 = mapped.major_axis;
  const glm::vec2 e2(-e1.y, e1.x);
  // Q = d^T (e1 e1^T / major^2 + e2 e2^T / minor^2) d, d in grid texels: Q = qa dx^2 + qb dx dy
  // + qc dy^2.
  const float inv_major_sq = 1.0f / (major * major);
  const float inv_minor_sq = 1.0f / (minor * minor);
  const float qa = e1.x * e1.x * inv_major_sq + e2.x * e2.x * inv_minor_sq;
  const float qb = 2.0f * (e1.x * e1.y * inv_major_sq + e2.x * e2.y * inv_minor_sq);
  const float qc = e1.y * e1.y * inv_major_sq + e2.y * e2.y * inv_minor_sq;
  // Half-sizes of the ellipse: square roots of its covariance's diagonal.
  const float half_width = std::sqrt(major * major * e1.x * e1.x + minor * minor * e2.x * e2.x);
  const float half_height = std::sqrt(major * major * e1.y * e1.y + minor * minor * e2.y * e2.y);

  const float cx = s.x * float(grid.width) - 0.5f;  // texel centres at integers
  const float cy = s.y * float(grid.height) - 0.5f;
  // Walk along the longer side: the per-line cost (a square root, a span, a loop exit the branch
  // predictor misses) is then paid over as few lines as possible. Both orders read the same texels,
  // so the same cache lines.
  const bool rows = half_width >= half_height;
  const EllipseWalk walk =
      rows ? EllipseWalk{cx, cy, qa, qb, qc, half_height, grid.width, grid.height, 1, grid.width}
           : EllipseWalk{cy, cx, qc, qb, qa, half_width, grid.height, grid.width, grid.width, 1};
  const WeightedSum total = walk_ellipse(grid.texels, walk, wrap);
  if (texels_read) *texels_read = total.count;
  if (!(total.weight > 0.0f)) {
    // Unreachable for finite input (see the one-texel floor); the nearest texel keeps it finite.
    const int x = wrap_texel_index(int(std::floor(cx + 0.5f)), grid.width, wrap);
    const int y = wrap_texel_index(int(std::floor(cy + 0.5f)), grid.height, wrap);
    return grid.at(x, y);
  }
  return total.sum / total.weight;
}

}  // namespace mapray
