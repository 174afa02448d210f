// The silhouette split: pixels whose surfaces differ between two films (by depth), and the
// error held on and off them.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "renderer/analysis/silhouette_split.h"

namespace mapray {
namespace {

Image film(int width, int height, float depth, float radiance) {
  Image image(width, height, {"R", "G", "B", "depth"});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = radiance;
      image.at(x, y, 3) = depth;
    }
  }
  return image;
}

// An outline that moved: the approximation sees the far wall (depth 10) where the reference
// sees the object (depth 6) in column 0, a background (depth 0) where it sees the object in
// column 1, and the object 2% nearer (a displaced surface) everywhere else.
TEST(SilhouetteSplit, OutlinePixelsAreSilhouetteAndTheirErrorIsSplit) {
  Image approx = film(4, 2, 6.0f * 0.98f, 0.5f), reference = film(4, 2, 6.0f, 0.5f);
  for (int y = 0; y < 2; ++y) {
    approx.at(0, y, 3) = 10.0f;
    approx.at(1, y, 3) = 0.0f;
    for (int c = 0; c < 3; ++c) {
      approx.at(0, y, c) = 0.1f;  // 0.4 off on each channel
      approx.at(2, y, c) = 0.6f;  // an interior pixel 0.1 off
    }
  }
  const Image mask = silhouette_mask(approx, reference);
  for (int y = 0; y < 2; ++y) {
    EXPECT_EQ(mask.at(0, y, 0), 1.0f);
    EXPECT_EQ(mask.at(1, y, 0), 1.0f);
    EXPECT_EQ(mask.at(2, y, 0), 0.0f);
    EXPECT_EQ(mask.at(3, y, 0), 0.0f);
  }
  const SilhouetteSplit split = split_error(approx, reference, mask);
  EXPECT_EQ(split.pixels, 8);
  EXPECT_EQ(split.silhouette_pixels, 4);
  // Silhouette: two pixels 0.4 off, two exact; interior: two 0.1 off, two exact.
  EXPECT_NEAR(split.silhouette_rmse, std::sqrt(0.16 / 2.0), 1e-6);
  EXPECT_NEAR(split.interior_rmse, std::sqrt(0.01 / 2.0), 1e-6);
  EXPECT_NEAR(split.silhouette_share, 0.16 / 0.17, 1e-6);
}

// The error's sources: a reference whose interior is 0.1 darker than its own render without
// self-shadowing, an approximation equal to that second render there, and one silhouette
// pixel wrong by 0.2: the shares of silhouettes, self-shadowing and the rest follow.
TEST(SilhouetteSplit, ErrorSourcesAreSharesOfTheSquaredError) {
  Image approx = film(2, 1, 6.0f, 0.5f), reference = film(2, 1, 6.0f, 0.4f);
  const Image unshadowed = film(2, 1, 6.0f, 0.5f);
  approx.at(0, 0, 3) = 0.0f;  // pixel 0: the approximation sees the background
  for (int c = 0; c < 3; ++c) approx.at(0, 0, c) = 0.2f;
  const Image mask = silhouette_mask(approx, reference);
  ASSERT_EQ(mask.at(0, 0, 0), 1.0f);
  ASSERT_EQ(mask.at(1, 0, 0), 0.0f);
  const ErrorSources e = error_sources(approx, reference, unshadowed, mask);
  const double silhouette = 3 * 0.04, interior = 3 * 0.01;  // squared errors
  EXPECT_NEAR(e.silhouette, silhouette / (silhouette + interior), 1e-6);
  EXPECT_NEAR(e.self_shadowing, interior / (silhouette + interior), 1e-6);
  EXPECT_NEAR(e.self_occlusion_and_shading, 0.0, 1e-12);
}

TEST(SilhouetteSplit, IdenticalFilmsHaveNoSilhouetteNorShare) {
  const Image a = film(3, 3, 4.0f, 0.2f);
  const SilhouetteSplit split = split_error(a, a, silhouette_mask(a, a));
  EXPECT_EQ(split.silhouette_pixels, 0);
  EXPECT_EQ(split.silhouette_share, 0.0);
  EXPECT_EQ(split.interior_rmse, 0.0);
  EXPECT_THROW(silhouette_mask(a, film(2, 3, 4.0f, 0.2f)), std::invalid_argument);
  EXPECT_THROW(silhouette_mask(a, Image(3, 3, {"R", "G", "B"})), std::invalid_argument);
}

}  // namespace
}  // namespace mapray
