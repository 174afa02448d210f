#include "textures/lightmap/lightmap_atlas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>

#include "renderer/core/closest_point.h"

namespace mapray {

namespace {

// Normals this close are one plane (with a shared edge, the triangles are then coplanar).
constexpr float kCoplanarCosine = 1.0f - 1e-5f;
// A chart direction is tried per edge of its first triangles, up to this many.
constexpr size_t kMaxFitDirections = 48;

using PointKey = std::array<uint32_t, 3>;

PointKey point_key(const glm::vec3& p) {
  PointKey key;
  std::memcpy(key.data(), &p, sizeof(key));
  return key;
}

// Union-find over the triangles.
class Groups {
 public:
  explicit Groups(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  uint32_t find(uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<uint32_t> parent_;
};

}  // namespace

LightMapAtlas::LightMapAtlas(std::shared_ptr<const TriangleMesh> mesh, float luxel_size,
                             double max_luxels)
    : mesh_(std::move(mesh)) {
  make_charts();
  for (LightMapChart& chart : charts_) fit_rectangle(chart);
  pack(luxel_size, max_luxels);
}

void LightMapAtlas::make_charts() {
  const TriangleMesh& mesh = *mesh_;
  const size_t n = mesh.triangles.size();
  std::vector<glm::vec3> normals(n);
  chart_of_triangle_.assign(n, kNoChart);
  Groups groups(n);
  std::map<std::pair<PointKey, PointKey>, uint32_t> edges;  // (from, to) → its triangle
  for (uint32_t t = 0; t < n; ++t) {
    const glm::uvec3& tri = mesh.triangles[t];
    const glm::vec3 c = glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                   mesh.positions[tri.z] - mesh.positions[tri.x]);
    const float length = glm::length(c);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    normals[t] = c / length;
    for (int e = 0; e < 3; ++e) {
      const PointKey a = point_key(mesh.positions[tri[e]]);
      const PointKey b = point_key(mesh.positions[tri[(e + 1) % 3]]);
      // A neighbour wound the same way runs the shared edge the other way round.
      const auto other = edges.find({b, a});
      if (other != edges.end() && glm::dot(normals[other->second], normals[t]) > kCoplanarCosine)
        groups.join(other->second, t);
      edges.emplace(std::make_pair(a, b), t);
    }
  }
  std::map<uint32_t, uint32_t> chart_of_root;
  for (uint32_t t = 0; t < n; ++t) {
    if (normals[t] == glm::vec3(0.0f)) continue;
    const uint32_t root = groups.find(t);
    auto [found, added] = chart_of_root.emplace(root, static_cast<uint32_t>(charts_.size()));
    if (added) {
      charts_.emplace_back();
      charts_.back().normal = normals[root];
    }
    chart_of_triangle_[t] = found->second;
    charts_[found->second].triangles.push_back(t);
  }
}

// The smallest rectangle around the chart's corners whose side follows one of its edges.
void LightMapAtlas::fit_rectangle(LightMapChart& chart) const {
  const TriangleMesh& mesh = *mesh_;
  const glm::vec3 n = chart.normal;
  std::vector<glm::vec3> directions;
  for (uint32_t t : chart.triangles) {
    const glm::uvec3& tri = mesh.triangles[t];
    for (int e = 0; e < 3 && directions.size() < kMaxFitDirections; ++e) {
      glm::vec3 d = mesh.positions[tri[(e + 1) % 3]] - mesh.positions[tri[e]];
      d -= glm::dot(d, n) * n;
      const float length = glm::length(d);
      if (length > 0.0f) directions.push_back(d / length);
    }
    if (directions.size() >= kMaxFitDirections) break;
  }
  float best_area = std::numeric_limits<float>::infinity();
  double area = 0.0;
  for (uint32_t t : chart.triangles) {
    const glm::uvec3& tri = mesh.triangles[t];
    area += 0.5 * glm::length(glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                         mesh.positions[tri.z] - mesh.positions[tri.x]));
  }
  for (const glm::vec3& u : directions) {
    const glm::vec3 v = glm::cross(n, u);
    glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    for (uint32_t t : chart.triangles) {
      for (int k = 0; k < 3; ++k) {
        const glm::vec3& p = mesh.positions[mesh.triangles[t][k]];
        const glm::vec2 ab(glm::dot(p, u), glm::dot(p, v));
        lo = glm::min(lo, ab), hi = glm::max(hi, ab);
      }
    }
    const glm::vec2 extent = hi - lo;
    if (!(extent.x * extent.y < best_area)) continue;
    best_area = extent.x * extent.y;
    const glm::vec3& any = mesh.positions[mesh.triangles[chart.triangles[0]].x];
    chart.axis_u = u, chart.axis_v = v, chart.extent = extent;
    chart.origin = lo.x * u + lo.y * v + glm::dot(any, n) * n;
  }
  chart.rectangle = area >= (1.0 - 1e-4) * double(chart.extent.x) * double(chart.extent.y);
}

void LightMapAtlas::pack(float luxel_size, double max_luxels) {
  double needed = 0.0;
  for (LightMapChart& chart : charts_) {
    const glm::dvec2 count =
        glm::max(glm::ceil(glm::dvec2(chart.extent) / double(luxel_size)), glm::dvec2(1.0));
    needed += (count.x + 2 * kGutter) * (count.y + 2 * kGutter);
    if (needed > max_luxels) throw LightMapTooLarge(needed);
  }
  for (LightMapChart& chart : charts_) {
    chart.luxels = glm::ivec2(
        glm::max(glm::ceil(glm::dvec2(chart.extent) / double(luxel_size)), glm::dvec2(1.0)));
    chart.luxel_size = glm::vec2(chart.extent) / glm::vec2(chart.luxels);
    if (chart.extent.x <= 0.0f) chart.luxel_size.x = luxel_size;
    if (chart.extent.y <= 0.0f) chart.luxel_size.y = luxel_size;
    chart.luxels_per_unit = 1.0f / chart.luxel_size;
  }
  // Shelves as wide as a square atlas would be, tallest charts first.
  std::vector<size_t> order(charts_.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return charts_[a].luxels.y > charts_[b].luxels.y; });
  int widest = 0;
  for (const LightMapChart& chart : charts_) widest = std::max(widest, chart.luxels.x);
  width_ = std::max(widest + 2 * kGutter, static_cast<int>(std::ceil(std::sqrt(needed))));
  int x = 0, shelf_y = 0, shelf_height = 0;
  for (size_t i : order) {
    LightMapChart& chart = charts_[i];
    const glm::ivec2 size = chart.luxels + 2 * kGutter;
    if (x + size.x > width_) x = 0, shelf_y += shelf_height, shelf_height = 0;
    chart.corner = glm::ivec2(x, shelf_y) + kGutter;
    x += size.x;
    shelf_height = std::max(shelf_height, size.y);
  }
  height_ = shelf_y + shelf_height;
  if (double(width_) * double(height_) > max_luxels)
    throw LightMapTooLarge(double(width_) * double(height_));
}

glm::vec3 LightMapAtlas::surface_point(const LightMapChart& chart, glm::vec2 ab) const {
  if (chart.rectangle) ab = glm::clamp(ab, glm::vec2(0.0f), chart.extent);
  const glm::vec3 p = chart.origin + ab.x * chart.axis_u + ab.y * chart.axis_v;
  if (chart.rectangle) return p;
  const TriangleMesh& mesh = *mesh_;
  glm::vec3 best = p;
  float best_d2 = std::numeric_limits<float>::infinity();
  for (uint32_t t : chart.triangles) {
    const glm::uvec3& tri = mesh.triangles[t];
    const glm::vec3 q =
        closest_on_triangle(p, mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
    const float d2 = glm::dot(q - p, q - p);
    if (d2 < best_d2) best_d2 = d2, best = q;
    if (d2 == 0.0f) break;
  }
  return best;
}

size_t LightMapAtlas::memory_bytes() const {
  size_t bytes =
      chart_of_triangle_.size() * sizeof(uint32_t) + charts_.size() * sizeof(LightMapChart);
  for (const LightMapChart& chart : charts_) bytes += chart.triangles.size() * sizeof(uint32_t);
  return bytes;
}

}  // namespace mapray
