// `mapray compare`: render a scene as written (approx) and with every approximation swapped
// for its reference, on the same pixels, and report error, time and memory side by side.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "renderer/analysis/comparison.h"
#include "renderer/analysis/metrics.h"
#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/scene/approximation.h"

namespace mapray {

struct CompareOptions {
  std::string out_dir;
  std::optional<int> reference_spp;   // overrides render.reference_spp of the scene
  std::optional<PixelRegion> region;  // metrics over these pixels only
  // Swap only this approximation (an approximation.h name) for its reference; everything
  // else, samples per pixel included, stays as written.
  std::optional<std::string> only;
  // Also render the reference with its displaced objects' shadows cast by their undisplaced
  // surfaces (with_undisplaced_shadows) and report the error's sources (ErrorSources).
  bool error_sources = false;
  RenderOptions render;
  // Render only this band of the reference, as out_dir/parts/reference-I.exr (part_file.h),
  // and write nothing else: a unit of `compare --slurm`.
  std::optional<RenderUnit> reference_tile;
  // Take the reference from those parts, merged, instead of rendering it. Its render time is
  // then the sum of the parts' (their work), its build time the longest part's.
  bool reference_from_parts = false;
};

// What a compare measured and wrote.
struct CompareResult {
  Comparison comparison;
  float error_scale = 0.0f;                  // error mapped to the top of error.png's colour bar
  double approx_s = 0.0, reference_s = 0.0;  // render times
  double approx_build_s = 0.0, reference_build_s = 0.0;  // build times
  std::string report_json_path, report_html_path;
};

// Loads the scene (with overrides), renders it and to_reference(scene, reference_spp), and
// writes into out_dir (created if needed): approx.exr, reference.exr (every film channel),
// approx.png, reference.png, error.png, lod.png (the approximation's mip levels in false colour),
// report.json, report.html. Each file is written to a
// temporary name and renamed, so a failure leaves no partial file.
// Throws SceneError, IoError, RuntimeFailure.
CompareResult run_compare(const std::string& scene_path, const std::vector<Override>& overrides,
                          const CompareOptions& options);

}  // namespace mapray
