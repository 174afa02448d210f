#include "renderer/analysis/worst_regions.h"

#include <algorithm>
#include <cmath>

namespace mapray {

std::vector<ErrorRegion> worst_regions(const Image& error, int count, int size) {
  const int w = error.width(), h = error.height();
  std::vector<ErrorRegion> out;
  if (w == 0 || h == 0 || count <= 0) return out;
  const int side = std::clamp(size, 1, std::min(w, h));
  // Summed-area table: any square's sum in four reads.
  std::vector<double> sum(size_t(w + 1) * (h + 1), 0.0);
  auto at = [&](int x, int y) -> double& { return sum[size_t(y) * (w + 1) + x]; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float e = error.at(x, y, 0);
      at(x + 1, y + 1) = (std::isfinite(e) ? e : 0.0) + at(x, y + 1) + at(x + 1, y) - at(x, y);
    }
  }
  auto square = [&](int x, int y) {
    return at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y);
  };
  auto overlaps = [&](int x, int y) {
    for (const ErrorRegion& r : out)
      if (x < r.pixels.x1 && x + side > r.pixels.x0 && y < r.pixels.y1 && y + side > r.pixels.y0)
        return true;
    return false;
  };
  while (static_cast<int>(out.size()) < count) {
    double best = 0.0;
    int bx = -1, by = -1;
    for (int y = 0; y + side <= h; ++y) {
      for (int x = 0; x + side <= w; ++x) {
        const double s = square(x, y);
        if (s > best && !overlaps(x, y)) best = s, bx = x, by = y;
      }
    }
    if (bx < 0) break;
    out.push_back({{bx, by, bx + side, by + side}, best / (double(side) * side)});
  }
  return out;
}

}  // namespace mapray
