#include "renderer/integrator/render_unit.h"

#include <cstdio>

#include "renderer/core/errors.h"
#include "renderer/integrator/frame.h"

namespace mapray {

namespace {

int tile_rows(int height) {
  return (height + kRenderTileSize - 1) / kRenderTileSize;
}

}  // namespace

RowBand band_rows(int tile, int tiles, int height) {
  const long rows = tile_rows(height);
  const int first = static_cast<int>(rows * tile / tiles);
  const int last = static_cast<int>(rows * (tile + 1) / tiles);
  return {first * kRenderTileSize, std::min(last * kRenderTileSize, height)};
}

void check_render_unit(const RenderUnit& unit, int height, int spp) {
  if (unit.tiles > tile_rows(height)) {
    throw UsageError("--tile " + std::to_string(unit.tile) + "/" + std::to_string(unit.tiles) +
                     ": the film has " + std::to_string(tile_rows(height)) + " bands of " +
                     std::to_string(kRenderTileSize) + " rows, fewer than " +
                     std::to_string(unit.tiles) + " tiles");
  }
  if (!unit.samples) return;
  const std::string problem = sample_range_problem(*unit.samples, spp);
  if (!problem.empty()) {
    throw UsageError("--samples " + std::to_string(unit.samples->begin) + ":" +
                     std::to_string(unit.samples->end) + ": " + problem);
  }
}

std::string unit_name(const RenderUnit& unit) {
  std::string name;
  if (unit.tiles > 1) name = "tile " + std::to_string(unit.tile) + "/" + std::to_string(unit.tiles);
  if (unit.samples) {
    if (!name.empty()) name += " ";
    name +=
        "samples " + std::to_string(unit.samples->begin) + ":" + std::to_string(unit.samples->end);
  }
  return name.empty() ? "whole" : name;
}

}  // namespace mapray
