#include "renderer/analysis/metrics.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "renderer/core/errors.h"
#include "renderer/analysis/heatmap.h"
#include "renderer/commands/sweep.h"

namespace mapray {
namespace {

// A film with a smooth gradient, so SSIM has structure to lose.
Image gradient(int width, int height) {
  Image image(width, height, {"R", "G", "B"});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, y, 0) = 0.1f + 0.6f * float(x) / float(width);
      image.at(x, y, 1) = 0.2f + 0.5f * float(y) / float(height);
      image.at(x, y, 2) = 0.3f;
    }
  }
  return image;
}

Image constant(int width, int height, float value) {
  Image image(width, height, {"R", "G", "B"});
  for (float& v : image.data()) v = value;
  return image;
}

TEST(ImageMetrics, IdenticalImagesArePerfect) {
  const Image a = gradient(32, 24);
  const ImageMetrics m = compare_images(a, a);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.psnr_db, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(m.ssim, 1.0, 1e-12);
}

TEST(ImageMetrics, ConstantOffsetGivesKnownRmseAndPsnr) {
  const Image reference = gradient(16, 16);
  Image approx = reference;
  for (float& v : approx.data()) v += 0.1f;
  const ImageMetrics m = compare_images(approx, reference);
  // Every sample is off by 0.1: RMSE 0.1, PSNR 10 log10(1 / 0.01) = 20 dB. Tolerance covers
  // the float rounding of `v + 0.1f`.
  EXPECT_NEAR(m.rmse, 0.1, 1e-6);
  EXPECT_NEAR(m.psnr_db, 20.0, 1e-4);
  EXPECT_LT(m.ssim, 1.0);
}

TEST(ImageMetrics, SsimOfConstantImagesMatchesClosedForm) {
  // With no variance SSIM reduces to the luminance term (2xy + C1) / (x^2 + y^2 + C1) of the
  // sRGB-encoded values (grey luma equals the encoded value: the weights sum to 1).
  const float a = 0.2f, b = 0.3f;
  const double x = linear_to_srgb(a), y = linear_to_srgb(b), c1 = 0.01 * 0.01;
  const double expected = (2 * x * y + c1) / (x * x + y * y + c1);
  EXPECT_NEAR(ssim(constant(20, 20, a), constant(20, 20, b)), expected, 1e-6);
}

TEST(ImageMetrics, SsimDropsWithNoise) {
  const Image reference = gradient(64, 48);
  std::mt19937 rng(7);
  auto noisy = [&](float sigma) {
    Image image = reference;
    std::normal_distribution<float> noise(0.0f, sigma);
    for (float& v : image.data()) v += noise(rng);
    return image;
  };
  const double light = ssim(noisy(0.01f), reference);
  const double heavy = ssim(noisy(0.1f), reference);
  EXPECT_LT(light, 1.0);
  EXPECT_GT(light, heavy);
  // Noise with sigma 0.1 on a smooth gradient destroys most of the structure term.
  EXPECT_LT(heavy, 0.5);
}

TEST(ImageMetrics, SsimWorksOnImagesSmallerThanTheWindow) {
  const Image a = gradient(3, 2);
  EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
}

TEST(ImageMetrics, SizeMismatchThrows) {
  EXPECT_THROW(compare_images(gradient(4, 4), gradient(4, 5)), std::invalid_argument);
  EXPECT_THROW(error_image(gradient(4, 4), gradient(5, 4)), std::invalid_argument);
  EXPECT_THROW(compare_images(Image(4, 4, {"R", "G"}), Image(4, 4, {"R", "G"})),
               std::invalid_argument);
}

TEST(ErrorImage, IsMeanAbsoluteRgbDifference) {
  Image reference = constant(2, 1, 0.5f);
  Image approx = reference;
  approx.at(1, 0, 0) = 0.8f;  // +0.3
  approx.at(1, 0, 2) = 0.2f;  // -0.3
  const Image error = error_image(approx, reference);
  ASSERT_EQ(error.channels(), 1);
  EXPECT_FLOAT_EQ(error.at(0, 0, 0), 0.0f);
  EXPECT_NEAR(error.at(1, 0, 0), 0.2f, 1e-6f);
}

// A 4x4 film by hand. Row 0 is out of the light's reach and must be ignored whatever its
// visibility says; the 12 shading pixels hold 2 false shadows and 1 false lit pixel.
TEST(VisibilityMetrics, ClassifiesAHandMadeFilm) {
  const std::vector<std::string> channels = {"R", "G", "B", "reach.key", "vis.key"};
  Image reference(4, 4, channels), approx(4, 4, channels);
  const float ref_vis[4][4] = {
      {1, 1, 0, 0},  // unreached
      {1, 1, 1, 1},
      {0, 0, 1, 1},
      {0, 0, 0, 0.5f},  // 0.5 counts as lit
  };
  const float approx_vis[4][4] = {
      {0, 0, 1, 1},     // unreached: differences here do not count
      {0.4f, 1, 1, 0},  // two false shadows (0.4 and 0)
      {0, 0, 1, 1},
      {0, 0.6f, 0, 1},  // one false lit (0.6)
  };
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      reference.at(x, y, 3) = y == 0 ? 0.0f : 1.0f;
      approx.at(x, y, 3) = 1.0f;  // only the reference's reach decides
      reference.at(x, y, 4) = ref_vis[y][x];
      approx.at(x, y, 4) = approx_vis[y][x];
    }
  }
  const VisibilityMetrics v = compare_visibility(approx, reference, "key");
  EXPECT_EQ(v.shading_pixels, 12);
  EXPECT_DOUBLE_EQ(v.false_shadow_fraction, 2.0 / 12.0);
  EXPECT_DOUBLE_EQ(v.false_lit_fraction, 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(v.mismatch_fraction, 3.0 / 12.0);
  // Squared differences: 0.36 + 1 + 0.36 + 0.25 (0.5 vs 1).
  EXPECT_NEAR(v.visibility_rmse, std::sqrt((0.36 + 1.0 + 0.36 + 0.25) / 12.0), 1e-6);

  EXPECT_THROW(compare_visibility(approx, reference, "fill"), std::invalid_argument);
}

TEST(VisibilityMetrics, NoShadingPixelsGivesZeros) {
  Image film(2, 2, {"R", "G", "B", "reach.key", "vis.key"});
  const VisibilityMetrics v = compare_visibility(film, film, "key");
  EXPECT_EQ(v.shading_pixels, 0);
  EXPECT_EQ(v.mismatch_fraction, 0.0);
  EXPECT_EQ(v.visibility_rmse, 0.0);
}

TEST(Heatmap, ColourMapRisesInLuminance) {
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const auto c = heat_color(float(i) / 100.0f);
    const double luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GE(luma, previous) << "t = " << i / 100.0;
    previous = luma;
  }
  EXPECT_EQ(heat_color(-1.0f), heat_color(0.0f));
  EXPECT_EQ(heat_color(2.0f), heat_color(1.0f));
}

TEST(Heatmap, ScalesToTheMaximumAndAddsABar) {
  Image error(8, 6, {"error"});
  error.at(3, 2, 0) = 0.25f;
  error.at(5, 1, 0) = 0.125f;
  const Heatmap h = make_heatmap(error);
  EXPECT_FLOAT_EQ(h.scale, 0.25f);
  EXPECT_GT(h.width, 8);  // bar and label on the right
  EXPECT_GE(h.height, 6);
  ASSERT_EQ(h.rgb.size(), size_t(h.width) * h.height * 3);
  auto pixel = [&](int x, int y) {
    const unsigned char* p = &h.rgb[(size_t(y) * h.width + x) * 3];
    return std::array<unsigned char, 3>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(pixel(3, 2), heat_color(1.0f));
  EXPECT_EQ(pixel(5, 1), heat_color(0.5f));
  EXPECT_EQ(pixel(0, 0), heat_color(0.0f));

  // All-zero error still gets a positive scale.
  EXPECT_FLOAT_EQ(make_heatmap(Image(4, 4, {"error"})).scale, 1e-6f);
}

TEST(ParseVary, SplitsPlainValues) {
  const Vary v = parse_vary("lights.key.shadow.method=ray,map, volume");
  EXPECT_EQ(v.path, "lights.key.shadow.method");
  EXPECT_EQ(v.values, (std::vector<std::string>{"ray", "map", "volume"}));
}

TEST(ParseVary, KeepsCommasInsideBracketsAndQuotes) {
  EXPECT_EQ(parse_vary("camera.position=[0,1,2],[0,1,3]").values,
            (std::vector<std::string>{"[0,1,2]", "[0,1,3]"}));
  EXPECT_EQ(parse_vary("x=[[1,2],[3]],{a=1,b=[2,3]}").values,
            (std::vector<std::string>{"[[1,2],[3]]", "{a=1,b=[2,3]}"}));
  EXPECT_EQ(parse_vary(R"(t.file="a,b.png",'c,d.png',"e\",f")").values,
            (std::vector<std::string>{"\"a,b.png\"", "'c,d.png'", R"("e\",f")"}));
  EXPECT_EQ(parse_vary("render.spp=4").values, (std::vector<std::string>{"4"}));
  // Only the first '=' ends the path.
  EXPECT_EQ(parse_vary("x={a=1}").values, (std::vector<std::string>{"{a=1}"}));
}

TEST(ParseVary, RejectsMalformedInput) {
  for (const char* bad : {"no_equals", "=1,2", " =1", "x=", "x=1,,2", "x=1,", "x=,1", "x=[1,2",
                          "x=1]", "x=[1,2}", "x=\"abc", "x='a,b", "x=[1,\"]\""}) {
    EXPECT_THROW(parse_vary(bad), UsageError) << bad;
  }
}

TEST(CsvField, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("ray"), "ray");
  EXPECT_EQ(csv_field("[0,1,2]"), "\"[0,1,2]\"");
  EXPECT_EQ(csv_field("\"a\""), "\"\"\"a\"\"\"");
}

}  // namespace
}  // namespace mapray
