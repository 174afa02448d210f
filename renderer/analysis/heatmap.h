// Error heatmaps: a per-pixel error image through a perceptual colour map, with a colour bar
// whose top is labelled with the scale, so two heatmaps can be read against each other.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "renderer/core/image.h"

namespace mapray {

// An inferno-like colour map (dark purple → red → yellow, luminance rising monotonically),
// t in [0, 1] (clamped); 8-bit sRGB.
std::array<unsigned char, 3> heat_color(float t);

struct Heatmap {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3, display-encoded
  float scale = 0.0f;              // error mapped to the top of the colour map
};

// Lays out the heatmap of channel 0 of `error` (e.g. from error_image) at the top left, the
// colour bar to its right and the scale written next to the bar. The scale is the maximum
// error, or 1e-6 when every pixel is 0 (so identical images still get a well-defined bar).
// With `mask` (channel 0 above 0.5 marks a pixel; std::invalid_argument unless the same
// size), the marked pixels are drawn in blue to cyan by the same scale.
Heatmap make_heatmap(const Image& error, const Image* mask = nullptr);

// Channel 0 of `error` through the colour map with `scale` at its top, no bar: crops that read
// against a full heatmap of the same scale. Written as PNG (atomic). Throws IoError.
void write_heat_pixels(const Image& error, float scale, const std::string& path);

// make_heatmap, written as PNG via write_png_rgb8 (atomic). Returns the scale. Throws IoError.
float write_heatmap(const Image& error, const std::string& path, const Image* mask = nullptr);

}  // namespace mapray
