// Traces one frame of an already built scene: parallel 16x16 tiles (TBB), one integrator.
#pragma once

#include <algorithm>
#include <vector>

#include "renderer/core/image.h"
#include "renderer/integrator/built_scene.h"
#include "renderer/integrator/integrator.h"
#include "renderer/integrator/render_options.h"

namespace mapray {

// Pixels per side of the square tiles the frame is shaded in, in row-major tile order (within
// a tile the integrator orders pixels for its packets, integrator.h).
inline constexpr int kRenderTileSize = 16;

// The frame's tiles in render order: tile `index` of tile_count() covers [x0, x1) x [y0, y1).
// Everything that walks the frame's pixels tile by tile (the light queries) walks these.
inline int tile_count(int width, int height) {
  return ((width + kRenderTileSize - 1) / kRenderTileSize) *
         ((height + kRenderTileSize - 1) / kRenderTileSize);
}
inline PixelRect frame_tile(int index, int width, int height) {
  const int tiles_x = (width + kRenderTileSize - 1) / kRenderTileSize;
  const int x0 = (index % tiles_x) * kRenderTileSize, y0 = (index / tiles_x) * kRenderTileSize;
  return {x0, y0, std::min(x0 + kRenderTileSize, width), std::min(y0 + kRenderTileSize, height)};
}

struct FrameOutput {
  Image film;
  RowBand rows;
  std::vector<SampleNode> sum_nodes;
  std::vector<uint32_t> sum_words;  // options.unit's sample range (RenderResult::sum_words)
  double render_s = 0.0;
  RayCounts counts;
};

// options.unit, when not whole, renders its band (film holds those rows) and its samples.
// log, when given, receives every ray traced, tile by tile in a fixed order and in the batches
// traced (bench replays them through raw Embree).
FrameOutput render_frame(const BuiltScene& scene, const RenderOptions& options,
                         RayLog* log = nullptr);

// The number of threads to use for a requested count (0: all cores; more than TBB allows, one
// per core by default, is capped there).
int resolve_threads(int requested);

}  // namespace mapray
