#include "renderer/analysis/mirror_pixels.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "renderer/integrator/integrator.h"

namespace mapray {

namespace {

int channel(const Image& film, const char* name) {
  const int c = film.channel_index(name);
  if (c < 0) throw std::invalid_argument(std::string("the film has no '") + name + "' channel");
  return c;
}

}  // namespace

Image mirror_mask(const Image& reference) {
  const int depth = channel(reference, "depth"), coverage = channel(reference, "coverage");
  Image mask(reference.width(), reference.height(), {"mirror"});
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      const bool mirror = reference.at(x, y, depth) > 0.0f && reference.at(x, y, coverage) == 0.0f;
      mask.at(x, y, 0) = mirror ? 1.0f : 0.0f;
    }
  }
  return mask;
}

namespace {

// The error over the pixels where in(x, y); NaN PSNR when there are none.
template <typename Inside>
MaskedError masked_error(const Image& approx, const Image& reference, Inside in) {
  const int a[3] = {channel(approx, "R"), channel(approx, "G"), channel(approx, "B")};
  const int r[3] = {channel(reference, "R"), channel(reference, "G"), channel(reference, "B")};
  MaskedError error;
  double squared = 0.0;
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      if (!in(x, y)) continue;
      ++error.pixels;
      for (int k = 0; k < 3; ++k) {
        const double d = double(approx.at(x, y, a[k])) - double(reference.at(x, y, r[k]));
        squared += d * d;
      }
    }
  }
  if (error.pixels == 0) {  // no figure, rather than a perfect one
    error.rmse = error.psnr_db = std::numeric_limits<double>::quiet_NaN();
    return error;
  }
  const double mse = squared / (3.0 * double(error.pixels));
  error.rmse = std::sqrt(mse);
  error.psnr_db =
      mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return error;
}

}  // namespace

MirrorError mirror_error(const Image& approx, const Image& reference) {
  if (approx.width() != reference.width() || approx.height() != reference.height())
    throw std::invalid_argument("the films differ in size");
  const Image mask = mirror_mask(reference);
  const int again = reference.channel_index(kMirrorInMirrorChannel);
  auto mirror = [&](int x, int y) { return mask.at(x, y, 0) > 0.0f; };
  auto in_mirror = [&](int x, int y) {
    return mirror(x, y) && again >= 0 && reference.at(x, y, again) > 0.0f;
  };
  MirrorError error;
  error.all = masked_error(approx, reference, mirror);
  error.mirror_in_mirror = masked_error(approx, reference, in_mirror);
  error.surroundings = masked_error(approx, reference,
                                    [&](int x, int y) { return mirror(x, y) && !in_mirror(x, y); });
  return error;
}

}  // namespace mapray
