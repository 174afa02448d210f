// The fuzzers' oracle for an image: every value finite, no colour negative.
#pragma once

#include <cmath>
#include <string>

#include "renderer/core/image.h"

namespace mapray::fuzz {

// The first pixel value that is not finite, or a negative colour; empty when there is none.
inline std::string bad_pixel(const Image& film) {
  for (int y = 0; y < film.height(); ++y) {
    for (int x = 0; x < film.width(); ++x) {
      const float* px = film.pixel(x, y);
      for (int c = 0; c < film.channels(); ++c) {
        if (std::isfinite(px[c]) && !(c < 3 && px[c] < 0.0f)) continue;
        return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
               film.channel_names()[c] + " is " + std::to_string(px[c]);
      }
    }
  }
  return "";
}

}  // namespace mapray::fuzz
