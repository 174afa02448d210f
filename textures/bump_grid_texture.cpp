// A grid of smooth bumps, point-sampled or box-filtered; see bump_grid_texture.h.
#include "textures/bump_grid_texture.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace mapray {

namespace {

// Stratified samples a side while the footprint spans less than kMeanBeyondCells cells.
constexpr int kSamplesPerSide = 4;
constexpr float kMeanBeyondCells = 2.0f;

}  // namespace

BumpGridTexture::BumpGridTexture(const Grid& grid, glm::vec2 uv_scale, Filter filter)
    : grid_(grid), uv_scale_(uv_scale), filter_(filter) {}

const NamedValues<BumpGridTexture::Filter>& BumpGridTexture::filter_names() {
  static const NamedValues<Filter> names = {{"box", Filter::kBox}, {"point", Filter::kPoint}};
  return names;
}

float BumpGridTexture::point(glm::vec2 uv) const {
  // In cells, in double: a tiled plane's cell indices grow past float's fraction bits.
  const double cx = double(uv.x) * double(uv_scale_.x) * double(grid_.cells.x);
  const double cy = double(uv.y) * double(uv_scale_.y) * double(grid_.cells.y);
  const double dx = cx - std::floor(cx) - 0.5, dy = cy - std::floor(cy) - 0.5;
  const double rho2 = (dx * dx + dy * dy) / (double(grid_.radius) * double(grid_.radius));
  if (!(rho2 < 1.0)) return 0.0f;
  const double dome = 1.0 - rho2;
  return static_cast<float>(double(grid_.amplitude) * dome * dome);
}

float BumpGridTexture::mean() const {
  // The dome's integral over its disc, pi R^2 / 3, over the unit cell.
  return grid_.amplitude * glm::pi<float>() * grid_.radius * grid_.radius / 3.0f;
}

float BumpGridTexture::height(const TextureQuery& query) const {
  if (filter_ == Filter::kPoint) return point(query.uv);
  const glm::vec2 extent = glm::abs(query.duv_dx) + glm::abs(query.duv_dy);  // in uv
  const glm::vec2 cells = extent * glm::abs(uv_scale_) * grid_.cells;
  if (!std::isfinite(cells.x) || !std::isfinite(cells.y) ||
      std::max(cells.x, cells.y) >= kMeanBeyondCells) {
    return mean();
  }
  glm::vec2 centre = query.footprint_centre_uv();
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) centre = query.uv;
  float sum = 0.0f;
  for (int i = 0; i < kSamplesPerSide; ++i) {
    for (int j = 0; j < kSamplesPerSide; ++j) {
      const glm::vec2 offset((float(i) + 0.5f) / kSamplesPerSide - 0.5f,
                             (float(j) + 0.5f) / kSamplesPerSide - 0.5f);
      sum += point(centre + offset * extent);
    }
  }
  return sum / float(kSamplesPerSide * kSamplesPerSide);
}

}  // namespace mapray
