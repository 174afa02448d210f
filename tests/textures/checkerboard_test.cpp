// CheckerboardTexture parity and ConstantTexture.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mapray
