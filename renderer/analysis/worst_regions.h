// Where an error image is worst: the squares of a given size with the largest summed error,
// picked greedily and never overlapping, for the zoomed crops of compare's report.
#pragma once

#include <vector>

#include "renderer/core/image.h"
#include "renderer/analysis/metrics.h"

namespace mapray {

struct ErrorRegion {
  PixelRegion pixels;
  double mean_error = 0.0;  // channel 0 of the error image over the region
};

// Up to `count` disjoint squares of side `size` (clamped to the image) over channel 0 of
// `error`, worst first; squares with no error are not returned. NaN pixels count as 0.
std::vector<ErrorRegion> worst_regions(const Image& error, int count, int size);

}  // namespace mapray
