// CheckerboardTexture parity, ConstantTexture, and the texture factory.
#include <gtest/gtest.h>

#include "renderer/core/errors.h"
#include "textures/checkerboard.h"
#include "textures/constant_texture.h"
#include "textures/texture_factory.h"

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
  EXPECT_EQ(unit.lookup({0.0f, 0.0f}), kA);      // an edge belongs to the square above it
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

TEST(TextureFactory, BuildsEachType) {
  TextureDesc checker;
  checker.type = TextureType::kCheckerboard;
  checker.color_a = kA;
  checker.color_b = kB;
  checker.uv_scale = {2.0f, 2.0f};
  auto board = make_texture(checker);
  ASSERT_NE(dynamic_cast<const CheckerboardTexture*>(board.get()), nullptr);
  TextureQuery query;
  query.uv = {0.75f, 0.25f};  // floor(1.5) + floor(0.5) = 1
  EXPECT_EQ(board->eval(query), kB);

  TextureDesc constant;
  constant.type = TextureType::kConstant;
  constant.value = glm::vec3(0.25f);
  EXPECT_EQ(make_texture(constant)->eval(query), glm::vec3(0.25f));
}

TEST(TextureFactory, ImageErrorsPointIntoTheScene) {
  TextureDesc desc;
  desc.name = "wall";
  desc.type = TextureType::kImage;
  desc.file = "/nonexistent/wall.png";
  desc.file_loc = {"scene.toml", 3, 8};
  desc.loc = {"scene.toml", 2, 1};
  try {
    make_texture(desc);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.loc().line, 3);
  }
  desc.filter = "trilinear";
  try {
    make_texture(desc);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_NE(e.message().find("trilinear"), std::string::npos);
  }
}

}  // namespace
}  // namespace mapray
