// Error metrics of an approximate render against its reference, computed on the same pixels:
// RMSE and PSNR on linear radiance, SSIM on the tone-mapped image, and per-light visibility
// agreement split into false shadow (acne) and false lit (leaks, peter-panning).
#pragma once

#include <optional>
#include <string>

#include "renderer/core/image.h"

namespace mapray {

struct ImageMetrics {
  double rmse = 0.0;
  // 10 log10(1 / MSE) with peak 1; +infinity when the images are identical.
  double psnr_db = 0.0;
  double ssim = 1.0;
};

// Over the R, G, B channels of both images. Throws std::invalid_argument when the sizes
// differ, an image is empty, or a channel is missing.
ImageMetrics compare_images(const Image& approx, const Image& reference);

// Mean SSIM (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5, K1 = 0.01, K2 = 0.03,
// L = 1) of the luma of the tone-mapped images (clamped to [0,1], sRGB-encoded). The window
// is clipped at the border and its weights renormalised, so every pixel counts and images
// smaller than the window still get a score. Same preconditions as compare_images.
double ssim(const Image& approx, const Image& reference);

struct VisibilityMetrics {
  double mismatch_fraction = 0.0;      // shadowed in one image, lit in the other
  double false_shadow_fraction = 0.0;  // approx shadowed, reference lit (acne)
  double false_lit_fraction = 0.0;     // approx lit, reference shadowed (leaks)
  double visibility_rmse = 0.0;
  long long shading_pixels = 0;  // reference pixels the light reaches (reach.NAME > 0)
};

// The pixels x0 <= x < x1, y0 <= y < y1 that metrics are measured over (e.g. the far half of
// a plane, where minification happens).
struct PixelRegion {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Throws UsageError when region (if any) leaves a width x height image.
void check_region(const std::optional<PixelRegion>& region, int width, int height);

// A pixel is shadowed when its visibility is below this.
inline constexpr float kShadowedBelow = 0.5f;

// Compares channel `vis.<light_name>` of both films over the pixels whose reference
// `reach.<light_name>` is > 0; fractions are of those pixels (0 when there are none). Throws
// std::invalid_argument when the sizes differ or a channel is missing.
VisibilityMetrics compare_visibility(const Image& approx, const Image& reference,
                                     const std::string& light_name);

// One channel "error": the mean absolute R, G, B difference per pixel.
// Throws std::invalid_argument like compare_images.
Image error_image(const Image& approx, const Image& reference);

}  // namespace mapray
