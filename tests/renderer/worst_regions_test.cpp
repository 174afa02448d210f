// worst_regions: the squares of largest summed error, worst first, disjoint.
#include <gtest/gtest.h>

#include "renderer/analysis/worst_regions.h"

namespace mapray {
namespace {

TEST(WorstRegions, FindsTheBrightSquaresWorstFirstAndDisjoint) {
  Image error(64, 48, {"e"});
  // A 4 x 4 patch of 1 at (40, 8) and a weaker 4 x 4 patch of 0.5 at (4, 30).
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      error.at(40 + x, 8 + y, 0) = 1.0f;
      error.at(4 + x, 30 + y, 0) = 0.5f;
    }
  const std::vector<ErrorRegion> worst = worst_regions(error, 3, 8);
  ASSERT_EQ(worst.size(), 2u);  // the rest of the image has no error
  // Each 8 x 8 square holds its whole patch: mean 16 / 64 and 8 / 64.
  EXPECT_DOUBLE_EQ(worst[0].mean_error, 16.0 / 64.0);
  EXPECT_DOUBLE_EQ(worst[1].mean_error, 8.0 / 64.0);
  const PixelRegion& a = worst[0].pixels;
  EXPECT_EQ(a.x1 - a.x0, 8);
  EXPECT_LE(a.x0, 40);
  EXPECT_GE(a.x1, 44);
  EXPECT_LE(a.y0, 8);
  EXPECT_GE(a.y1, 12);
  const PixelRegion& b = worst[1].pixels;
  EXPECT_LE(b.x0, 4);
  EXPECT_GE(b.x1, 8);
  const bool disjoint = a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
  EXPECT_TRUE(disjoint);
  EXPECT_TRUE(worst_regions(Image(16, 16, {"e"}), 3, 8).empty());  // identical images
}

}  // namespace
}  // namespace mapray
