// Traces one frame of an already built scene: parallel 16x16 tiles (TBB), one integrator.
#pragma once

#include <algorithm>
#include <vector>

#include "renderer/core/image.h"
#include "renderer/integrator.h"
#include "renderer/render.h"
#include "renderer/scene/build.h"

namespace mapray {

// Pixels per side of the square tiles the frame is shaded in (row-major tile order, pixels
// row-major within a tile).
inline constexpr int kRenderTileSize = 16;

// The frame's tiles in render order: tile `index` of tile_count() covers [x0, x1) x [y0, y1).
// Everything that walks the frame's pixels in the renderer's order (bench's replay, the light
// queries) walks these.
using PixelTile = PixelRect;
inline int tile_count(int width, int height) {
  return ((width + kRenderTileSize - 1) / kRenderTileSize) *
         ((height + kRenderTileSize - 1) / kRenderTileSize);
}
inline PixelTile frame_tile(int index, int width, int height) {
  const int tiles_x = (width + kRenderTileSize - 1) / kRenderTileSize;
  const int x0 = (index % tiles_x) * kRenderTileSize, y0 = (index / tiles_x) * kRenderTileSize;
  return {x0, y0, std::min(x0 + kRenderTileSize, width), std::min(y0 + kRenderTileSize, height)};
}

struct FrameOutput {
  Image film;
  double render_s = 0.0;
  RayCounts counts;
};

// log, when given, receives every ray traced, tile by tile in a fixed order and in the batches
// traced (bench replays them through raw Embree).
FrameOutput render_frame(const BuiltScene& scene, const RenderOptions& options,
                         RayLog* log = nullptr);

// The number of threads to use for a requested count (0: all cores; more than TBB allows, one
// per core by default, is capped there).
int resolve_threads(int requested);

}  // namespace mapray
