// The bump grid height field: its domes where they are, its filter's mean from afar, and a
// filtered lookup close to the average of exact ones over the footprint.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "textures/bump_grid_texture.h"

namespace mapray {
namespace {

TextureQuery query_at(glm::vec2 uv, glm::vec2 footprint) {
  TextureQuery q;
  q.uv = uv;
  q.duv_dx = {footprint.x, 0.0f};
  q.duv_dy = {0.0f, footprint.y};
  return q;
}

// Cells of 1/4 (4 a unit of uv): a dome of height 2 at each cell's centre, falling as
// (1 - (r/R)^2)^2 to 0 at R = 0.3 cells, flat between.
TEST(BumpGrid, DomesSitAtTheCellCentres) {
  const BumpGridTexture grid({2.0f, glm::vec2(4.0f), 0.3f}, glm::vec2(1.0f),
                             BumpGridTexture::Filter::kPoint);
  EXPECT_FLOAT_EQ(grid.point({0.125f, 0.375f}), 2.0f);     // a centre
  EXPECT_FLOAT_EQ(grid.point({0.0f, 0.0f}), 0.0f);         // a corner, between domes
  const float r = 0.15f;                                    // half the radius, in cells
  const float expected = 2.0f * (1.0f - 0.25f) * (1.0f - 0.25f);
  EXPECT_NEAR(grid.point({0.125f + r / 4.0f, 0.375f}), expected, 1e-5f);
  EXPECT_FLOAT_EQ(grid.point({0.125f + 1.0f, 0.375f - 2.0f}), 2.0f);  // it tiles
}

// Box filtering: a footprint of many cells sees the exact mean, 2 pi R^2 / 3 for height 2;
// one of about a cell is near the average of a fine grid of exact lookups over it.
TEST(BumpGrid, BoxFilterFadesToTheMean) {
  const BumpGridTexture grid({2.0f, glm::vec2(4.0f), 0.3f}, glm::vec2(1.0f),
                             BumpGridTexture::Filter::kBox);
  EXPECT_NEAR(grid.height(query_at({0.3f, 0.7f}, glm::vec2(3.0f))),
              2.0f * glm::pi<float>() * 0.09f / 3.0f, 1e-6f);
  const glm::vec2 centre(0.13f, 0.36f), footprint(0.25f);  // one cell
  double sum = 0.0;
  const int n = 200;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      sum += grid.point(centre + footprint * (glm::vec2(i + 0.5f, j + 0.5f) / float(n) - 0.5f));
  const float filtered = grid.height(query_at(centre, footprint));
  // 16 stratified samples of one dome against 40,000.
  EXPECT_NEAR(filtered, sum / (n * n), 0.02f) << filtered << " against " << sum / (n * n);
}

}  // namespace
}  // namespace mapray
