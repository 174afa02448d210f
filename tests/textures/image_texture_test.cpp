// ImageTexture: bilinear weights, wrap modes per texel index, orientation and colour decoding,
// the sampling settings (filter, memory held, validation). Filtered lookups: filtering_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "tests/test_util.h"
#include "textures/image_texture.h"

namespace mapray {
namespace {

// A width x height grey image whose texel (x, y) holds x + 10 y.
Image ramp(int width, int height) {
  Image image(width, height, {"Y"});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at(x, y, 0) = float(x + 10 * y);
  }
  return image;
}

glm::vec2 centre(int x, int y, int width, int height) {
  return {(float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height)};
}

constexpr float kTol = 1e-4f;

TEST(ImageTexture, TexelCentresReturnTexelValues) {
  const ImageTexture texture(ramp(4, 3), WrapMode::kClamp);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_NEAR(texture.lookup(centre(x, y, 4, 3)).x, float(x + 10 * y), kTol) << x << "," << y;
    }
  }
}

TEST(ImageTexture, MidpointsAverageNeighbours) {
  const ImageTexture texture(ramp(4, 3), WrapMode::kClamp);
  // Between texels (1,1) and (2,1): u = 2/4.
  EXPECT_NEAR(texture.lookup({0.5f, 1.5f / 3.0f}).x, (11.0f + 12.0f) / 2.0f, kTol);
  // Between rows 0 and 1 at column 3: v = 1/3.
  EXPECT_NEAR(texture.lookup({3.5f / 4.0f, 1.0f / 3.0f}).x, (3.0f + 13.0f) / 2.0f, kTol);
  // The corner shared by (0,0), (1,0), (0,1), (1,1).
  EXPECT_NEAR(texture.lookup({0.25f, 1.0f / 3.0f}).x, (0.0f + 1.0f + 10.0f + 11.0f) / 4.0f, kTol);
  // A quarter of the way: weights 3/4, 1/4.
  EXPECT_NEAR(texture.lookup({(1.5f + 0.25f) / 4.0f, 0.5f / 3.0f}).x, 1.25f, kTol);
}

TEST(ImageTexture, VZeroIsTheTopRow) {
  // glTF convention: uv (0, 0) is the image's top-left; row 0 of an Image is its top row.
  const ImageTexture texture(ramp(2, 2), WrapMode::kClamp);
  EXPECT_NEAR(texture.lookup({0.0f, 0.0f}).x, 0.0f, kTol);
  EXPECT_NEAR(texture.lookup({0.0f, 1.0f}).x, 10.0f, kTol);
}

// On a 4x1 ramp 0 1 2 3 the sample at u = -0.25 sits halfway between texels -2 and -1 and the
// one at u = 1.25 halfway between texels 4 and 5; the wrap mode decides which texels those are.
TEST(ImageTexture, WrapModesOutsideTheUnitSquare) {
  struct Case {
    WrapMode mode;
    float at_minus_quarter, at_one_and_quarter;
  };
  const Case cases[] = {
      {WrapMode::kRepeat, 2.5f, 0.5f},  // texels 2,3 and 0,1: same as u = 0.75 and 0.25
      {WrapMode::kClamp, 0.0f, 3.0f},   // the edge texels
      {WrapMode::kMirror, 0.5f, 2.5f},  // texels 1,0 and 3,2: same as u = 0.25 and 0.75
  };
  for (const Case& c : cases) {
    const ImageTexture texture(ramp(4, 1), c.mode);
    EXPECT_NEAR(texture.lookup({-0.25f, 0.5f}).x, c.at_minus_quarter, kTol) << int(c.mode);
    EXPECT_NEAR(texture.lookup({1.25f, 0.5f}).x, c.at_one_and_quarter, kTol) << int(c.mode);
  }
  // Repeat across the seam blends the last and first texels.
  const ImageTexture repeat(ramp(4, 1), WrapMode::kRepeat);
  EXPECT_NEAR(repeat.lookup({0.0f, 0.5f}).x, 1.5f, kTol);
  EXPECT_NEAR(repeat.lookup({7.0f, 0.5f}).x, 1.5f, kTol);
  EXPECT_NEAR(repeat.lookup({-3.0f + 0.125f, 0.5f}).x, 0.0f, kTol);
}

TEST(ImageTexture, UvScaleTiles) {
  const ImageTexture texture(ramp(4, 1), WrapMode::kRepeat, {2.0f, 1.0f});
  EXPECT_NEAR(texture.lookup({0.5f / 8.0f, 0.5f}).x, 0.0f, kTol);
  EXPECT_NEAR(texture.lookup({0.5f + 3.5f / 8.0f, 0.5f}).x, 3.0f, kTol);
  TextureQuery query;
  query.uv = {0.5f + 1.5f / 8.0f, 0.5f};
  EXPECT_NEAR(texture.eval(query).x, 1.0f, kTol);
}

TEST(ImageTexture, OneByOneIsConstantForEveryWrap) {
  Image image(1, 1, {"R", "G", "B"});
  image.at(0, 0, 0) = 0.25f;
  image.at(0, 0, 1) = 0.5f;
  image.at(0, 0, 2) = 0.75f;
  for (WrapMode mode : {WrapMode::kRepeat, WrapMode::kClamp, WrapMode::kMirror}) {
    const ImageTexture texture(image, mode);
    for (glm::vec2 uv : {glm::vec2(0.0f), glm::vec2(0.3f, 0.9f), glm::vec2(-5.5f, 17.25f)}) {
      const glm::vec3 c = texture.lookup(uv);
      EXPECT_FLOAT_EQ(c.x, 0.25f);
      EXPECT_FLOAT_EQ(c.y, 0.5f);
      EXPECT_FLOAT_EQ(c.z, 0.75f);
    }
  }
}

TEST(ImageTexture, ChannelsGreyReplicatedAlphaIgnored) {
  Image grey_alpha(1, 1, {"Y", "A"});
  grey_alpha.at(0, 0, 0) = 0.4f;
  grey_alpha.at(0, 0, 1) = 0.0f;
  EXPECT_EQ(ImageTexture(grey_alpha, WrapMode::kRepeat).lookup({0.5f, 0.5f}), glm::vec3(0.4f));
  Image rgba(2, 3, {"R", "G", "B", "A"});
  rgba.at(0, 0, 0) = 1.0f;
  rgba.at(0, 0, 3) = 0.0f;
  const ImageTexture texture(rgba, WrapMode::kClamp);
  EXPECT_EQ(texture.lookup({0.0f, 0.0f}), glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(texture.memory_bytes(), 2u * 3u * sizeof(glm::vec3));
  EXPECT_THROW(ImageTexture(Image(0, 0, {"R"}), WrapMode::kRepeat), std::invalid_argument);
}

TEST(ImageTexture, NonFiniteUvGivesNan) {
  const ImageTexture texture(ramp(2, 2), WrapMode::kRepeat);
  EXPECT_TRUE(std::isnan(texture.lookup({std::nanf(""), 0.5f}).x));
  EXPECT_TRUE(std::isnan(texture.lookup({INFINITY, 0.5f}).x));
}

ImageSampling with_filter(TextureFilter filter, WrapMode wrap = WrapMode::kRepeat) {
  ImageSampling sampling;
  sampling.filter = filter;
  sampling.wrap = wrap;
  return sampling;
}

TEST(ImageTexture, BilinearSamplingMatchesTheWrapConstructor) {
  const Image image = ramp(5, 3);
  ImageSampling sampling = with_filter(TextureFilter::kBilinear, WrapMode::kMirror);
  sampling.uv_scale = {1.5f, 2.0f};
  const ImageTexture texture(image, sampling);
  const ImageTexture old_style(image, WrapMode::kMirror, {1.5f, 2.0f});
  TextureQuery query;
  query.duv_dx = {0.5f, 0.0f};  // ignored by bilinear
  for (glm::vec2 uv : {glm::vec2(0.1f, 0.2f), glm::vec2(0.77f, -0.4f), glm::vec2(3.3f, 1.9f)}) {
    query.uv = uv;
    EXPECT_EQ(texture.eval(query), old_style.eval(query));
    EXPECT_EQ(texture.eval(query), texture.lookup(uv));
  }
  EXPECT_EQ(old_style.sampling().filter, TextureFilter::kBilinear);
  EXPECT_EQ(texture.level(query), 0.0f);
}

TEST(ImageTexture, NearestPicksTheTexelUnderUv) {
  const ImageTexture texture(ramp(4, 3), with_filter(TextureFilter::kNearest, WrapMode::kClamp));
  TextureQuery query;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      // Anywhere inside the texel, not only at its centre.
      query.uv = {(float(x) + 0.9f) / 4.0f, (float(y) + 0.1f) / 3.0f};
      EXPECT_EQ(texture.eval(query).x, float(x + 10 * y));
    }
  }
  query.uv = {7.0f, -2.0f};  // clamped to the top-right texel
  EXPECT_EQ(texture.eval(query).x, 3.0f);
  const ImageTexture repeat(ramp(4, 1), with_filter(TextureFilter::kNearest));
  query.uv = {-0.1f, 0.5f};  // texel 3 of the previous tile
  EXPECT_EQ(repeat.eval(query).x, 3.0f);
}

// The pyramid exists only for the filters that read it, and level 0 is held once.
TEST(ImageTexture, MemoryHoldsOnlyTheLevelsTheFilterReads) {
  const Image image = ramp(64, 64);
  const size_t level0 = 64u * 64u * sizeof(glm::vec3);
  const MipPyramid full(image);
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear}) {
    const ImageTexture texture(image, with_filter(filter));
    EXPECT_EQ(texture.memory_bytes(), level0);
    EXPECT_EQ(texture.pyramid().levels(), 1);
  }
  for (TextureFilter filter : {TextureFilter::kTrilinear, TextureFilter::kEwa}) {
    const ImageTexture texture(image, with_filter(filter));
    EXPECT_EQ(texture.pyramid().levels(), 7);
    EXPECT_EQ(texture.memory_bytes(), full.memory_bytes());
    EXPECT_LT(texture.memory_bytes(), level0 * 4 / 3 + sizeof(glm::vec3));
  }
  EXPECT_EQ(ImageSampling{}.filter, TextureFilter::kTrilinear);
}

TEST(ImageTexture, RejectsOutOfRangeSampling) {
  const Image image = ramp(2, 2);
  for (float anisotropy : {0.5f, 65.0f, std::nanf(""), INFINITY}) {
    ImageSampling sampling;
    sampling.max_anisotropy = anisotropy;
    EXPECT_THROW(ImageTexture(image, sampling), std::invalid_argument) << anisotropy;
  }
  for (float bias : {std::nanf(""), INFINITY, -INFINITY}) {
    ImageSampling sampling;
    sampling.lod_bias = bias;
    EXPECT_THROW(ImageTexture(image, sampling), std::invalid_argument) << bias;
  }
  ImageSampling edges;
  edges.max_anisotropy = 1.0f;
  EXPECT_NO_THROW(ImageTexture(image, edges));
  edges.max_anisotropy = 64.0f;
  EXPECT_NO_THROW(ImageTexture(image, edges));
}

TEST(ImageTexture, NonFiniteUvGivesNanForEveryFilter) {
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear,
                               TextureFilter::kTrilinear, TextureFilter::kEwa}) {
    const ImageTexture texture(ramp(4, 4), with_filter(filter));
    TextureQuery query;
    query.uv = {std::nanf(""), 0.5f};
    EXPECT_TRUE(std::isnan(texture.eval(query).x)) << int(filter);
    query.uv = {0.5f, -INFINITY};
    EXPECT_TRUE(std::isnan(texture.eval(query).x)) << int(filter);
  }
}

TEST(LoadImageTexture, AppliesTheSampling) {
  const auto dir = test::temp_dir("image-texture-sampling");
  Image image(8, 4, {"R", "G", "B"});
  for (float& v : image.data()) v = 0.25f;
  const std::string path = (dir / "flat.exr").string();
  write_image(image, path);
  ImageSampling sampling = with_filter(TextureFilter::kEwa, WrapMode::kClamp);
  sampling.max_anisotropy = 4.0f;
  const auto texture = load_image_texture(path, ColorSpace::kAuto, sampling);
  EXPECT_EQ(texture->sampling().filter, TextureFilter::kEwa);
  EXPECT_EQ(texture->wrap(), WrapMode::kClamp);
  EXPECT_EQ(texture->sampling().max_anisotropy, 4.0f);
  EXPECT_EQ(texture->pyramid().levels(), 4);
  TextureQuery query;
  query.uv = {0.5f, 0.5f};
  EXPECT_NEAR(texture->eval(query).y, 0.25f, 1e-6f);
}

}  // namespace
}  // namespace mapray
