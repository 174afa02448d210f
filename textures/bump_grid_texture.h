// A height field in uv: a grid of smooth round bumps (rivets, studs), one per cell,
// h = amplitude * (1 - (r / R)^2)^2 within radius R of the cell's centre and 0 between them,
// with r the distance in cell widths. The lecture's other procedural bump: flat ground with
// sharp-edged features, where bump mapping's missing silhouettes and shadows show.
//
// Method: `point` evaluates the bump at the hit's uv (exact; the reference when supersampled).
// `box` averages the bumps over the box that bounds the pixel footprint: by 4 x 4 stratified
// samples while it spans under two cells, and by the exact mean over a cell
// (amplitude * pi R^2 / 3) beyond, so that the grid seen from afar fades to its mean.
// Known failure modes: the box bounds a slanted footprint by an axis-aligned one (overblur
// along diagonals); 16 samples alias a footprint of one to two cells a little; the switch to
// the mean at two cells is a step of at most the samples' error.
#pragma once

#include "renderer/core/named_values.h"
#include "textures/height_field.h"

namespace mapray {

class BumpGridTexture : public HeightField {
 public:
  enum class Filter { kPoint, kBox };
  static constexpr Filter kReferenceFilter = Filter::kPoint;
  // Scene names, the default (box) first.
  static const NamedValues<Filter>& filter_names();

  struct Grid {
    float amplitude = 1.0f;
    glm::vec2 cells{8.0f};  // bumps per unit of scaled u and v
    float radius = 0.35f;   // of a cell's width, in (0, 0.5]
  };
  BumpGridTexture(const Grid& grid, glm::vec2 uv_scale, Filter filter);

  bool uses_footprint() const override { return filter_ == Filter::kBox; }

  float height(const TextureQuery& query) const override;
  // The exact height at uv.
  float point(glm::vec2 uv) const;
  // The mean height over a cell.
  float mean() const;

 private:
  Grid grid_;
  glm::vec2 uv_scale_;
  Filter filter_;
};

}  // namespace mapray
