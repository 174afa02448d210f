// A block film finishes its pixels channel by channel in SIMD loops; a part merged later
// finishes them one by one with finish_pixel. Both must write the same bits for every pixel,
// whichever vector width the processor has (MAPRAY_SIMD_LANES does not apply: the clones are
// the compiler's, and each rounds as the scalar code does).
#include "renderer/integrator/block_film.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace mapray {
namespace {

// Random sums for a pixel, with the cases finish_pixel branches on: no primary hit (its
// channels then zero, as the integrator leaves them), hits but nothing shaded, shaded but not
// textured, a light no sample reached, a normal sum of zero length.
PixelSums random_sums(std::mt19937& rng, const PixelFinish& finish) {
  std::uniform_real_distribution<float> value(-3.0f, 7.0f);
  std::uniform_int_distribution<int> count(0, finish.spp);
  PixelSums sums;
  sums.channels.assign(finish.channel_count() - kDepth, 0.0f);
  for (int k = 0; k < 3; ++k) sums.radiance[k] = std::ldexp(double(value(rng)), int(rng() % 60));
  const int hits = count(rng);
  if (hits == 0) return sums;
  std::uniform_int_distribution<int> up_to_hits(0, hits);
  const int shaded = up_to_hits(rng);
  const int textured = shaded > 0 ? std::uniform_int_distribution<int>(0, shaded)(rng) : 0;
  sums.tally = {hits, shaded, textured};
  sums.channels[kDepth - kDepth] = std::abs(value(rng)) * float(hits);
  const bool flat = rng() % 5 == 0;  // normals that cancel
  for (int c = kNormalX; c <= kNormalZ; ++c) sums.channels[c - kDepth] = flat ? 0.0f : value(rng);
  if (textured > 0) sums.channels[kLod - kDepth] = std::abs(value(rng));
  const size_t lights = finish.light_samples.size();
  for (size_t l = 0; shaded > 0 && l < lights; ++l) {
    const float reach = rng() % 4 == 0 ? 0.0f : float(rng() % (shaded * finish.light_samples[l]));
    sums.channels[kFirstLight + lights + l - kDepth] = reach;
    sums.channels[kFirstLight + l - kDepth] = reach * std::uniform_real_distribution<float>()(rng);
  }
  if (finish.mirror_channel) sums.channels.back() = float(rng() % (hits + 1));
  return sums;
}

TEST(BlockFilm, FinishesEveryPixelAsFinishPixelDoes) {
  std::mt19937 rng(29);
  for (const int spp : {1, 3, 16, 37}) {
    for (const bool mirror : {false, true}) {
      PixelFinish finish;
      finish.spp = spp;
      finish.light_samples = {1, 16, 5};
      finish.mirror_channel = mirror;
      const int channels = finish.channel_count();
      for (const int pixels : {1, 13, BlockFilm::kMaxPixels}) {
        BlockFilm film;
        film.start(pixels, channels);
        std::vector<float> expected(size_t(pixels) * channels), got(expected.size());
        std::vector<float*> outs;
        for (int p = 0; p < pixels; ++p) {
          const PixelSums sums = random_sums(rng, finish);
          film.put(p, sums);
          float* out = expected.data() + size_t(p) * channels;
          std::copy(sums.channels.begin(), sums.channels.end(), out + kDepth);
          finish_pixel(finish, sums.radiance, sums.tally, out);
          outs.push_back(got.data() + size_t(p) * channels);
        }
        film.finish(finish, outs.data());
        for (size_t i = 0; i < expected.size(); ++i) {
          ASSERT_EQ(0, std::memcmp(&expected[i], &got[i], sizeof(float)))
              << "spp " << spp << " pixel " << i / channels << " channel " << i % channels << ": "
              << expected[i] << " against " << got[i];
        }
      }
    }
  }
}

// take() hands a pixel's sums over as a node and starts it again at zero.
TEST(BlockFilm, TakeReturnsThePixelsSumsAndZeroesThem) {
  PixelFinish finish;
  finish.light_samples = {1};
  BlockFilm film;
  film.start(4, finish.channel_count());
  film.radiance(1)[2] = 0.25;
  film.shaded()[2] = 3;
  film.channel(kFirstLight)[2] = 1.5f;
  const PixelSums taken = film.take(2, {0, 7});
  EXPECT_EQ(taken.node.index, 7);
  EXPECT_EQ(taken.radiance.y, 0.25);
  EXPECT_EQ(taken.tally.shaded, 3);
  EXPECT_EQ(taken.channels[kFirstLight - kDepth], 1.5f);
  const PixelSums again = film.take(2, {0, 8});
  EXPECT_EQ(again.radiance.y, 0.0);
  EXPECT_EQ(again.tally.shaded, 0);
  EXPECT_EQ(again.channels[kFirstLight - kDepth], 0.0f);
}

}  // namespace
}  // namespace mapray
