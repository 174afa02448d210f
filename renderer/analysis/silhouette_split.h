// Where an approximation that keeps the outline (bump and normal mapping) parts from the
// geometry it imitates: the silhouette pixels, whose primary hits lie on different surfaces in
// the two films, against the interior ones, and how much of the error each holds.
//
// Method: a pixel is a silhouette pixel when its mean primary-hit depth (the films' `depth`
// channel) differs between the films by more than kSilhouetteDepth of the larger, or when
// only one film's rays hit anything there. Displacement moves a surface by a small fraction
// of its distance, so the interior stays below the threshold; an outline that moves puts the
// pixels it crosses over a farther surface or the background.
// Known failure modes: a surface seen so obliquely that its displacement moves the hit by
// more than kSilhouetteDepth of the distance counts as silhouette; mixed pixels along an
// outline that both films share count as interior unless their sample mixes differ enough.
#pragma once

#include "renderer/core/image.h"

namespace mapray {

inline constexpr float kSilhouetteDepth = 0.05f;

struct SilhouetteSplit {
  long long pixels = 0;
  long long silhouette_pixels = 0;
  double silhouette_rmse = 0.0;  // over the silhouette pixels' R, G, B (0 when none)
  double interior_rmse = 0.0;    // over the rest
  // The silhouette pixels' part of the summed squared error (0 when the images agree).
  double silhouette_share = 0.0;
};

// Bump mapping's error by what it leaves out, each a share of the summed squared error of the
// approximation against the reference: its silhouettes (SilhouetteSplit::silhouette_share);
// on the interior pixels, the displaced surface's shadows on itself (the reference against
// itself with shadows from the undisplaced surface, with_undisplaced_shadows in
// approximation.h); and the rest there, the approximation against that second reference
// (self-occlusion and shading). The three need not add up to 1: the parts are measured
// separately, not split from one sum.
struct ErrorSources {
  double silhouette = 0.0;
  double self_shadowing = 0.0;
  double self_occlusion_and_shading = 0.0;
};

// Throws std::invalid_argument as split_error does.
ErrorSources error_sources(const Image& approx, const Image& reference,
                           const Image& reference_undisplaced_shadows, const Image& mask);

// One channel, "silhouette": 1 on silhouette pixels, else 0. Throws std::invalid_argument
// when the sizes differ or a film lacks `depth`.
Image silhouette_mask(const Image& approx, const Image& reference);

// The error of approx against reference split by the mask. Throws std::invalid_argument when
// the sizes differ or a film lacks R, G, B.
SilhouetteSplit split_error(const Image& approx, const Image& reference, const Image& mask);

}  // namespace mapray
