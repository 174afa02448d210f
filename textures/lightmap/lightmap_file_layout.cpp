// LightMapAtlas::from_lightmap_uvs: a light map laid out by the mesh's own second uv set (glTF's
// TEXCOORD_1), as an artist or a tool unwrapped it, instead of generated charts.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "textures/lightmap/lightmap_atlas.h"

namespace mapray {

namespace {

// Distance from q to triangle (a, b, c) in the plane: 0 inside.
float distance_2d(const glm::vec2& q, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
  const auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  const float area = cross(b - a, c - a);
  const float w0 = cross(b - q, c - q), w1 = cross(c - q, a - q), w2 = cross(a - q, b - q);
  if (area > 0.0f ? (w0 >= 0 && w1 >= 0 && w2 >= 0) : (w0 <= 0 && w1 <= 0 && w2 <= 0)) return 0.0f;
  const auto to_segment = [&](glm::vec2 p0, glm::vec2 p1) {
    const glm::vec2 d = p1 - p0;
    const float t = std::clamp(glm::dot(q - p0, d) / std::max(glm::dot(d, d), 1e-30f), 0.0f, 1.0f);
    return glm::length(q - (p0 + t * d));
  };
  return std::min({to_segment(a, b), to_segment(b, c), to_segment(c, a)});
}

// Triangle t's chart: the affine map from its plane to the atlas's texels and back.
bool triangle_chart(const TriangleMesh& mesh, uint32_t t, int size, LightMapChart& chart) {
  const glm::uvec3& tri = mesh.triangles[t];
  const glm::vec3 a = mesh.positions[tri.x], e1 = mesh.positions[tri.y] - a,
                  e2 = mesh.positions[tri.z] - a;
  const glm::vec2 ta = mesh.lightmap_uvs[tri.x] * float(size);
  const glm::vec2 d1 = mesh.lightmap_uvs[tri.y] * float(size) - ta,
                  d2 = mesh.lightmap_uvs[tri.z] * float(size) - ta;
  const glm::vec3 n = glm::cross(e1, e2);
  const float w = glm::dot(n, n);
  const float uv_det = d1.x * d2.y - d1.y * d2.x;
  if (!(w > 0.0f) || !(std::abs(uv_det) > 0.0f) || !std::isfinite(w * uv_det)) return false;
  // (s, t) = barycentric steps along e1, e2 of a point in the plane, by the dual basis
  // (cross products keep a sliver's map exact where a Gram determinant would cancel); texels =
  // ta + s d1 + t d2.
  const glm::vec3 r1 = glm::cross(e2, n) / w, r2 = glm::cross(n, e1) / w;
  chart.origin = a;
  chart.offset = ta;
  chart.axis_u = d1.x * r1 + d2.x * r2;
  chart.axis_v = d1.y * r1 + d2.y * r2;
  chart.back_u = (d2.y * e1 - d1.y * e2) / uv_det;
  chart.back_v = (d1.x * e2 - d2.x * e1) / uv_det;
  chart.normal = glm::normalize(n);
  chart.luxel_size = chart.luxels_per_unit = glm::vec2(1.0f);
  chart.luxels = glm::ivec2(size);
  chart.tap_max = glm::ivec2(size - 1);
  chart.triangles = {t};
  return true;
}

}  // namespace

double LightMapAtlas::lightmap_uv_size(const TriangleMesh& mesh, float luxel_size) {
  double world = 0.0, uv = 0.0;
  for (const glm::uvec3& tri : mesh.triangles) {
    const glm::vec3 a = mesh.positions[tri.x];
    world += 0.5 * glm::length(glm::cross(mesh.positions[tri.y] - a, mesh.positions[tri.z] - a));
    const glm::vec2 u = mesh.lightmap_uvs[tri.x], d1 = mesh.lightmap_uvs[tri.y] - u,
                    d2 = mesh.lightmap_uvs[tri.z] - u;
    uv += 0.5 * std::abs(double(d1.x) * d2.y - double(d1.y) * d2.x);
  }
  if (!(uv > 0.0) || !(world > 0.0)) return 1.0;
  return std::max(1.0, std::ceil(std::sqrt(world / uv) / double(luxel_size)));
}

// A triangle's corners in texels.
std::array<glm::vec2, 3> texel_corners(const TriangleMesh& mesh, uint32_t t, int size) {
  const glm::uvec3& tri = mesh.triangles[t];
  return {mesh.lightmap_uvs[tri.x] * float(size), mesh.lightmap_uvs[tri.y] * float(size),
          mesh.lightmap_uvs[tri.z] * float(size)};
}

// A gutter as wide as the taps reach: a bicubic lookup at a point reads texel centres up to
// kGutter away along each axis, so a texel whose centre lies within kGutter of a triangle along
// both axes (within kGutter * sqrt(2) in all) belongs to some triangle's gutter.
const float kGutterReach = float(LightMapAtlas::kGutter) * std::sqrt(2.0f);

// Far more texel visits than an unwrap's islands make (their boxes cover the atlas a few times
// over): overlapping or tiling uv (a TEXCOORD_0 copied over), refused before the work.
constexpr double kMaxCoverage = 16.0;

LightMapAtlas LightMapAtlas::from_lightmap_uvs(std::shared_ptr<const TriangleMesh> mesh, int size,
                                               double max_luxels) {
  if (double(size) * double(size) > max_luxels) throw LightMapTooLarge(double(size) * size);
  LightMapAtlas atlas;
  atlas.mesh_ = std::move(mesh);
  const TriangleMesh& m = *atlas.mesh_;
  atlas.width_ = atlas.height_ = size;
  atlas.chart_of_triangle_.assign(m.triangles.size(), kNoChart);
  atlas.owner_.assign(size_t(size) * size_t(size), kNoChart);
  // Each triangle's texels: its box grown by the gutter, inside the atlas; none for a box
  // outside it (the triangle is then not mapped: its lights are sampled).
  const auto box = [&](uint32_t t, glm::ivec2& lo, glm::ivec2& hi) {
    const std::array<glm::vec2, 3> c = texel_corners(m, t, size);
    const glm::vec2 low = glm::min(c[0], glm::min(c[1], c[2])) - kGutterReach;
    const glm::vec2 high = glm::max(c[0], glm::max(c[1], c[2])) + kGutterReach;
    const glm::vec2 limit = glm::vec2(float(size));
    lo = glm::ivec2(glm::floor(glm::clamp(low, glm::vec2(-1.0f), limit)));
    hi = glm::ivec2(glm::floor(glm::clamp(high, glm::vec2(-1.0f), limit)));
    lo = glm::max(lo, glm::ivec2(0)), hi = glm::min(hi, glm::ivec2(size - 1));
    return lo.x <= hi.x && lo.y <= hi.y;
  };
  double visits = 0.0;
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    glm::ivec2 lo, hi;
    if (box(t, lo, hi)) visits += double(hi.x - lo.x + 1) * double(hi.y - lo.y + 1);
  }
  if (visits > kMaxCoverage * double(size) * double(size) + 1e6)
    throw LightMapUvOverlap(visits / (double(size) * double(size)));
  std::vector<float> nearest(atlas.owner_.size(), std::numeric_limits<float>::infinity());
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    LightMapChart chart;
    glm::ivec2 lo, hi;
    if (!box(t, lo, hi) || !triangle_chart(m, t, size, chart)) continue;
    const uint32_t c = static_cast<uint32_t>(atlas.charts_.size());
    atlas.chart_of_triangle_[t] = c;
    const std::array<glm::vec2, 3> corner = texel_corners(m, t, size);
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        const float d = distance_2d(glm::vec2(x, y) + 0.5f, corner[0], corner[1], corner[2]);
        const size_t i = size_t(y) * size_t(size) + size_t(x);
        if (d <= kGutterReach && d < nearest[i]) nearest[i] = d, atlas.owner_[i] = c;
      }
    }
    atlas.charts_.push_back(std::move(chart));
  }
  return atlas;
}

}  // namespace mapray
