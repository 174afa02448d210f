// Improved Perlin noise and its octave sums; see perlin_noise.h.
#include "textures/solid/perlin_noise.h"

#include <cmath>
#include <numeric>
#include <utility>

namespace mapray {

namespace {

// SplitMix64: a small generator whose output is fixed by its definition, so that a seed
// shuffles the same permutation everywhere (std::shuffle's is the library's choice).
uint64_t split_mix(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// The dot product of corner gradient `hash` with the offset (x, y, z) from that corner: the
// 12 edge midpoints of the cube, (1, 1, 0) and its kin, selected by the low four bits.
float gradient_dot(int hash, float x, float y, float z) {
  const int h = hash & 15;
  const float u = h < 8 ? x : y;
  const float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

float lerp(float t, float a, float b) {
  return a + t * (b - a);
}

// The octave sum with `shape` applied to each octave's noise; a faded octave contributes
// `mean` in its place.
template <typename Shape>
float octave_sum(const PerlinNoise& noise, const glm::vec3& p, const Octaves& octaves, float width,
                 float mean, Shape&& shape) {
  float sum = 0.0f, frequency = 1.0f, amplitude = 1.0f;
  for (int i = 0; i < octaves.count; ++i) {
    const float weight = octave_weight(frequency, width);
    if (weight <= 0.0f) {  // this and every finer octave: their mean
      for (int j = i; j < octaves.count; ++j, amplitude *= octaves.gain) sum += amplitude * mean;
      break;
    }
    const float value = weight < 1.0f ? lerp(weight, mean, shape(noise(frequency * p)))
                                      : shape(noise(frequency * p));
    sum += amplitude * value;
    frequency *= octaves.lacunarity;
    amplitude *= octaves.gain;
  }
  return sum;
}

}  // namespace

PerlinNoise::PerlinNoise(uint32_t seed) {
  std::array<uint8_t, 256> order;
  std::iota(order.begin(), order.end(), uint8_t(0));
  uint64_t state = seed;
  for (int i = 255; i > 0; --i) {  // Fisher-Yates
    const int j = int(split_mix(state) % uint64_t(i + 1));
    std::swap(order[size_t(i)], order[size_t(j)]);
  }
  for (size_t i = 0; i < 512; ++i) permutation_[i] = order[i & 255];
}

int PerlinNoise::hash(int x, int y, int z) const {
  return permutation_[size_t(permutation_[size_t(permutation_[size_t(x)] + y)] + z)];
}

float PerlinNoise::operator()(const glm::vec3& p) const {
  if (!std::isfinite(p.x + p.y + p.z)) return 0.0f;
  const glm::vec3 cell = glm::floor(p);
  const glm::vec3 f = p - cell;
  // The cell's corner in 0..255 (the lattice repeats every 256 units).
  const int x = int(int64_t(cell.x) & 255), y = int(int64_t(cell.y) & 255),
            z = int(int64_t(cell.z) & 255);
  const float u = fade(f.x), v = fade(f.y), w = fade(f.z);
  auto corner = [&](int dx, int dy, int dz) {
    return gradient_dot(hash(x + dx, y + dy, z + dz), f.x - float(dx), f.y - float(dy),
                        f.z - float(dz));
  };
  const float near =
      lerp(v, lerp(u, corner(0, 0, 0), corner(1, 0, 0)), lerp(u, corner(0, 1, 0), corner(1, 1, 0)));
  const float far =
      lerp(v, lerp(u, corner(0, 0, 1), corner(1, 0, 1)), lerp(u, corner(0, 1, 1), corner(1, 1, 1)));
  return lerp(w, near, far);
}

float octave_weight(float frequency, float width) {
  const float t = (frequency * width - kOctaveFadeStart) / (kOctaveFadeEnd - kOctaveFadeStart);
  if (t <= 0.0f) return 1.0f;
  if (t >= 1.0f) return 0.0f;
  return 1.0f - t * t * (3.0f - 2.0f * t);
}

float fbm(const PerlinNoise& noise, const glm::vec3& p, const Octaves& octaves, float width) {
  return octave_sum(noise, p, octaves, width, 0.0f, [](float n) { return n; });
}

float turbulence(const PerlinNoise& noise, const glm::vec3& p, const Octaves& octaves,
                 float width) {
  return octave_sum(noise, p, octaves, width, kMeanAbsNoise, [](float n) { return std::abs(n); });
}

float octave_amplitude(const Octaves& octaves) {
  float sum = 0.0f, amplitude = 1.0f;
  for (int i = 0; i < octaves.count; ++i, amplitude *= octaves.gain) sum += amplitude;
  return sum;
}

}  // namespace mapray
