// MipPyramid: level sizes, exact box weights, mean preservation on power-of-two and other sizes,
// memory.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "renderer/core/image.h"
#include "textures/mip_pyramid.h"

namespace mapray {
namespace {

std::vector<glm::vec3> random_texels(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<glm::vec3> texels(size_t(width) * size_t(height));
  for (glm::vec3& t : texels) t = {unit(rng), unit(rng), unit(rng)};
  return texels;
}

glm::dvec3 level_mean(const MipPyramid& pyramid, int level) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < pyramid.height(level); ++y) {
    for (int x = 0; x < pyramid.width(level); ++x) sum += glm::dvec3(pyramid.texel(level, x, y));
  }
  return sum / double(pyramid.width(level) * pyramid.height(level));
}

struct Size {
  int width, height;
};

// Every level keeps level 0's mean (the box weights of each destination texel sum to 1 and each
// source texel's weights to m / n) to 1e-4 relative: float rounding of a few products per texel
// per level, far below that. Sizes halve with floor down to 1x1, none skipped.
TEST(MipPyramid, EveryLevelKeepsTheMeanAndEndsAtOneByOne) {
  const Size sizes[] = {{256, 256}, {64, 32}, {100, 75}, {37, 1}, {3, 3}, {1, 1}, {1, 40}};
  for (const Size& size : sizes) {
    SCOPED_TRACE(testing::Message() << size.width << "x" << size.height);
    const MipPyramid pyramid(random_texels(size.width, size.height, 7), size.width, size.height);
    const int expected_levels =
        int(std::floor(std::log2(double(std::max(size.width, size.height))))) + 1;
    ASSERT_EQ(pyramid.levels(), expected_levels);
    EXPECT_EQ(pyramid.width(pyramid.levels() - 1), 1);
    EXPECT_EQ(pyramid.height(pyramid.levels() - 1), 1);
    const glm::dvec3 mean0 = level_mean(pyramid, 0);
    for (int l = 1; l < pyramid.levels(); ++l) {
      EXPECT_EQ(pyramid.width(l), std::max(1, pyramid.width(l - 1) / 2)) << l;
      EXPECT_EQ(pyramid.height(l), std::max(1, pyramid.height(l - 1) / 2)) << l;
      const glm::dvec3 mean = level_mean(pyramid, l);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], mean0[c], 1e-4 * mean0[c]) << l << " " << c;
    }
  }
}

TEST(MipPyramid, EvenSizesUseTheTwoByTwoBox) {
  std::vector<glm::vec3> texels(16);
  for (int i = 0; i < 16; ++i) texels[size_t(i)] = glm::vec3(float(i), float(i * i), 1.0f);
  const MipPyramid pyramid(texels, 4, 4);
  ASSERT_EQ(pyramid.levels(), 3);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) {
      const glm::vec3 expected =
          0.25f *
          (texels[size_t(2 * y * 4 + 2 * x)] + texels[size_t(2 * y * 4 + 2 * x + 1)] +
           texels[size_t((2 * y + 1) * 4 + 2 * x)] + texels[size_t((2 * y + 1) * 4 + 2 * x + 1)]);
      EXPECT_EQ(pyramid.texel(1, x, y), expected) << x << "," << y;
    }
  }
  // A 1-wide axis stays 1 wide: 1x4 -> 1x2 averages pairs of rows.
  const MipPyramid column({glm::vec3(1), glm::vec3(3), glm::vec3(5), glm::vec3(9)}, 1, 4);
  EXPECT_EQ(column.texel(1, 0, 0), glm::vec3(2.0f));
  EXPECT_EQ(column.texel(1, 0, 1), glm::vec3(7.0f));
  EXPECT_EQ(column.texel(2, 0, 0), glm::vec3(4.5f));
}

// Odd sizes: destination texel i covers [i n / m, (i + 1) n / m) of the source row.
TEST(MipPyramid, OddSizesWeighTheCoveredArea) {
  // 5 -> 2: texel 0 covers [0, 2.5): s0 + s1 + s2 / 2 over 2.5; texel 1 covers [2.5, 5).
  const MipPyramid five({glm::vec3(1), glm::vec3(2), glm::vec3(4), glm::vec3(8), glm::vec3(16)}, 5,
                        1);
  ASSERT_EQ(five.levels(), 3);
  EXPECT_NEAR(five.texel(1, 0, 0).x, (1.0f + 2.0f + 0.5f * 4.0f) / 2.5f, 1e-5f);
  EXPECT_NEAR(five.texel(1, 1, 0).x, (0.5f * 4.0f + 8.0f + 16.0f) / 2.5f, 1e-5f);
  // 3 -> 1: the plain mean of the three.
  const MipPyramid three({glm::vec3(1), glm::vec3(2), glm::vec3(6)}, 3, 1);
  ASSERT_EQ(three.levels(), 2);
  EXPECT_NEAR(three.texel(1, 0, 0).x, 3.0f, 1e-6f);
  // 3x3 -> 1x1 in both axes at once: the mean of all nine.
  std::vector<glm::vec3> nine(9);
  for (int i = 0; i < 9; ++i) nine[size_t(i)] = glm::vec3(float(i * i));
  const MipPyramid square(nine, 3, 3);
  EXPECT_NEAR(square.texel(1, 0, 0).x, (0 + 1 + 4 + 9 + 16 + 25 + 36 + 49 + 64) / 9.0f, 1e-4f);
}

TEST(MipPyramid, ConstantImageStaysConstantOnEveryLevel) {
  const MipPyramid pyramid(std::vector<glm::vec3>(100 * 75, glm::vec3(0.3f, 0.6f, 0.9f)), 100, 75);
  for (int l = 0; l < pyramid.levels(); ++l) {
    for (int y = 0; y < pyramid.height(l); ++y) {
      for (int x = 0; x < pyramid.width(l); ++x) {
        const glm::vec3 t = pyramid.texel(l, x, y);
        EXPECT_NEAR(t.x, 0.3f, 1e-6f);
        EXPECT_NEAR(t.z, 0.9f, 1e-6f);
      }
    }
  }
}

TEST(MipPyramid, MemoryIsFourThirdsOfLevelZeroForSquarePowerOfTwo) {
  const MipPyramid pyramid(random_texels(256, 256, 1), 256, 256);
  size_t texels = 0;
  for (int l = 0; l < pyramid.levels(); ++l) texels += size_t(pyramid.width(l) * pyramid.height(l));
  EXPECT_EQ(pyramid.memory_bytes(), texels * sizeof(glm::vec3));
  const double ratio = double(pyramid.memory_bytes()) / double(256 * 256 * sizeof(glm::vec3));
  EXPECT_NEAR(ratio, 4.0 / 3.0, 1e-4);  // 4/3 - 4^-8/3 exactly
  const MipPyramid base(random_texels(256, 256, 1), 256, 256, MipPyramid::Levels::kBaseOnly);
  EXPECT_EQ(base.levels(), 1);
  EXPECT_EQ(base.memory_bytes(), 256u * 256u * sizeof(glm::vec3));
  EXPECT_EQ(base.texel(0, 17, 3), pyramid.texel(0, 17, 3));
}

TEST(MipPyramid, FromImageReplicatesGreyAndDropsAlpha) {
  Image grey(2, 2, {"Y", "A"});
  for (int i = 0; i < 4; ++i) {
    grey.at(i % 2, i / 2, 0) = float(i);
    grey.at(i % 2, i / 2, 1) = 0.0f;
  }
  const MipPyramid pyramid(grey);
  ASSERT_EQ(pyramid.levels(), 2);
  EXPECT_EQ(pyramid.texel(0, 1, 1), glm::vec3(3.0f));
  EXPECT_EQ(pyramid.texel(1, 0, 0), glm::vec3(1.5f));
  EXPECT_THROW(MipPyramid(Image(0, 0, {"R"})), std::invalid_argument);
  EXPECT_THROW(MipPyramid(std::vector<glm::vec3>(3), 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace mapray
