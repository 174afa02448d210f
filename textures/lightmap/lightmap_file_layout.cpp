// LightMapAtlas::from_lightmap_uvs: a light map laid out by the mesh's own second uv set (glTF's
// TEXCOORD_1), as an artist or a tool unwrapped it, instead of generated charts.
#include <algorithm>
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
  const float a11 = glm::dot(e1, e1), a12 = glm::dot(e1, e2), a22 = glm::dot(e2, e2);
  const float world_det = a11 * a22 - a12 * a12;
  const float uv_det = d1.x * d2.y - d1.y * d2.x;
  if (!(glm::length(n) > 0.0f) || !(std::abs(world_det) > 0.0f) || !(std::abs(uv_det) > 0.0f) ||
      !std::isfinite(world_det * uv_det))
    return false;
  // (s, t) = barycentric steps along e1, e2 of a point in the plane; texels = ta + s d1 + t d2.
  const glm::vec3 r1 = (a22 * e1 - a12 * e2) / world_det, r2 = (a11 * e2 - a12 * e1) / world_det;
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

LightMapAtlas LightMapAtlas::from_lightmap_uvs(std::shared_ptr<const TriangleMesh> mesh, int size,
                                               double max_luxels) {
  if (double(size) * double(size) > max_luxels) throw LightMapTooLarge(double(size) * size);
  LightMapAtlas atlas;
  atlas.mesh_ = std::move(mesh);
  const TriangleMesh& m = *atlas.mesh_;
  atlas.width_ = atlas.height_ = size;
  atlas.chart_of_triangle_.assign(m.triangles.size(), kNoChart);
  atlas.owner_.assign(size_t(size) * size_t(size), kNoChart);
  std::vector<float> nearest(atlas.owner_.size(), std::numeric_limits<float>::infinity());
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    LightMapChart chart;
    if (!triangle_chart(m, t, size, chart)) continue;
    const uint32_t c = static_cast<uint32_t>(atlas.charts_.size());
    atlas.chart_of_triangle_[t] = c;
    const glm::uvec3& tri = m.triangles[t];
    const glm::vec2 a = m.lightmap_uvs[tri.x] * float(size),
                    b = m.lightmap_uvs[tri.y] * float(size),
                    cc = m.lightmap_uvs[tri.z] * float(size);
    const glm::vec2 lo = glm::min(a, glm::min(b, cc)) - float(kGutter);
    const glm::vec2 hi = glm::max(a, glm::max(b, cc)) + float(kGutter);
    const int x0 = std::max(0, int(std::floor(lo.x))),
              x1 = std::min(size - 1, int(std::floor(hi.x)));
    const int y0 = std::max(0, int(std::floor(lo.y))),
              y1 = std::min(size - 1, int(std::floor(hi.y)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const float d = distance_2d(glm::vec2(x, y) + 0.5f, a, b, cc);
        const size_t i = size_t(y) * size_t(size) + size_t(x);
        if (d <= float(kGutter) && d < nearest[i]) nearest[i] = d, atlas.owner_[i] = c;
      }
    }
    atlas.charts_.push_back(std::move(chart));
  }
  return atlas;
}

}  // namespace mapray
