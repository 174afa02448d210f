// Two renders of one scene compared: the image metrics, the error on and off silhouettes, each
// light's visibility and the mirrors' error. compare, sweep and frames all measure with it.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "renderer/analysis/metrics.h"
#include "renderer/analysis/mirror_pixels.h"
#include "renderer/analysis/silhouette_split.h"
#include "renderer/pipeline/render.h"

namespace mapray {

// The metrics of one approximate film against its reference.
struct Comparison {
  ImageMetrics image;
  SilhouetteSplit silhouette;           // the error on and off the pixels whose surfaces differ
  std::optional<ErrorSources> sources;  // with CompareOptions::error_sources
  std::map<std::string, VisibilityMetrics> lights;  // by light name, from the reference
  MirrorError mirrors;  // on the reference's mirror pixels (mirror_pixels.h)
};

// Both results must come from the same scene at the same resolution. Throws RuntimeFailure
// when the films do not match (size, missing channels).
// Metrics cover `region` when given (UsageError when it leaves the image), else every pixel.
Comparison compare_renders(const RenderResult& approx, const RenderResult& reference,
                           const std::optional<PixelRegion>& region = std::nullopt);

}  // namespace mapray
