// Filtered image lookups: trilinear level selection and continuity, EWA against trilinear and
// its anisotropy clamp, and the failure modes (grazing, degenerate and NaN footprints, 1x1 and
// non-power-of-two images, seams under every wrap mode).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "renderer/core/image.h"
#include "textures/ewa.h"
#include "textures/image_texture.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr TextureFilter kFilters[] = {TextureFilter::kNearest, TextureFilter::kBilinear,
                                      TextureFilter::kTrilinear, TextureFilter::kEwa};
constexpr WrapMode kWraps[] = {WrapMode::kRepeat, WrapMode::kClamp, WrapMode::kMirror};

// A seamless RGB image: sinusoids with whole numbers of periods across it, so it is smooth at
// every texel and across the repeat seam. `period` is in texels along x; y has twice the period.
Image waves(int width, int height, float period) {
  Image image(width, height, {"R", "G", "B"});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float px = 2.0f * test::kPi * (float(x) + 0.5f) / period;
      const float py = test::kPi * (float(y) + 0.5f) / period;
      image.at(x, y, 0) = 0.5f + 0.25f * std::sin(px) + 0.15f * std::cos(py);
      image.at(x, y, 1) = 0.5f + 0.3f * std::cos(px + py);
      image.at(x, y, 2) = 0.4f + 0.2f * std::sin(py);
    }
  }
  return image;
}

Image random_image(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Image image(width, height, {"R", "G", "B"});
  for (float& v : image.data()) v = unit(rng);
  return image;
}

ImageSampling sampling(TextureFilter filter, WrapMode wrap = WrapMode::kRepeat) {
  ImageSampling s;
  s.filter = filter;
  s.wrap = wrap;
  return s;
}

// A query at uv whose footprint vectors are a and b in level-0 texels of a width x height image.
TextureQuery query(glm::vec2 uv, glm::vec2 a, glm::vec2 b, int width, int height) {
  TextureQuery q;
  q.uv = uv;
  const glm::vec2 size{float(width), float(height)};
  q.duv_dx = a / size;
  q.duv_dy = b / size;
  return q;
}

// An isotropic footprint of `texels` texels.
TextureQuery iso_query(glm::vec2 uv, float texels, int width, int height) {
  return query(uv, {texels, 0.0f}, {0.0f, texels}, width, height);
}

glm::dvec3 image_mean(const Image& image) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      sum += glm::dvec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
    }
  }
  return sum / double(image.width() * image.height());
}

bool finite(glm::vec3 c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

float max_abs_diff(glm::vec3 a, glm::vec3 b) {
  const glm::vec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

// --- Level selection -------------------------------------------------------------------------

// A footprint of exactly 2^k texels is level k; the longer axis decides; uv_scale multiplies the
// footprint like the uv; lod_bias adds. Closed form, so the tolerance (0.1) is only for float
// rounding of log2 (which is exact here).
TEST(TrilinearLevel, FootprintOfTwoToTheKTexelsIsLevelK) {
  const ImageTexture square(waves(256, 256, 32.0f), sampling(TextureFilter::kTrilinear));
  ASSERT_EQ(square.pyramid().levels(), 9);
  for (int k = 0; k <= 8; ++k) {
    const float texels = std::exp2(float(k));
    EXPECT_NEAR(square.level(iso_query({0.3f, 0.6f}, texels, 256, 256)), float(k), 0.1f) << k;
    // Anisotropic: the longer axis sets the level.
    EXPECT_NEAR(square.level(query({0.3f, 0.6f}, {0.0f, 0.5f}, {texels, 0.0f}, 256, 256)), float(k),
                0.1f)
        << k;
    // A diagonal footprint of the same length.
    const glm::vec2 diagonal = texels * glm::vec2(std::sqrt(0.5f));
    EXPECT_NEAR(square.level(query({0.3f, 0.6f}, diagonal, {0.0f, 0.0f}, 256, 256)), float(k), 0.1f)
        << k;
  }
  // 64x32: texels are counted per axis in the level-0 size.
  const ImageTexture wide(waves(64, 32, 16.0f), sampling(TextureFilter::kTrilinear));
  ASSERT_EQ(wide.pyramid().levels(), 7);
  for (int k = 0; k <= 6; ++k) {
    const float texels = std::exp2(float(k));
    EXPECT_NEAR(wide.level(query({0.5f, 0.5f}, {texels, 0.0f}, {0.0f, 0.0f}, 64, 32)), float(k),
                0.1f);
    EXPECT_NEAR(wide.level(query({0.5f, 0.5f}, {0.0f, 0.0f}, {0.0f, texels}, 64, 32)), float(k),
                0.1f);
  }
  // uv_scale 4 tiles the image 4 times, so a duv of 2^k / (4 * 256) is 2^k texels.
  ImageSampling tiled = sampling(TextureFilter::kTrilinear);
  tiled.uv_scale = {4.0f, 4.0f};
  const ImageTexture tiles(waves(256, 256, 32.0f), tiled);
  EXPECT_NEAR(tiles.level(iso_query({0.3f, 0.6f}, 8.0f / 4.0f, 256, 256)), 3.0f, 0.1f);
  // lod_bias adds to the level, clamped to the pyramid.
  ImageSampling biased = sampling(TextureFilter::kTrilinear);
  biased.lod_bias = 1.5f;
  const ImageTexture blur(waves(256, 256, 32.0f), biased);
  EXPECT_NEAR(blur.level(iso_query({0.3f, 0.6f}, 4.0f, 256, 256)), 3.5f, 0.1f);
  EXPECT_NEAR(blur.level(iso_query({0.3f, 0.6f}, 256.0f, 256, 256)), 8.0f, 1e-6f);
}

TEST(TrilinearLevel, MagnificationIsLevelZeroAndEqualsBilinear) {
  const Image image = waves(64, 64, 16.0f);
  const ImageTexture trilinear(image, sampling(TextureFilter::kTrilinear));
  const ImageTexture bilinear(image, sampling(TextureFilter::kBilinear));
  for (float texels : {0.0f, 1e-6f, 0.25f, 0.99f, 1.0f}) {
    const TextureQuery q = iso_query({0.37f, 0.81f}, texels, 64, 64);
    EXPECT_FLOAT_EQ(trilinear.level(q), 0.0f) << texels;
    EXPECT_EQ(trilinear.eval(q), bilinear.eval(q)) << texels;
  }
}

// An enormous footprint selects the 1x1 level, whose value is the image mean (the pyramid keeps
// the mean to float rounding: 1e-4 relative).
TEST(TrilinearLevel, EnormousFootprintGivesTheImageMean) {
  for (const auto& [width, height] : {std::pair{256, 256}, {100, 75}, {37, 1}}) {
    const Image image = random_image(width, height, 3);
    const glm::dvec3 mean = image_mean(image);
    for (TextureFilter filter : {TextureFilter::kTrilinear, TextureFilter::kEwa}) {
      const ImageTexture texture(image, sampling(filter));
      const int top = texture.pyramid().levels() - 1;
      for (float texels : {1e5f, 1e30f, std::numeric_limits<float>::infinity()}) {
        const TextureQuery q = iso_query({0.4f, 0.45f}, texels, width, height);
        EXPECT_FLOAT_EQ(texture.level(q), float(top)) << width << "x" << height;
        const glm::vec3 c = texture.eval(q);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], mean[i], 1e-4 * mean[i]);
      }
    }
  }
}

// --- Trilinear continuity --------------------------------------------------------------------

// Across an integer level k the blend weight moves from level k to level k + 1 continuously:
// values at k - eps and k + eps differ by at most eps * (|L(k) - L(k-1)| + |L(k+1) - L(k)|) <=
// 2 eps for values in [0, 1]. The image has a short period (8 texels) so neighbouring levels
// differ a lot: a filter that jumped between levels would be caught (checked below).
TEST(TrilinearContinuity, ContinuousAcrossLevelBoundaries) {
  const ImageTexture texture(waves(256, 256, 8.0f), sampling(TextureFilter::kTrilinear));
  constexpr float kEps = 1e-3f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  float largest_level_jump = 0.0f;
  for (int i = 0; i < 200; ++i) {
    const glm::vec2 uv(unit(rng), unit(rng));
    for (int k = 1; k <= 7; ++k) {
      const glm::vec3 below = texture.lookup_level(uv, float(k) - kEps);
      const glm::vec3 above = texture.lookup_level(uv, float(k) + kEps);
      EXPECT_LT(max_abs_diff(below, above), 2.0f * kEps + 1e-5f) << k;
      // Through the footprint too: 2^(k +- eps) texels.
      const glm::vec3 q_below = texture.eval(iso_query(uv, std::exp2(float(k) - kEps), 256, 256));
      const glm::vec3 q_above = texture.eval(iso_query(uv, std::exp2(float(k) + kEps), 256, 256));
      EXPECT_LT(max_abs_diff(q_below, q_above), 2.0f * kEps + 1e-5f) << k;
      largest_level_jump = std::max(
          largest_level_jump,
          max_abs_diff(texture.lookup_level(uv, float(k - 1)), texture.lookup_level(uv, float(k))));
    }
  }
  // Choosing one level (floor) would jump by this much: 100 times the bound above.
  EXPECT_GT(largest_level_jump, 0.2f);
}

// --- EWA -------------------------------------------------------------------------------------

// With an isotropic footprint EWA picks the same level as trilinear and both average about the
// same area, so on a smooth image (periods of 128 and 256 texels) they agree. They are not the
// same filter: trilinear is the pyramid's box plus a bilinear tent on the level (together sigma =
// half the footprint), EWA the same box plus a Gaussian of sigma = half the footprint on a 1-2
// texel ellipse (together about 15% wider). Their difference grows with the
// footprint as the image's periods approach the level's texel size; measured worst cases on 300
// random uvs are 0.009 up to 4 texels and 0.030 at 16, against amplitudes of 0.25-0.3, and the
// tolerances (0.012 and 0.04) sit just above them.
TEST(Ewa, IsotropicFootprintMatchesTrilinearOnASmoothImage) {
  const Image image = waves(256, 256, 128.0f);
  const ImageTexture trilinear(image, sampling(TextureFilter::kTrilinear));
  const ImageTexture ewa(image, sampling(TextureFilter::kEwa));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 300; ++i) {
    const glm::vec2 uv(unit(rng), unit(rng));
    for (float texels : {0.5f, 1.0f, 1.5f, 2.0f, 3.0f, 4.0f, 8.0f, 16.0f}) {
      const TextureQuery q = iso_query(uv, texels, 256, 256);
      EXPECT_NEAR(ewa.level(q), trilinear.level(q), 1e-4f);
      EXPECT_LT(max_abs_diff(ewa.eval(q), trilinear.eval(q)), texels <= 4.0f ? 0.012f : 0.04f)
          << texels;
    }
  }
}

TEST(Ewa, PrincipalAxesOfAShearedFootprint) {
  // {a cos t + b sin t} with a = (3, 0), b = (2, 1): the product of the semi-axes is
  // |det [a b]| = 3 and the sum of their squares is |a|^2 + |b|^2 = 14.
  const EwaEllipse e = ewa_ellipse({3.0f, 0.0f}, {2.0f, 1.0f}, 64.0f);
  EXPECT_NEAR(e.major_radius * e.minor_radius, 3.0f, 1e-4f);
  EXPECT_NEAR(e.major_radius * e.major_radius + e.minor_radius * e.minor_radius, 14.0f, 1e-4f);
  EXPECT_NEAR(glm::length(e.major_axis), 1.0f, 1e-6f);
  // The major axis is an eigenvector of a a^T + b b^T = [[13, 2], [2, 1]].
  const glm::vec2 v = e.major_axis;
  const glm::vec2 mv(13.0f * v.x + 2.0f * v.y, 2.0f * v.x + 1.0f * v.y);
  EXPECT_NEAR(mv.x * v.y - mv.y * v.x, 0.0f, 1e-4f);
  // Zero footprint: zero radii, a unit axis.
  const EwaEllipse zero = ewa_ellipse({0.0f, 0.0f}, {0.0f, 0.0f}, 8.0f);
  EXPECT_EQ(zero.major_radius, 0.0f);
  EXPECT_EQ(zero.minor_radius, 0.0f);
  EXPECT_EQ(zero.major_axis, glm::vec2(1.0f, 0.0f));
}

TEST(Ewa, AnisotropyIsClampedAtTheMaximum) {
  const EwaEllipse thin = ewa_ellipse({64.0f, 0.0f}, {0.0f, 1e-6f}, 8.0f);
  EXPECT_FLOAT_EQ(thin.major_radius, 64.0f);
  EXPECT_FLOAT_EQ(thin.minor_radius, 8.0f);  // 64 / 8
  const EwaEllipse within = ewa_ellipse({64.0f, 0.0f}, {0.0f, 16.0f}, 8.0f);
  EXPECT_FLOAT_EQ(within.minor_radius, 16.0f);  // 4:1, untouched

  // Through the texture: a footprint far thinner than 8:1 filters like one at exactly 8:1,
  // along the axes and rotated.
  const int size = 256;
  const ImageTexture texture(waves(size, size, 16.0f), sampling(TextureFilter::kEwa));
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 100; ++i) {
    const glm::vec2 uv(unit(rng), unit(rng));
    const float angle = 2.0f * test::kPi * unit(rng);
    const glm::vec2 along(std::cos(angle), std::sin(angle));
    const glm::vec2 across(-along.y, along.x);
    const TextureQuery very_thin = query(uv, 40.0f * along, 1e-5f * across, size, size);
    const TextureQuery at_clamp = query(uv, 40.0f * along, 5.0f * across, size, size);
    EXPECT_NEAR(texture.level(very_thin), texture.level(at_clamp), 1e-4f);
    EXPECT_LT(max_abs_diff(texture.eval(very_thin), texture.eval(at_clamp)), 1e-4f);
  }
}

// The failure mode trilinear has and EWA fixes: stripes along the long axis of a grazing
// footprint. Stripes 0.5 + 0.4 cos(2 pi x / 8) (period 8 texels, constant in y) under a footprint
// 0.5 texel across them and 16 texels along them: trilinear goes to level 4, where a period of 8
// is averaged away (the box pyramid's level 3 already cancels it exactly), while EWA (8:1 clamp:
// minor radius 2 texels, level 1) keeps most of the stripe.
TEST(Ewa, KeepsDetailAlongAGrazingFootprintThatTrilinearBlurs) {
  const int size = 256;
  Image stripes(size, size, {"Y"});
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      stripes.at(x, y, 0) = 0.5f + 0.4f * std::cos(2.0f * test::kPi * (float(x) + 0.5f) / 8.0f);
    }
  }
  const ImageTexture trilinear(stripes, sampling(TextureFilter::kTrilinear));
  const ImageTexture ewa(stripes, sampling(TextureFilter::kEwa));
  for (int peak = 0; peak < size; peak += 40) {
    // u on the stripe's crest (cos = 1): x + 0.5 = 8 n.
    const glm::vec2 uv(float(8 * (peak / 8)) / float(size), 0.37f);
    const TextureQuery q = query(uv, {0.5f, 0.0f}, {0.0f, 16.0f}, size, size);
    EXPECT_LT(std::abs(trilinear.eval(q).x - 0.5f), 0.02f) << "contrast 0.4 all but gone";
    EXPECT_GT(ewa.eval(q).x - 0.5f, 0.2f) << "more than half the 0.4 contrast kept";
  }
}

// On the level it is evaluated on, the ellipse covers about pi * major * minor texels (plus a
// perimeter's worth of rounding), never fewer than one texel even when degenerate.
TEST(Ewa, TexelCountFollowsTheEllipseArea) {
  const MipPyramid pyramid(random_image(128, 128, 2));
  const TexelGrid grid = pyramid.grid(0);
  EwaEllipse e;
  e.major_axis = glm::normalize(glm::vec2(1.0f, 2.0f));
  e.major_radius = 16.0f;
  e.minor_radius = 2.0f;
  int count = 0;
  const glm::vec3 c = ewa_average(grid, {1.0f, 1.0f}, {0.3f, 0.7f}, e, WrapMode::kRepeat, &count);
  EXPECT_TRUE(finite(c));
  const float area = test::kPi * 16.0f * 2.0f;
  EXPECT_GT(count, int(0.8f * area));
  EXPECT_LT(count, int(1.2f * area));
  const EwaEllipse point;  // zero radii: widened to the unit disc
  ewa_average(grid, {1.0f, 1.0f}, {0.5f, 0.5f}, point, WrapMode::kRepeat, &count);
  EXPECT_GE(count, 1);
  EXPECT_LE(count, 5);
}

// --- Failure modes -------------------------------------------------------------------------

// Grazing incidence: one footprint axis huge (the pixel stretches along the surface at >= 85
// degrees: 1 / cos 85 = 11.5, and far beyond), the other tiny. Every filter, wrap mode and
// orientation gives a finite colour inside the image's range (all filters are convex
// combinations of texels).
TEST(FilterFailureModes, GrazingFootprintsStayFiniteAndInRange) {
  const int width = 100, height = 75;
  const Image image = random_image(width, height, 4);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (TextureFilter filter : kFilters) {
    for (WrapMode wrap : kWraps) {
      const ImageTexture texture(image, sampling(filter, wrap));
      for (int i = 0; i < 200; ++i) {
        const glm::vec2 uv(4.0f * unit(rng) - 2.0f, 4.0f * unit(rng) - 2.0f);
        const float angle = 2.0f * test::kPi * unit(rng);
        const glm::vec2 along(std::cos(angle), std::sin(angle));
        const glm::vec2 across(-along.y, along.x);
        for (float stretch : {11.5f, 1e3f, 1e7f, 1e30f}) {
          for (float thin : {1.0f, 1e-3f, 1e-9f, 0.0f}) {
            const TextureQuery q = query(uv, stretch * along, thin * across, width, height);
            const glm::vec3 c = texture.eval(q);
            ASSERT_TRUE(finite(c)) << int(filter) << " " << int(wrap) << " " << stretch;
            EXPECT_GE(std::min(c.x, std::min(c.y, c.z)), -1e-6f);
            EXPECT_LE(std::max(c.x, std::max(c.y, c.z)), 1.0f + 1e-6f);
            const float level = texture.level(q);
            EXPECT_TRUE(level >= 0.0f && level <= float(texture.pyramid().levels() - 1));
          }
        }
      }
    }
  }
}

// Zero, NaN and infinite derivatives never give NaN: zero is level 0, NaN counts as zero,
// infinite is the coarsest level.
TEST(FilterFailureModes, DegenerateAndNanFootprintsNeverGiveNan) {
  const Image image = waves(64, 48, 16.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const ImageTexture bilinear(image, sampling(TextureFilter::kBilinear));
  for (TextureFilter filter : kFilters) {
    for (WrapMode wrap : kWraps) {
      const ImageTexture texture(image, sampling(filter, wrap));
      const int top = texture.pyramid().levels() - 1;
      struct Case {
        glm::vec2 a, b;
        float level;  // expected for the mip-mapped filters
      };
      const Case cases[] = {
          {{0.0f, 0.0f}, {0.0f, 0.0f}, 0.0f},    {{nan, nan}, {nan, nan}, 0.0f},
          {{nan, 0.0f}, {0.0f, nan}, 0.0f},      {{inf, 0.0f}, {0.0f, 0.0f}, float(top)},
          {{inf, inf}, {-inf, inf}, float(top)}, {{nan, inf}, {0.0f, 0.0f}, float(top)},
      };
      for (const Case& c : cases) {
        TextureQuery q;
        q.uv = {0.3f, 0.7f};
        q.duv_dx = c.a;
        q.duv_dy = c.b;
        ASSERT_TRUE(finite(texture.eval(q))) << int(filter) << " " << int(wrap);
        const bool mipmapped = filter == TextureFilter::kTrilinear || filter == TextureFilter::kEwa;
        EXPECT_FLOAT_EQ(texture.level(q), mipmapped ? c.level : 0.0f) << int(filter);
      }
      // A zero footprint under trilinear is exactly the level-0 bilinear lookup.
      if (filter == TextureFilter::kTrilinear && wrap == WrapMode::kRepeat) {
        TextureQuery q;
        q.uv = {0.3f, 0.7f};
        EXPECT_EQ(texture.eval(q), bilinear.eval(q));
      }
    }
  }
}

// Footprint filters centre on the footprint (the sample's stratum), point lookups stay at the
// sample; an offset times a broken derivative (NaN or infinite) falls back to the sample.
TEST(FilterFailureModes, FilteredLookupsCentreOnTheFootprint) {
  const int size = 64;
  const Image image = waves(size, size, 16.0f);
  const float inf = std::numeric_limits<float>::infinity();
  for (TextureFilter filter : kFilters) {
    const ImageTexture texture(image, sampling(filter));
    TextureQuery offset = iso_query({0.3f, 0.6f}, 4.0f, size, size);
    offset.to_footprint_centre = {0.5f, -0.25f};
    TextureQuery centred = offset;
    centred.to_footprint_centre = {0.0f, 0.0f};
    const bool filtered = filter == TextureFilter::kTrilinear || filter == TextureFilter::kEwa;
    if (filtered) centred.uv = offset.footprint_centre_uv();
    EXPECT_LT(max_abs_diff(texture.eval(offset), texture.eval(centred)), 1e-6f) << int(filter);
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), inf}) {
      TextureQuery broken = offset;
      broken.duv_dx = {bad, 0.0f};
      ASSERT_TRUE(finite(texture.eval(broken))) << int(filter);
    }
  }
}

TEST(FilterFailureModes, OneByOneIsConstantForEveryFilterAndFootprint) {
  Image image(1, 1, {"R", "G", "B"});
  image.data() = {0.25f, 0.5f, 0.75f};
  for (TextureFilter filter : kFilters) {
    for (WrapMode wrap : kWraps) {
      const ImageTexture texture(image, sampling(filter, wrap));
      EXPECT_EQ(texture.pyramid().levels(), 1);
      for (float texels : {0.0f, 0.5f, 3.0f, 1e6f}) {
        for (glm::vec2 uv : {glm::vec2(0.0f), glm::vec2(0.3f, 0.9f), glm::vec2(-5.5f, 17.25f)}) {
          const glm::vec3 c = texture.eval(iso_query(uv, texels, 1, 1));
          EXPECT_NEAR(c.x, 0.25f, 1e-6f);
          EXPECT_NEAR(c.y, 0.5f, 1e-6f);
          EXPECT_NEAR(c.z, 0.75f, 1e-6f);
        }
      }
    }
  }
}

// Non-power-of-two sizes (odd levels, 1-wide levels): a constant image stays exactly constant
// (weights normalised on every level), and a random one stays inside its range for random
// footprints of every size and shape.
TEST(FilterFailureModes, NonPowerOfTwoImagesStayNormalisedAndInRange) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (const auto& [width, height] : {std::pair{100, 75}, {37, 1}, {3, 3}, {1, 40}}) {
    Image constant(width, height, {"Y"});
    for (float& v : constant.data()) v = 0.6f;
    const Image noise = random_image(width, height, 8);
    for (TextureFilter filter : kFilters) {
      for (WrapMode wrap : kWraps) {
        const ImageTexture flat(constant, sampling(filter, wrap));
        const ImageTexture texture(noise, sampling(filter, wrap));
        for (int i = 0; i < 200; ++i) {
          const glm::vec2 uv(3.0f * unit(rng) - 1.0f, 3.0f * unit(rng) - 1.0f);
          const float angle = 2.0f * test::kPi * unit(rng);
          const glm::vec2 along(std::cos(angle), std::sin(angle));
          const glm::vec2 across(-along.y, along.x);
          const float major = std::exp2(20.0f * unit(rng) - 8.0f);  // 1/256 to 4096 texels
          const float minor = major * std::exp2(-6.0f * unit(rng));
          const TextureQuery q = query(uv, major * along, minor * across, width, height);
          const glm::vec3 f = flat.eval(q);
          EXPECT_NEAR(f.x, 0.6f, 1e-5f) << width << "x" << height << " " << int(filter);
          EXPECT_NEAR(f.z, 0.6f, 1e-5f);
          const glm::vec3 c = texture.eval(q);
          ASSERT_TRUE(finite(c));
          EXPECT_GE(std::min(c.x, std::min(c.y, c.z)), -1e-6f);
          EXPECT_LE(std::max(c.x, std::max(c.y, c.z)), 1.0f + 1e-6f);
        }
      }
    }
  }
}

// Repeat on a seamless image: no seam at u = 1 (or v = 1), for footprints that straddle it.
// Bound: the image's steepest slope is 0.25 * 2 pi / 16 + 0.15 pi / 16 ~ 0.13 per texel, so a
// 2 delta = 2e-4 uv step (0.013 texels) moves any filter's value by < 2e-3; nearest is compared
// one wrap apart (same texel) instead.
TEST(FilterFailureModes, RepeatSeamIsContinuous) {
  const int size = 64;
  const Image image = waves(size, size, 16.0f);
  constexpr float kDelta = 1e-4f;
  for (TextureFilter filter : kFilters) {
    const ImageTexture texture(image, sampling(filter, WrapMode::kRepeat));
    for (float texels : {0.0f, 1.0f, 3.0f, 12.0f, 40.0f}) {
      for (float other : {0.2f, 0.55f, 0.9f}) {
        for (bool along_u : {true, false}) {
          const auto at = [&](float t) {
            const glm::vec2 uv = along_u ? glm::vec2(t, other) : glm::vec2(other, t);
            return texture.eval(iso_query(uv, texels, size, size));
          };
          if (filter == TextureFilter::kNearest) {
            EXPECT_EQ(at(1.0f + 0.25f / size), at(0.25f / size));
            EXPECT_EQ(at(1.0f - 0.25f / size), at(-0.25f / size));
            continue;
          }
          EXPECT_LT(max_abs_diff(at(1.0f - kDelta), at(1.0f + kDelta)), 2e-3f)
              << int(filter) << " " << texels;
          EXPECT_LT(max_abs_diff(at(-kDelta), at(kDelta)), 2e-3f) << int(filter) << " " << texels;
          EXPECT_LT(max_abs_diff(at(1.0f + 0.3f), at(0.3f)), 1e-4f);  // one period apart
        }
      }
    }
  }
}

// Clamp: far enough outside, every filter sees only the edge texels, so the value no longer
// depends on how far out (1e6 is pulled in to where the filters still see only the edge); nearest
// and bilinear return the edge texel itself, and trilinear's taps at u = 1 already sit on each
// level's edge texel centre. Mirror: symmetric about each edge for symmetric (isotropic)
// footprints.
TEST(FilterFailureModes, ClampAndMirrorEdges) {
  const int width = 48, height = 40;
  const Image image = random_image(width, height, 12);
  for (TextureFilter filter : kFilters) {
    const ImageTexture clamp(image, sampling(filter, WrapMode::kClamp));
    const ImageTexture mirror(image, sampling(filter, WrapMode::kMirror));
    for (float texels : {0.0f, 1.0f, 2.5f, 7.0f, 20.0f}) {
      for (float v : {0.1f, 0.5f, 0.93f}) {
        const auto clamp_at = [&](float u) {
          return clamp.eval(iso_query({u, v}, texels, width, height));
        };
        const auto mirror_at = [&](float u, float vv) {
          return mirror.eval(iso_query({u, vv}, texels, width, height));
        };
        // Whole image widths apart, so EWA's texel offsets match too (1e-4: its row spans are
        // rounded at different magnitudes and may gain or lose a texel of weight ~1e-3).
        EXPECT_LT(max_abs_diff(clamp_at(3.0f), clamp_at(7.0f)), 1e-4f) << int(filter);
        EXPECT_LT(max_abs_diff(clamp_at(-3.0f), clamp_at(-1e6f)), 1e-4f) << int(filter);
        if (filter == TextureFilter::kTrilinear) {
          EXPECT_LT(max_abs_diff(clamp_at(3.0f), clamp_at(1.0f)), 1e-6f);
          EXPECT_LT(max_abs_diff(clamp_at(-3.0f), clamp_at(0.0f)), 1e-6f);
        }
        if (texels == 0.0f &&
            (filter == TextureFilter::kNearest || filter == TextureFilter::kBilinear)) {
          const int row = int(v * float(height));
          const glm::vec3 edge(image.at(width - 1, row, 0), image.at(width - 1, row, 1),
                               image.at(width - 1, row, 2));
          const glm::vec3 c =
              clamp.eval(iso_query({5.0f, (float(row) + 0.5f) / height}, 0.0f, width, height));
          EXPECT_LT(max_abs_diff(c, edge), 1e-6f);
        }
        for (float d : {0.01f, 0.13f}) {
          EXPECT_LT(max_abs_diff(mirror_at(1.0f + d, v), mirror_at(1.0f - d, v)), 1e-4f)
              << int(filter) << " " << texels;
          EXPECT_LT(max_abs_diff(mirror_at(-d, v), mirror_at(d, v)), 1e-4f);
          EXPECT_LT(max_abs_diff(mirror_at(v, 1.0f + d), mirror_at(v, 1.0f - d)), 1e-4f);
        }
      }
    }
  }
}

}  // namespace
}  // namespace mapray
