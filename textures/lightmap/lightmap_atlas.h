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

// A planar piece of the surface and its affine map to the atlas: chart coordinates
// c(p) = offset + (axis_u . (p - origin), axis_v . (p - origin)), world units for a generated
// chart (unit axes, offset 0), texels of the file's layout for a TEXCOORD_1 triangle.
struct LightMapChart {
  glm::vec3 origin{0.0f};                // world point of chart coordinates `offset`
  glm::vec3 axis_u{0.0f}, axis_v{0.0f};  // in the chart's plane (unit for a generated chart)
  glm::vec3 back_u{0.0f}, back_v{0.0f};  // world step per chart unit along each coordinate
  glm::vec2 offset{0.0f};
  glm::vec3 normal{0.0f};           // unit: the side its triangles wind counter-clockwise around
  glm::vec2 extent{0.0f};           // world size along axis_u and axis_v
  glm::vec2 luxel_size{0.0f};       // world units per luxel along each axis
  glm::vec2 luxels_per_unit{0.0f};  // its inverse
  glm::ivec2 luxels{1};             // inside the chart, without its gutter
  glm::ivec2 corner{0};             // the atlas luxel of the chart's luxel (0, 0)
  // The luxels (chart-relative, inclusive) its lookups may tap: its own and its gutter's, or
  // the whole atlas of a file's layout.
  glm::ivec2 tap_min{0}, tap_max{0};
  bool rectangle = false;  // its triangles fill its rectangle
  std::vector<uint32_t> triangles;

  glm::vec2 coordinates(const glm::vec3& p) const {
    const glm::vec3 d = p - origin;
    return offset + glm::vec2(glm::dot(d, axis_u), glm::dot(d, axis_v));
  }
};

// Thrown when the atlas would exceed its luxel cap (luxels: how many it would need).
struct LightMapTooLarge : std::length_error {
  LightMapTooLarge(double needed) : std::length_error("light map too large"), luxels(needed) {}
  double luxels;
};

// Thrown when a TEXCOORD_1 layout's triangles cover the atlas `coverage` times over, as no
// light-map unwrap does (overlapping or tiling uv).
struct LightMapUvOverlap : std::invalid_argument {
  LightMapUvOverlap(double times)
      : std::invalid_argument("overlapping light-map uv"), coverage(times) {}
  double coverage;
};

class LightMapAtlas {
 public:
  static constexpr int kGutter = 2;  // enough for a bicubic filter's four taps
  static constexpr uint32_t kNoChart = std::numeric_limits<uint32_t>::max();

  // Charts for `mesh` (world space) at luxels of at most luxel_size world units. Throws
  // LightMapTooLarge beyond max_luxels.
  LightMapAtlas(std::shared_ptr<const TriangleMesh> mesh, float luxel_size, double max_luxels);
  // The layout of the mesh's own lightmap_uvs (TEXCOORD_1) on an atlas of size x size texels
  // (lightmap_file_layout.cpp): each triangle a chart. A texel belongs to the triangle its
  // centre lies in, or to the nearest within a bicubic lookup's reach (its gutter); others to
  // none. A triangle wholly outside the uv square gets no chart. Throws LightMapUvOverlap.
  static LightMapAtlas from_lightmap_uvs(std::shared_ptr<const TriangleMesh> mesh, int size,
                                         double max_luxels);
  // The atlas side a TEXCOORD_1 layout needs for texels of about luxel_size world units.
  static double lightmap_uv_size(const TriangleMesh& mesh, float luxel_size);

  // Whether the layout is the file's (TEXCOORD_1), whose texels owner() assigns.
  bool file_layout() const { return !owner_.empty(); }
  uint32_t owner(int x, int y) const { return owner_[size_t(y) * size_t(width_) + size_t(x)]; }
  // The luxels a bake fills: every chart's with its gutter, or a file layout's owned texels.
  size_t baked_luxel_count() const;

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

  LightMapAtlas() = default;

  std::shared_ptr<const TriangleMesh> mesh_;
  std::vector<LightMapChart> charts_;
  std::vector<uint32_t> chart_of_triangle_;
  std::vector<uint32_t> owner_;  // a file layout's chart per texel
  int width_ = 0, height_ = 0;
};

}  // namespace mapray
