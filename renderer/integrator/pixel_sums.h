// A pixel's sums over some of its samples (one node of sample_tree.h), and how they become the
// film's channels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/integrator/sample_tree.h"

namespace mapray {

struct PixelTally {
  int primary_hits = 0, shaded = 0, textured = 0;
};

// Radiance in double; the film's channels from kDepth on (depth, normal, lod, vis, reach,
// mirror_in_mirror) as float sums, in the film's order; the tallies.
struct PixelSums {
  SampleNode node;
  glm::dvec3 radiance{0.0};
  PixelTally tally;
  std::vector<float> channels;
};

// left + right, the way the sample tree adds a node's children.
PixelSums add_pixel_sums(const PixelSums& left, const PixelSums& right);

// Sums as exact 32-bit words, for a part file: radiance as three doubles (low word, high
// word), the channels from kDepth on as float bits, the three tallies. `channels` is the
// film's channel count.
size_t pixel_sums_words(size_t channels);
void encode_pixel_sums(const PixelSums& sums, uint32_t* out);
PixelSums decode_pixel_sums(const uint32_t* in, size_t channels);

// What turns a pixel's sums over all its samples into its channels.
struct PixelFinish {
  int spp = 1;
  std::vector<int> light_samples;  // per light: its samples per shading point
  bool mirror_channel = false;
  int channel_count() const;
};

// out holds the sums of the channels from kDepth on; they become the pixel's means, and R, G,
// B and coverage are written from radiance and tally.
void finish_pixel(const PixelFinish& finish, const glm::dvec3& radiance, const PixelTally& tally,
                  float* out);

}  // namespace mapray
