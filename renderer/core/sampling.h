// Deterministic random numbers and stratified patterns.
//
// The stream of a pixel sample is a pure function of (pixel, sample index, scene seed), never
// of the thread or tile rendering it, so images are bit-identical for any thread count.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace mapray {

inline uint64_t mix64(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// What the streams of one seed share, found once per frame rather than once per path.
struct RngSeed {
  explicit RngSeed(uint64_t seed)
      : mixed(mix64(seed)), increment((mix64(seed + 0x632be59bd9b4e019ull) << 1u) | 1u) {}
  // What the streams of one sample index share (every pixel's sample `sample`).
  uint64_t sample_key(uint64_t sample) const { return mix64(sample ^ mixed); }
  uint64_t mixed, increment;
};

// PCG32 (O'Neill 2014): small state, good statistics, cheap.
class Rng {
 public:
  Rng() = default;  // a placeholder, to be assigned a stream before use
  Rng(uint64_t pixel, uint64_t sample, uint64_t seed)
      : Rng(pixel, RngSeed(seed).sample_key(sample), RngSeed(seed)) {}
  // The same stream, from its seed's and its sample's shares (sample_key).
  Rng(uint64_t pixel, uint64_t sample_key, const RngSeed& seed) {
    state_ = mix64(pixel ^ sample_key);
    inc_ = seed.increment;
    next_u32();
  }
  uint32_t next_u32() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1).
  float next_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }
  glm::vec2 next_2d() {
    float a = next_float();
    return {a, next_float()};
  }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 1;
};

// Factor n into a strata grid cols x rows as close to square as possible (cols >= rows).
inline glm::ivec2 strata_grid(int n) {
  int rows = 1;
  for (int r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  return {n / rows, rows};
}

// The jittered position of stratum `index` of an n-stratum grid over [0,1)^2.
inline glm::vec2 stratified_sample(int index, glm::ivec2 grid, glm::vec2 jitter) {
  int col = index % grid.x;
  int row = index / grid.x;
  return {(static_cast<float>(col) + jitter.x) / static_cast<float>(grid.x),
          (static_cast<float>(row) + jitter.y) / static_cast<float>(grid.y)};
}

}  // namespace mapray
