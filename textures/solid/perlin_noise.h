// Improved Perlin noise (Perlin 2002) and its sums over octaves, fBm and turbulence: the
// lecture's procedural solid texture, the basis of marble and wood (solid_textures.h).
//
// Method: the integer lattice hashes each corner of the unit cell around p through a
// permutation of 0..255 (shuffled from the seed, so one seed gives one noise on any machine),
// picks one of 12 gradients (the cube's edge midpoints, with four repeated to make 16), and
// blends the eight corners' dot products with the quintic fade 6t^5 - 15t^4 + 10t^3, whose
// first and second derivatives vanish at the cell faces: values and gradients are continuous
// across cells. The noise is zero at every lattice point and lies within about [-1, 1].
// Octaves: octave i is the noise at frequency lacunarity^i and amplitude gain^i.
// Filtering ("clamp", as pbrt's FBm does): an octave whose features are small against the
// lookup's footprint (width w in noise units, w f >= kOctaveFadeEnd for frequency f) is
// replaced by its mean (0 for fBm, kMeanAbsNoise for turbulence), fading in smoothly from
// w f = kOctaveFadeStart, so that noise seen from afar tends to its average instead of
// aliasing. width 0 evaluates every octave (the exact function, the reference).
// Known failure modes: the lattice shows as axis-aligned structure at low octave counts; the
// fade is a clamp, not a true low-pass (an octave at the fade's start still aliases a little);
// turbulence's |noise| has creases where the noise crosses zero, finer than any octave.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace mapray {

class PerlinNoise {
 public:
  explicit PerlinNoise(uint32_t seed = 0);
  // The noise at p, in about [-1, 1]; zero at integer points.
  float operator()(const glm::vec3& p) const;

 private:
  int hash(int x, int y, int z) const;
  std::array<uint8_t, 512> permutation_{};  // 0..255 shuffled, twice (no wrap in hash)
};

struct Octaves {
  int count = 6;
  float lacunarity = 2.0f;  // frequency ratio between octaves
  float gain = 0.5f;        // amplitude ratio between octaves
};

// An octave is faded out between these products of footprint width and frequency (its period
// from two footprint widths to two thirds of one). Measured on scenes/solid/noise-plane.toml
// at 1 spp against 64 point samples, RMSE: 0.068 fading over 0.25-0.5, 0.061 over 0.5-1,
// 0.060 over 0.5-1.5, 0.062 over 0.75-1.5, 0.064 over 1-2; every octave (point) 0.084.
inline constexpr float kOctaveFadeStart = 0.5f;
inline constexpr float kOctaveFadeEnd = 1.5f;
// The mean of |noise| over space (measured: perlin_noise_test.cpp checks it), what a faded
// octave of turbulence contributes.
inline constexpr float kMeanAbsNoise = 0.222f;

// The weight of an octave of frequency f under a footprint of width w: 1 below the fade, 0
// past it, smooth between.
float octave_weight(float frequency, float width);

// sum_i gain^i noise(lacunarity^i p), octaves faded under the footprint `width`.
float fbm(const PerlinNoise& noise, const glm::vec3& p, const Octaves& octaves, float width);
// sum_i gain^i |noise(lacunarity^i p)|, the same.
float turbulence(const PerlinNoise& noise, const glm::vec3& p, const Octaves& octaves, float width);
// The largest value fbm and turbulence can reach in magnitude: sum_i gain^i.
float octave_amplitude(const Octaves& octaves);

}  // namespace mapray
