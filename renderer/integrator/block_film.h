// A block's pixel sums while its waves are traced, held channel by channel: one array per
// channel over the block's pixels (structure of arrays). A wave adds its samples to them a
// pixel run at a time; the block's pixels are finished a channel at a time, in loops the
// compiler turns into SIMD code, and only then written to the film's interleaved pixels.
//
// Finishing does finish_pixel's arithmetic (pixel_sums.h) lane by lane, operation for
// operation, and block_film.cpp is compiled without floating-point contraction, so a pixel's
// channels are finish_pixel's bit for bit (a test checks it): a part merged later finishes
// its pixels with finish_pixel and writes the same bits as the render.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/integrator/film_channels.h"
#include "renderer/integrator/pixel_sums.h"

namespace mapray {

class BlockFilm {
 public:
  static constexpr int kMaxPixels = 256;

  // Zero sums for `pixels` pixels (at most kMaxPixels) of a film of `channels` channels: the
  // film's own layout, or kColourChannels (R, G, B only; channel() is then not to be called).
  void start(int pixels, int channels);

  // Pixel p's sums: radiance in double, the film's channels from kDepth on in float, tallies.
  double* radiance(int component) { return radiance_.data() + component * kMaxPixels; }
  float* channel(int c) { return channels_sums_.data() + (c - kDepth) * kMaxPixels; }
  int* primary_hits() { return tallies_.data(); }
  int* shaded() { return tallies_.data() + kMaxPixels; }
  int* textured() { return tallies_.data() + 2 * kMaxPixels; }

  // Pixel p's sums as a node of the sample tree; they start again at zero.
  PixelSums take(int p, SampleNode node);
  // Pixel p's sums become `sums` (what finish() then finishes).
  void put(int p, const PixelSums& sums);

  // Every pixel finished: outs[p] receives pixel p's channels (finish_pixel's).
  void finish(const PixelFinish& finish, float* const* outs);

 private:
  int channels_ = 0;
  int pixels_ = 0;
  std::vector<double> radiance_ = std::vector<double>(3 * kMaxPixels);
  std::vector<float> channels_sums_;  // (channels - kDepth) x kMaxPixels
  std::vector<int> tallies_ = std::vector<int>(3 * kMaxPixels);  // hits, shaded, textured
  std::vector<float> finished_ = std::vector<float>(4 * kMaxPixels);  // R, G, B, coverage
};

}  // namespace mapray
