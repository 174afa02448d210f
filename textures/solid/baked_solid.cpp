// A procedural solid texture baked into a narrow-band grid; see baked_solid.h.
#include "textures/solid/baked_solid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mapray {

BakedSolidTexture::BakedSolidTexture(std::shared_ptr<const ProceduralSolidTexture> exact,
                                     float voxel_size, Sampling sampling)
    : exact_(std::move(exact)), voxel_size_(voxel_size), sampling_(sampling) {}

float BakedSolidTexture::sample_spacing() const {
  return 0.5f * voxel_size_;
}

float BakedSolidTexture::tolerance(float margin) const {
  // Every point of a triangle whose sides are at most d lies within d / sqrt(3) of a corner
  // (the equilateral triangle's circumradius), and the surface within `margin` of the
  // triangles; 1% more for rounding.
  return 1.01f * (sample_spacing() / std::sqrt(3.0f) + std::max(margin, 0.0f));
}

void BakedSolidTexture::bake(const std::vector<glm::vec3>& points, float margin) {
  const ProceduralSolidTexture& exact = *exact_;
  grid_ = VdbGrid::narrow_band(
      points, voxel_size_, sampling_, tolerance(margin),
      [&exact](const glm::vec3& p) { return exact.value_at(p, 0.0f); }, kBackground);
  reset_counts();
}

float BakedSolidTexture::sample(const glm::vec3& p) const {
  return grid_ ? grid_->sample(p, sampling_) : exact_->value_at(p, 0.0f);
}

float BakedSolidTexture::value(const TextureQuery& query) const {
  const glm::vec3 p = exact_->placement().point(query);
  if (!grid_) return exact_->value_at(p, 0.0f);
  if (!std::isfinite(p.x + p.y + p.z)) return kBackground;
  bool inside = false;
  const float value = grid_->sample(p, sampling_, &inside);
  if (!inside) count_outside();
  return std::clamp(value, 0.0f, 1.0f);  // quadratic overshoots
}

void BakedSolidTexture::eval_float(std::span<const TextureQuery> queries,
                                   std::span<float> out) const {
  if (grid_) count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = value(queries[i]);
}

void BakedSolidTexture::eval_rgb(std::span<const TextureQuery> queries,
                                 std::span<glm::vec3> out) const {
  if (grid_) count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = exact_->color(value(queries[i]));
}

void sample_triangles(const TriangleMesh& mesh, const glm::mat4& to_texture, float spacing,
                      std::vector<glm::vec3>& out) {
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a(to_texture * glm::vec4(mesh.positions[t.x], 1.0f));
    const glm::vec3 b(to_texture * glm::vec4(mesh.positions[t.y], 1.0f));
    const glm::vec3 c(to_texture * glm::vec4(mesh.positions[t.z], 1.0f));
    const float longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    const int n = std::max(1, int(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const float u = float(i) / float(n), v = float(j) / float(n);
        out.push_back(a + u * (b - a) + v * (c - a));
      }
    }
  }
}

double triangle_sample_count(const TriangleMesh& mesh, const glm::mat4& to_texture, float spacing) {
  double count = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a(to_texture * glm::vec4(mesh.positions[t.x], 1.0f));
    const glm::vec3 b(to_texture * glm::vec4(mesh.positions[t.y], 1.0f));
    const glm::vec3 c(to_texture * glm::vec4(mesh.positions[t.z], 1.0f));
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    const double n = std::max(1.0, std::ceil(longest / double(spacing)));
    count += (n + 1.0) * (n + 2.0) / 2.0;
  }
  return count;
}

double triangle_area(const TriangleMesh& mesh, const glm::mat4& to_texture) {
  double area = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a(to_texture * glm::vec4(mesh.positions[t.x], 1.0f));
    const glm::vec3 b(to_texture * glm::vec4(mesh.positions[t.y], 1.0f));
    const glm::vec3 c(to_texture * glm::vec4(mesh.positions[t.z], 1.0f));
    area += 0.5 * double(glm::length(glm::cross(b - a, c - a)));
  }
  return area;
}

}  // namespace mapray
