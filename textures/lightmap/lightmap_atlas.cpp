#include "textures/lightmap/lightmap_atlas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <utility>

#include "renderer/core/closest_point.h"
#include "renderer/core/ray.h"

namespace mapray {

namespace {

// Normals this close are one plane (with a shared edge, the triangles are then coplanar).
constexpr float kCoplanarCosine = 1.0f - 1e-5f;
// How far (relative to the coordinates) a chart's corners may lie off its plane.
constexpr float kPlaneTolerance = 1e-5f;
// A chart direction is tried per edge of its first triangles, up to this many.
constexpr size_t kMaxFitDirections = 48;

using PointKey = std::array<uint32_t, 3>;

PointKey point_key(const glm::vec3& p) {
  PointKey key;
  std::memcpy(key.data(), &p, sizeof(key));
  return key;
}

}  // namespace

LightMapAtlas::LightMapAtlas(std::shared_ptr<const TriangleMesh> mesh, float luxel_size,
                             double max_luxels)
    : mesh_(std::move(mesh)) {
  make_charts();
  for (LightMapChart& chart : charts_) fit_rectangle(chart);
  pack(luxel_size, max_luxels);
}

// Each chart grows from its first triangle across shared edges, taking a neighbour only when
// it lies in the first triangle's plane (its normal within kCoplanarCosine of the seed's and its
// corners on the seed's plane), so that a finely curved mesh cannot drift into one flat chart.
void LightMapAtlas::make_charts() {
  const TriangleMesh& mesh = *mesh_;
  const size_t n = mesh.triangles.size();
  const auto corner = [&](uint32_t t, int k) -> const glm::vec3& {
    return mesh.positions[mesh.triangles[t][k]];
  };
  std::vector<glm::vec3> normals(n, glm::vec3(0.0f));
  std::map<std::pair<PointKey, PointKey>, uint32_t> edges;  // (from, to) → its triangle
  for (uint32_t t = 0; t < n; ++t) {
    const glm::vec3 c = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
    const float length = glm::length(c);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    normals[t] = c / length;
    for (int e = 0; e < 3; ++e)
      edges.emplace(std::make_pair(point_key(corner(t, e)), point_key(corner(t, (e + 1) % 3))), t);
  }
  chart_of_triangle_.assign(n, kNoChart);
  std::vector<uint32_t> queue;
  for (uint32_t seed = 0; seed < n; ++seed) {
    if (chart_of_triangle_[seed] != kNoChart || normals[seed] == glm::vec3(0.0f)) continue;
    const uint32_t chart = static_cast<uint32_t>(charts_.size());
    charts_.emplace_back();
    const glm::vec3 normal = normals[seed];
    const float offset = glm::dot(normal, corner(seed, 0));
    charts_.back().normal = normal;
    const auto in_plane = [&](uint32_t t) {
      if (!(glm::dot(normals[t], normal) > kCoplanarCosine)) return false;
      for (int k = 0; k < 3; ++k) {
        const glm::vec3& p = corner(t, k);
        if (std::abs(glm::dot(normal, p) - offset) > kPlaneTolerance * (1.0f + max_abs(p)))
          return false;
      }
      return true;
    };
    chart_of_triangle_[seed] = chart;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const uint32_t t = queue.back();
      queue.pop_back();
      charts_[chart].triangles.push_back(t);
      for (int e = 0; e < 3; ++e) {
        // A neighbour wound the same way runs the shared edge the other way round.
        const auto other = edges.find({point_key(corner(t, (e + 1) % 3)), point_key(corner(t, e))});
        if (other == edges.end()) continue;
        const uint32_t u = other->second;
        if (chart_of_triangle_[u] != kNoChart || normals[u] == glm::vec3(0.0f) || !in_plane(u))
          continue;
        chart_of_triangle_[u] = chart;
        queue.push_back(u);
      }
    }
    std::sort(charts_[chart].triangles.begin(), charts_[chart].triangles.end());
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
    // Projected onto the chart's plane, as the rectangle is.
    area += 0.5 * std::abs(glm::dot(glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                               mesh.positions[tri.z] - mesh.positions[tri.x]),
                                    n));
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
    chart.back_u = chart.axis_u, chart.back_v = chart.axis_v;  // orthonormal
    chart.tap_min = glm::ivec2(-kGutter), chart.tap_max = chart.luxels + kGutter - 1;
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
  const glm::vec2 d = ab - chart.offset;
  const glm::vec3 p = chart.origin + d.x * chart.back_u + d.y * chart.back_v;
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

size_t LightMapAtlas::baked_luxel_count() const {
  size_t count = 0;
  if (file_layout()) {
    for (uint32_t chart : owner_) count += chart != kNoChart;
    return count;
  }
  for (const LightMapChart& chart : charts_)
    count += size_t(chart.luxels.x + 2 * kGutter) * size_t(chart.luxels.y + 2 * kGutter);
  return count;
}

size_t LightMapAtlas::memory_bytes() const {
  size_t bytes = (chart_of_triangle_.size() + owner_.size()) * sizeof(uint32_t) +
                 charts_.size() * sizeof(LightMapChart);
  for (const LightMapChart& chart : charts_) bytes += chart.triangles.size() * sizeof(uint32_t);
  return bytes;
}

}  // namespace mapray
