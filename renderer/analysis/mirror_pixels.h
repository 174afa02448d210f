// The error on a frame's mirror pixels alone: an environment map changes only what mirrors
// show, so the error over the whole frame dilutes it by the pixels that are not mirrors.
//
// Method: a pixel is a mirror pixel when, in the reference film, at least one camera sample
// hit a surface (its `depth` channel is positive) and none was shaded by direct light (its
// `coverage` channel is 0): every sample that hit, hit a mirror. Mixed pixels along a
// mirror's outline are not counted.
#pragma once

#include "renderer/core/image.h"

namespace mapray {

struct MaskedError {
  long long pixels = 0;
  double rmse = 0.0;  // over the pixels' R, G, B; NaN when there are none
  // 10 log10(1 / MSE), peak 1; +infinity when they agree, NaN when there are no pixels.
  double psnr_db = 0.0;
};

// One channel, "mirror": 1 on the reference's mirror pixels, else 0. Throws
// std::invalid_argument when the film lacks `depth` or `coverage`.
Image mirror_mask(const Image& reference);

// The mirror pixels' error, and its split by what the reference's reflection shows: a mirror
// (mirror_in_mirror > 0 on any of the pixel's samples: a mirror reflecting itself or another,
// which a map of the surroundings cannot hold) or the surroundings alone (what is left:
// parallax and filtering). Without that channel in the reference every mirror pixel counts as
// surroundings.
struct MirrorError {
  MaskedError all, mirror_in_mirror, surroundings;
};

// approx against reference on the reference's mirror pixels. Throws std::invalid_argument
// when the sizes differ or a channel is missing.
MirrorError mirror_error(const Image& approx, const Image& reference);

}  // namespace mapray
