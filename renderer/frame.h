// Traces one frame of an already built scene: parallel 16x16 tiles (TBB), one integrator.
#pragma once

#include <vector>

#include "renderer/core/image.h"
#include "renderer/integrator.h"
#include "renderer/render.h"
#include "renderer/scene/build.h"

namespace mapray {

// Pixels per side of the square tiles the frame is shaded in (row-major tile order, pixels
// row-major within a tile).
inline constexpr int kRenderTileSize = 16;

struct FrameOutput {
  Image film;
  double render_s = 0.0;
  RayCounts counts;
};

// log, when given, receives every ray traced, tile by tile in a fixed order (bench replays
// them through raw Embree).
FrameOutput render_frame(const BuiltScene& scene, const RenderOptions& options,
                         std::vector<RecordedRay>* log = nullptr);

// The number of threads to use for a requested count (0: all cores).
int resolve_threads(int requested);

}  // namespace mapray
