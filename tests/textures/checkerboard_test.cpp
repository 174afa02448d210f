// CheckerboardTexture parity and ConstantTexture.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/errors.h"
#include "textures/checkerboard.h"
#include "textures/constant_texture.h"

namespace mapray {
namespace {

const glm::vec3 kA(0.9f, 0.8f, 0.7f);
const glm::vec3 kB(0.1f, 0.2f, 0.3f);

TEST(Checkerboard, ParityOfFloorSum) {
  const CheckerboardTexture unit(kA, kB);
  EXPECT_EQ(unit.lookup({0.25f, 0.25f}), kA);    // 0 + 0
  EXPECT_EQ(unit.lookup({1.25f, 0.25f}), kB);    // 1 + 0
  EXPECT_EQ(unit.lookup({1.25f, 1.75f}), kA);    // 1 + 1
  EXPECT_EQ(unit.lookup({-0.25f, 0.25f}), kB);   // -1 + 0
  EXPECT_EQ(unit.lookup({-0.25f, -0.25f}), kA);  // -1 + -1
  EXPECT_EQ(unit.lookup({-1.5f, 0.5f}), kA);     // -2 + 0
  EXPECT_EQ(unit.lookup({0.0f, 0.0f}), kA);      // floor: a square owns its lower edges
}

// A uv scaled past float's range (uv_scale near its maximum, uv past 1) has no square: point
// and box lookups read the board's mean, never NaN.
TEST(Checkerboard, OverflowingUvReadsTheMean) {
  const CheckerboardTexture board(kA, kB, {12.0f, -3.4e38f});
  const glm::vec3 mean = 0.5f * (kA + kB);
  EXPECT_EQ(board.lookup({0.5f, 1.5f}), mean);
  EXPECT_EQ(board.box_filtered({0.5f, 1.5f}, {0.01f, 0.01f}), mean);
  EXPECT_NE(board.lookup({0.5f, 0.5f}), mean);  // in range: a square's colour
}

TEST(Checkerboard, SquaresAreOneOverUvScale) {
  const CheckerboardTexture board(kA, kB, {4.0f, 2.0f});
  // Squares are 1/4 wide in u and 1/2 high in v.
  EXPECT_EQ(board.lookup({0.1f, 0.1f}), kA);
  EXPECT_EQ(board.lookup({0.3f, 0.1f}), kB);
  EXPECT_EQ(board.lookup({0.6f, 0.1f}), kA);
  EXPECT_EQ(board.lookup({0.1f, 0.6f}), kB);
  EXPECT_EQ(board.lookup({0.3f, 0.6f}), kA);
  TextureQuery query;
  query.uv = {0.9f, 0.9f};  // floor(3.6) + floor(1.8) = 4
  EXPECT_EQ(board.eval(query), kA);
  EXPECT_EQ(board.memory_bytes(), 0u);
}

TEST(Checkerboard, HugeCoordinatesDoNotOverflow) {
  const CheckerboardTexture board(kA, kB, {1e30f, 1e30f});
  const glm::vec3 c = board.lookup({0.3f, 0.7f});
  EXPECT_TRUE(c == kA || c == kB);
}

TEST(ConstantTexture, ReturnsItsValue) {
  const ConstantTexture texture(glm::vec3(0.3f, 0.4f, 0.5f));
  EXPECT_EQ(texture.eval(TextureQuery{}), glm::vec3(0.3f, 0.4f, 0.5f));
  EXPECT_EQ(texture.memory_bytes(), 0u);
}

// The analytic box filter equals a brute-force average over the same box.
TEST(CheckerboardBox, MatchesNumericIntegration) {
  const CheckerboardTexture board(kA, kB, {3.0f, 2.0f}, CheckerboardTexture::Filter::kBox);
  const struct {
    glm::vec2 uv, width;
  } boxes[] = {{{0.1f, 0.2f}, {0.05f, 0.3f}},
               {{0.37f, -0.81f}, {1.3f, 0.02f}},
               {{2.5f, 1.25f}, {0.0f, 0.7f}},
               {{-3.3f, 4.1f}, {5.0f, 5.0f}}};
  for (const auto& box : boxes) {
    glm::dvec3 sum(0.0);
    const int n = 1000;  // midpoint rule: error below 2 / n of the colour difference
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        glm::vec2 offset((i + 0.5f) / n - 0.5f, (j + 0.5f) / n - 0.5f);
        sum += glm::dvec3(board.lookup(box.uv + offset * box.width));
      }
    glm::vec3 numeric(sum / double(n * n));
    glm::vec3 analytic = board.box_filtered(box.uv, box.width);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(analytic[c], numeric[c], 2e-3f) << c;
  }
}

TEST(CheckerboardBox, ZeroFootprintIsThePointSampleAndHugeIsTheMean) {
  const CheckerboardTexture box(kA, kB, {4.0f, 4.0f}, CheckerboardTexture::Filter::kBox);
  const CheckerboardTexture point(kA, kB, {4.0f, 4.0f}, CheckerboardTexture::Filter::kPoint);
  TextureQuery query;
  query.uv = {0.3f, 0.6f};
  EXPECT_EQ(box.eval(query), point.eval(query));
  query.duv_dx = {1e4f, 0.0f};
  query.duv_dy = {0.0f, 1e4f};
  const glm::vec3 mean = 0.5f * (kA + kB);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(box.eval(query)[c], mean[c], 1e-4f);
  query.duv_dx = {INFINITY, 0.0f};
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(box.eval(query)[c]));
  // Point sampling ignores the footprint.
  EXPECT_EQ(point.eval(query), point.lookup(query.uv));
}

}  // namespace
}  // namespace mapray
