// TextureDesc::make: scene texture records to textures, with errors pointing into the scene.
#include <gtest/gtest.h>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/textures/checkerboard.h"
#include "renderer/textures/constant.h"
#include "renderer/textures/image.h"
#include "tests/test_util.h"
#include "textures/checkerboard.h"

namespace mapray {
namespace {

const glm::vec3 kColorA(0.9f, 0.8f, 0.7f);
const glm::vec3 kColorB(0.1f, 0.2f, 0.3f);

ImageTextureDesc image_desc(const std::string& file, ColorSpace colorspace) {
  ImageTextureDesc desc;
  desc.file = file;
  desc.file_loc = {"scene.toml", 7, 9};
  desc.colorspace = colorspace;
  desc.wrap = WrapMode::kClamp;
  return desc;
}

TEST(LoadImageTexture, AutoDecodesSrgbFromEightBitAndKeepsFloatLinear) {
  const auto dir = test::temp_dir("image-texture");
  const std::string png = (dir / "code188.png").string();
  write_png_rgb8(png, 1, 1, {188, 188, 188});
  Image half(1, 1, {"R", "G", "B"});
  half.data() = {0.5f, 0.5f, 0.5f};
  const std::string exr = (dir / "half.exr").string();
  write_image(half, exr);

  const glm::vec2 uv(0.5f);
  const float code = 188.0f / 255.0f;
  TextureQuery query;
  query.uv = uv;
  // sRGB code 188 is linear 0.50289 (IEC 61966-2-1).
  EXPECT_NEAR(image_desc(png, ColorSpace::kAuto).make({})->eval(query).x, 0.50289f, 1e-4f);
  EXPECT_NEAR(image_desc(png, ColorSpace::kSrgb).make({})->eval(query).y, srgb_to_linear(code),
              1e-6f);
  EXPECT_NEAR(image_desc(png, ColorSpace::kLinear).make({})->eval(query).z, code, 1e-6f);
  EXPECT_NEAR(image_desc(exr, ColorSpace::kAuto).make({})->eval(query).x, 0.5f, 1e-6f);
  EXPECT_NEAR(image_desc(exr, ColorSpace::kSrgb).make({})->eval(query).x, srgb_to_linear(0.5f),
              1e-6f);
}

TEST(LoadImageTexture, CommittedAssetsLoad) {
  const auto assets = test::source_dir() / "scenes" / "assets";
  for (const char* name : {"marble_256.png", "bricks_512.png"}) {
    auto texture = image_desc((assets / name).string(), ColorSpace::kAuto).make({});
    EXPECT_GT(texture->memory_bytes(), 0u) << name;
  }
}

TEST(LoadImageTexture, MissingFileIsASceneErrorAtTheFileKey) {
  const auto dir = test::temp_dir("image-texture-missing");
  const std::string path = (dir / "nope.png").string();
  const SceneError e = test::thrown_scene_error(
      [&] { image_desc(path, ColorSpace::kAuto).make({}); });
  EXPECT_EQ(e.loc().line, 7);
  EXPECT_EQ(e.loc().column, 9);
  EXPECT_EQ(e.message(), "cannot read texture '" + path + "': file not found");
  const std::string garbage = test::write_file(dir / "bad.png", "garbage").string();
  EXPECT_THROW(image_desc(garbage, ColorSpace::kAuto).make({}), SceneError);
}

TEST(TextureFactory, BuildsEachType) {
  CheckerboardTextureDesc checker;
  checker.color_a = kColorA;
  checker.color_b = kColorB;
  checker.uv_scale = {2.0f, 2.0f};
  auto board = checker.make({});
  ASSERT_NE(dynamic_cast<const CheckerboardTexture*>(board.get()), nullptr);
  TextureQuery query;
  query.uv = {0.75f, 0.25f};  // floor(1.5) + floor(0.5) = 1
  EXPECT_EQ(board->eval(query), kColorB);

  ConstantTextureDesc constant;
  constant.value = glm::vec3(0.25f);
  EXPECT_EQ(constant.make({})->eval(query), glm::vec3(0.25f));
}

TEST(TextureFactory, ImageErrorsPointIntoTheScene) {
  ImageTextureDesc desc;
  desc.name = "wall";
  desc.file = "/nonexistent/wall.png";
  desc.file_loc = {"scene.toml", 3, 8};
  desc.loc = {"scene.toml", 2, 1};
  const SceneError e = test::thrown_scene_error([&] { desc.make({}); });
  EXPECT_EQ(e.loc().line, 3);
}

}  // namespace
}  // namespace mapray
