// Where a light map's luxels lie on a mesh: planar charts packed into one atlas (the lecture's
// "texture mapping in Quake: textures and light maps", a light map being one unique texel grid
// over every surface, beside the tiled detail textures).
//
// Method: a chart grows from a triangle across shared edges (equal end points) to neighbours
// that lie in that first triangle's plane, so each chart is planar. A chart lies on the smallest
// bounding rectangle found among its edges' directions (a box face's own sides), cut into luxels of
// at most the asked size (stretched so that a whole number of them spans it), and gets kGutter
// luxels more on every side. Charts are packed onto shelves, tallest first. Every luxel of a
// chart's rectangle and gutter stands for a point clamped onto the chart (surface_point), so a
// filter reading past a chart's border reads its own border's light, never a neighbour chart's.
//
// Known failure modes: a curved mesh becomes one chart per triangle (or per flat patch), each
// with its own gutter;
// neighbouring charts do not share luxels, so their common edge can disagree (a seam).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"

namespace mapray {

struct LightMapChart {
  glm::vec3 origin{0.0f};                // world point of chart coordinates (0, 0)
  glm::vec3 axis_u{0.0f}, axis_v{0.0f};  // unit, in the chart's plane
  glm::vec3 normal{0.0f};           // unit: the side its triangles wind counter-clockwise around
  glm::vec2 extent{0.0f};           // world size along axis_u and axis_v
  glm::vec2 luxel_size{0.0f};       // world units per luxel along each axis
  glm::vec2 luxels_per_unit{0.0f};  // its inverse
  glm::ivec2 luxels{1};             // inside the chart, without its gutter
  glm::ivec2 corner{0};             // the atlas luxel of the chart's luxel (0, 0)
  bool rectangle = false;           // its triangles fill its rectangle
  std::vector<uint32_t> triangles;

  // World point p in chart coordinates (world units along axis_u and axis_v).
  glm::vec2 coordinates(const glm::vec3& p) const {
    const glm::vec3 d = p - origin;
    return {glm::dot(d, axis_u), glm::dot(d, axis_v)};
  }
};

// Thrown when the atlas would exceed its luxel cap (luxels: how many it would need).
struct LightMapTooLarge : std::length_error {
  LightMapTooLarge(double needed) : std::length_error("light map too large"), luxels(needed) {}
  double luxels;
};

class LightMapAtlas {
 public:
  static constexpr int kGutter = 2;  // enough for a bicubic filter's four taps
  static constexpr uint32_t kNoChart = std::numeric_limits<uint32_t>::max();

  // Charts for `mesh` (world space) at luxels of at most luxel_size world units. Throws
  // LightMapTooLarge beyond max_luxels.
  LightMapAtlas(std::shared_ptr<const TriangleMesh> mesh, float luxel_size, double max_luxels);

  int width() const { return width_; }
  int height() const { return height_; }
  size_t luxel_count() const { return size_t(width_) * size_t(height_); }
  const std::vector<LightMapChart>& charts() const { return charts_; }
  const TriangleMesh& mesh() const { return *mesh_; }
  // The chart triangle t lies on; kNoChart for a degenerate triangle.
  uint32_t chart_of(uint32_t triangle) const { return chart_of_triangle_[triangle]; }
  // The chart's point nearest to chart coordinates ab.
  glm::vec3 surface_point(const LightMapChart& chart, glm::vec2 ab) const;
  size_t memory_bytes() const;

 private:
  void make_charts();
  void fit_rectangle(LightMapChart& chart) const;
  void pack(float luxel_size, double max_luxels);

  std::shared_ptr<const TriangleMesh> mesh_;
  std::vector<LightMapChart> charts_;
  std::vector<uint32_t> chart_of_triangle_;
  int width_ = 0, height_ = 0;
};

}  // namespace mapray
