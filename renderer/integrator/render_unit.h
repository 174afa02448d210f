// What one process of a split render does: a band of the film's rows, a range of its samples,
// or both (`mapray render --tile I/N --samples A:B`). Bands are whole rows of the 16x16 render
// tiles, so every pixel is traced in the same packets as in one process and its value is the
// same bits; sample ranges are summed as sample_tree.h says.
#pragma once

#include <optional>
#include <string>

#include "renderer/integrator/sample_tree.h"

namespace mapray {

struct RenderUnit {
  int tile = 0, tiles = 1;             // band `tile` of `tiles`
  std::optional<SampleRange> samples;  // every sample when empty
  bool whole() const { return tiles == 1 && !samples; }
};

// Film rows [y0, y1).
struct RowBand {
  int y0 = 0, y1 = 0;
};

// Band `tile` of `tiles`: tile rows split as evenly as whole rows allow.
RowBand band_rows(int tile, int tiles, int height);

// Throws UsageError when the unit does not fit the scene: more bands than tile rows, or a
// sample range that sample_range_problem refuses.
void check_render_unit(const RenderUnit& unit, int height, int spp);

// "tile 2/8", "samples 0:64", "tile 2/8 samples 0:64", "whole".
std::string unit_name(const RenderUnit& unit);

}  // namespace mapray
