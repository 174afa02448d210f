#include "renderer/analysis/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "renderer/analysis/image_checks.h"
#include "renderer/core/errors.h"

namespace mapray {
namespace {

// Luma (Rec. 709 weights on the encoded values) of the display image, which is what a
// viewer compares and what SSIM was designed for; linear radiance would let highlights
// dominate the structure term.
std::vector<double> display_luma(const Image& image, const char* which) {
  const std::array<int, 3> c = rgb_channels(image, which);
  std::vector<double> luma(size_t(image.width()) * image.height());
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      auto encode = [&](int channel) {
        return double(linear_to_srgb(std::clamp(image.at(x, y, channel), 0.0f, 1.0f)));
      };
      luma[size_t(y) * image.width() + x] =
          0.2126 * encode(c[0]) + 0.7152 * encode(c[1]) + 0.0722 * encode(c[2]);
    }
  }
  return luma;
}

// Separable Gaussian blur whose taps outside the image are dropped and the rest renormalised.
// Because the clipped window is a rectangle, normalising each 1-D pass by its own weight sum
// equals normalising the 2-D window by its total weight.
class ClippedGaussian {
 public:
  static constexpr int kRadius = 5;  // 11 taps
  explicit ClippedGaussian(double sigma) {
    for (int i = -kRadius; i <= kRadius; ++i) {
      weights_[i + kRadius] = std::exp(-0.5 * i * i / (sigma * sigma));
    }
  }

  std::vector<double> blur(const std::vector<double>& in, int width, int height) const {
    std::vector<double> rows(in.size()), out(in.size());
    pass(in.data(), rows.data(), width, height, 1, width);
    pass(rows.data(), out.data(), height, width, width, 1);
    return out;
  }

 private:
  // Filters `lines` lines of `length` samples; `step` separates samples within a line and
  // `line_step` the first samples of consecutive lines.
  void pass(const double* in, double* out, int length, int lines, size_t step,
            size_t line_step) const {
    for (int line = 0; line < lines; ++line) {
      const double* src = in + line * line_step;
      double* dst = out + line * line_step;
      for (int i = 0; i < length; ++i) {
        double sum = 0.0, weight = 0.0;
        const int lo = std::max(0, i - kRadius), hi = std::min(length - 1, i + kRadius);
        for (int j = lo; j <= hi; ++j) {
          const double w = weights_[j - i + kRadius];
          sum += w * src[j * step];
          weight += w;
        }
        dst[i * step] = sum / weight;
      }
    }
  }

  std::array<double, 2 * kRadius + 1> weights_{};
};

}  // namespace

double ssim(const Image& approx, const Image& reference) {
  require_same_size(approx, reference);
  const int width = reference.width(), height = reference.height();
  const std::vector<double> x = display_luma(approx, "approx");
  const std::vector<double> y = display_luma(reference, "reference");

  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const ClippedGaussian gaussian(1.5);
  const std::vector<double> mu_x = gaussian.blur(x, width, height);
  const std::vector<double> mu_y = gaussian.blur(y, width, height);
  const std::vector<double> e_xx = gaussian.blur(xx, width, height);
  const std::vector<double> e_yy = gaussian.blur(yy, width, height);
  const std::vector<double> e_xy = gaussian.blur(xy, width, height);

  constexpr double kL = 1.0, kK1 = 0.01, kK2 = 0.03;
  constexpr double kC1 = (kK1 * kL) * (kK1 * kL), kC2 = (kK2 * kL) * (kK2 * kL);
  double sum = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double mx = mu_x[i], my = mu_y[i];
    // E[x^2] - mu^2 can come out a hair below zero from rounding; a variance cannot.
    const double var_x = std::max(0.0, e_xx[i] - mx * mx);
    const double var_y = std::max(0.0, e_yy[i] - my * my);
    const double cov = e_xy[i] - mx * my;
    sum += ((2.0 * mx * my + kC1) * (2.0 * cov + kC2)) /
           ((mx * mx + my * my + kC1) * (var_x + var_y + kC2));
  }
  return sum / double(x.size());
}

ImageMetrics compare_images(const Image& approx, const Image& reference) {
  require_same_size(approx, reference);
  const std::array<int, 3> ca = rgb_channels(approx, "approx");
  const std::array<int, 3> cr = rgb_channels(reference, "reference");
  double squared = 0.0;
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        const double d = double(approx.at(x, y, ca[c])) - double(reference.at(x, y, cr[c]));
        squared += d * d;
      }
    }
  }
  ImageMetrics metrics;
  const double mse = squared / (3.0 * double(reference.width()) * double(reference.height()));
  metrics.rmse = std::sqrt(mse);
  metrics.psnr_db =
      mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
  metrics.ssim = ssim(approx, reference);
  return metrics;
}

void check_region(const std::optional<PixelRegion>& region, int width, int height) {
  if (region && (region->x1 > width || region->y1 > height))
    throw UsageError("--region lies outside the " + std::to_string(width) + "x" +
                     std::to_string(height) + " image");
}

VisibilityMetrics compare_visibility(const Image& approx, const Image& reference,
                                     const std::string& light_name) {
  require_same_size(approx, reference);
  const std::string channel = "vis." + light_name;
  const int va = require_channel(approx, channel, "approx");
  const int vr = require_channel(reference, channel, "reference");
  const int reach = require_channel(reference, "reach." + light_name, "reference");

  VisibilityMetrics metrics;
  long long false_shadow = 0, false_lit = 0;
  double squared = 0.0;
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      // Background, and points the light cannot reach (outside a spot cone, facing away),
      // carry no visibility to compare.
      if (!(reference.at(x, y, reach) > 0.0f)) continue;
      ++metrics.shading_pixels;
      const float a = approx.at(x, y, va), r = reference.at(x, y, vr);
      const bool approx_shadowed = a < kShadowedBelow, reference_shadowed = r < kShadowedBelow;
      if (approx_shadowed && !reference_shadowed) ++false_shadow;
      if (!approx_shadowed && reference_shadowed) ++false_lit;
      const double d = double(a) - double(r);
      squared += d * d;
    }
  }
  if (metrics.shading_pixels > 0) {
    const double n = double(metrics.shading_pixels);
    metrics.false_shadow_fraction = double(false_shadow) / n;
    metrics.false_lit_fraction = double(false_lit) / n;
    metrics.mismatch_fraction = double(false_shadow + false_lit) / n;
    metrics.visibility_rmse = std::sqrt(squared / n);
  }
  return metrics;
}

Image error_image(const Image& approx, const Image& reference) {
  require_same_size(approx, reference);
  const std::array<int, 3> ca = rgb_channels(approx, "approx");
  const std::array<int, 3> cr = rgb_channels(reference, "reference");
  Image error(reference.width(), reference.height(), {"error"});
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      float sum = 0.0f;
      for (int c = 0; c < 3; ++c)
        sum += std::fabs(approx.at(x, y, ca[c]) - reference.at(x, y, cr[c]));
      error.at(x, y, 0) = sum / 3.0f;
    }
  }
  return error;
}

}  // namespace mapray
