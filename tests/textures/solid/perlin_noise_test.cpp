// Improved Perlin noise: zero on the lattice, bounded, continuous in value and gradient
// across cells, one noise per seed on any thread, and octave sums that fade under a footprint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "textures/solid/perlin_noise.h"

namespace mapray {
namespace {

std::vector<glm::vec3> random_points(size_t count, float extent, uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-extent, extent);
  std::vector<glm::vec3> points(count);
  for (glm::vec3& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
  return points;
}

TEST(PerlinNoise, ZeroAtLatticePoints) {
  const PerlinNoise noise(3);
  for (int x = -6; x <= 6; ++x)
    for (int y = -6; y <= 6; ++y)
      for (int z = -6; z <= 6; ++z) EXPECT_EQ(noise(glm::vec3(x, y, z)), 0.0f) << x << y << z;
  EXPECT_EQ(noise(glm::vec3(1000.0f, -2048.0f, 77777.0f)), 0.0f);
}

// Measured over a million points: the extremes -0.949 and 0.982, the mean of |noise| 0.2224
// (what kMeanAbsNoise says a faded octave of turbulence contributes).
TEST(PerlinNoise, BoundedWithTheStatedMeanMagnitude) {
  const PerlinNoise noise;
  float lowest = 0.0f, highest = 0.0f;
  double magnitude = 0.0;
  const std::vector<glm::vec3> points = random_points(1000000, 50.0f);
  for (const glm::vec3& p : points) {
    const float n = noise(p);
    lowest = std::min(lowest, n);
    highest = std::max(highest, n);
    magnitude += std::abs(n);
  }
  EXPECT_GE(lowest, -1.05f);
  EXPECT_LE(highest, 1.05f);
  EXPECT_LT(lowest, -0.7f);  // it does use its range
  EXPECT_GT(highest, 0.7f);
  EXPECT_NEAR(magnitude / double(points.size()), kMeanAbsNoise, 0.03 * kMeanAbsNoise);
}

// Across a cell face (x an integer) the value and the gradient match from both sides: the
// quintic fade's first and second derivatives vanish there. One-sided differences a step h
// into each cell differ by about h times the second derivative (a kink would differ by O(1)).
TEST(PerlinNoise, ContinuousInValueAndGradientAcrossCells) {
  const PerlinNoise noise(11);
  const float h = 1e-3f;
  const glm::vec3 step(h, 0.0f, 0.0f);
  for (const glm::vec3& r : random_points(500, 20.0f)) {
    const glm::vec3 face(std::round(r.x), r.y, r.z);
    const float at = noise(face), below = noise(face - step), above = noise(face + step);
    EXPECT_LT(std::abs(above - below), 8.0f * h);  // the gradient stays below about 3
    const float left = (at - below) / h, right = (above - at) / h;
    EXPECT_LT(std::abs(left - right), 0.1f) << face.x << " " << face.y << " " << face.z;
  }
}

TEST(PerlinNoise, OneNoisePerSeedOnAnyThread) {
  const std::vector<glm::vec3> points = random_points(20000, 30.0f);
  auto evaluate = [&](uint32_t seed, std::vector<float>& out, size_t first, size_t step) {
    const PerlinNoise noise(seed);
    for (size_t i = first; i < points.size(); i += step) out[i] = noise(points[i]);
  };
  std::vector<float> serial(points.size()), threaded(points.size()), other(points.size());
  evaluate(5, serial, 0, 1);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t) threads.emplace_back([&, t] { evaluate(5, threaded, t, 4); });
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(std::memcmp(serial.data(), threaded.data(), serial.size() * sizeof(float)), 0);
  evaluate(6, other, 0, 1);
  size_t same = 0;
  for (size_t i = 0; i < points.size(); ++i) same += serial[i] == other[i];
  EXPECT_LT(same, points.size() / 100) << "another seed gives another noise";
}

// With no footprint every octave counts; under a footprint wider than the coarsest octave's
// fade, fBm is its mean (0) and turbulence its mean (kMeanAbsNoise times the amplitudes).
TEST(PerlinNoise, OctavesFadeUnderTheFootprint) {
  const PerlinNoise noise(2);
  const Octaves octaves{4, 2.0f, 0.5f};
  const glm::vec3 p(0.37f, 1.91f, -2.4f);
  float expected = 0.0f, amplitude = 1.0f, frequency = 1.0f;
  for (int i = 0; i < 4; ++i, amplitude *= 0.5f, frequency *= 2.0f)
    expected += amplitude * noise(frequency * p);
  EXPECT_FLOAT_EQ(fbm(noise, p, octaves, 0.0f), expected);
  EXPECT_EQ(fbm(noise, p, octaves, 2.0f), 0.0f);
  EXPECT_FLOAT_EQ(turbulence(noise, p, octaves, 2.0f), kMeanAbsNoise * octave_amplitude(octaves));
  EXPECT_FLOAT_EQ(octave_amplitude(octaves), 1.875f);
  // Between: the finest octaves fade first.
  EXPECT_EQ(octave_weight(8.0f, 0.05f), 1.0f);
  EXPECT_EQ(octave_weight(8.0f, 0.2f), 0.0f);
  EXPECT_GT(octave_weight(8.0f, 0.12f), 0.0f);
  EXPECT_LT(octave_weight(8.0f, 0.12f), 1.0f);
  EXPECT_EQ(noise(glm::vec3(NAN, 0.0f, 0.0f)), 0.0f);
}

}  // namespace
}  // namespace mapray
