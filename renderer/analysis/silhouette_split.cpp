// Silhouette and interior pixels of two films; see silhouette_split.h.
#include "renderer/analysis/silhouette_split.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "renderer/analysis/image_checks.h"

namespace mapray {

namespace {

// The summed squared R, G, B difference of a and b over the pixels where the mask is `on`.
double squared_error(const Image& a, const Image& b, const Image& mask, bool on) {
  const std::array<int, 3> ca = rgb_channels(a, "first"), cb = rgb_channels(b, "second");
  double sum = 0.0;
  for (int y = 0; y < b.height(); ++y) {
    for (int x = 0; x < b.width(); ++x) {
      if ((mask.at(x, y, 0) > 0.5f) != on) continue;
      for (size_t c = 0; c < 3; ++c) {
        const double d = double(a.at(x, y, ca[c])) - double(b.at(x, y, cb[c]));
        sum += d * d;
      }
    }
  }
  return sum;
}

}  // namespace

Image silhouette_mask(const Image& approx, const Image& reference) {
  require_same_size(approx, reference);
  const int da = require_channel(approx, "depth", "approx");
  const int dr = require_channel(reference, "depth", "reference");
  Image mask(reference.width(), reference.height(), {"silhouette"});
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      const float a = approx.at(x, y, da), r = reference.at(x, y, dr);
      // A film's depth is 0 where none of its rays hit.
      const bool silhouette = std::abs(a - r) > kSilhouetteDepth * std::max(a, r);
      mask.at(x, y, 0) = silhouette ? 1.0f : 0.0f;
    }
  }
  return mask;
}

ErrorSources error_sources(const Image& approx, const Image& reference,
                           const Image& reference_undisplaced_shadows, const Image& mask) {
  require_same_size(approx, reference);
  require_same_size(approx, reference_undisplaced_shadows);
  require_same_size(approx, mask);
  const double silhouette = squared_error(approx, reference, mask, true);
  const double total = silhouette + squared_error(approx, reference, mask, false);
  ErrorSources sources;
  if (!(total > 0.0)) return sources;
  sources.silhouette = silhouette / total;
  sources.self_shadowing =
      squared_error(reference, reference_undisplaced_shadows, mask, false) / total;
  sources.self_occlusion_and_shading =
      squared_error(approx, reference_undisplaced_shadows, mask, false) / total;
  return sources;
}

SilhouetteSplit split_error(const Image& approx, const Image& reference, const Image& mask) {
  require_same_size(approx, reference);
  require_same_size(approx, mask);
  const std::array<int, 3> ca = rgb_channels(approx, "approx");
  const std::array<int, 3> cr = rgb_channels(reference, "reference");
  double squared[2] = {0.0, 0.0};  // interior, silhouette
  long long count[2] = {0, 0};
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      const int part = mask.at(x, y, 0) > 0.5f ? 1 : 0;
      for (int c = 0; c < 3; ++c) {
        const double d =
            double(approx.at(x, y, ca[size_t(c)])) - double(reference.at(x, y, cr[size_t(c)]));
        squared[part] += d * d;
      }
      ++count[part];
    }
  }
  SilhouetteSplit split;
  split.pixels = count[0] + count[1];
  split.silhouette_pixels = count[1];
  auto rmse = [&](int part) {
    return count[part] > 0 ? std::sqrt(squared[part] / (3.0 * double(count[part]))) : 0.0;
  };
  split.interior_rmse = rmse(0);
  split.silhouette_rmse = rmse(1);
  const double total = squared[0] + squared[1];
  split.silhouette_share = total > 0.0 ? squared[1] / total : 0.0;
  return split;
}

}  // namespace mapray
