// The option values that are more than a number: a band of a split (I/N), a range of samples
// or of a sweep's units (A:B, or K), a region of pixels (X0,Y0,X1,Y1), a size in bytes (8G)
// and a file of one kind (.png).
// Each form is a CLI11 validator, so a malformed value is refused with its option's name while
// the command line is parsed, before a scene is read; its reader then gives the value of a
// text the validator passed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "renderer/analysis/metrics.h"
#include "renderer/commands/sweep.h"
#include "renderer/integrator/render_unit.h"

namespace mapray::cli {

// "I/N" with 0 <= I < N: band I of N.
CLI::Validator band_form();
// "A:B" with 0 <= A < B: samples A..B-1.
CLI::Validator sample_range_form();
// "K", or "A:B" with 0 <= A < B: units A..B-1.
CLI::Validator unit_range_form();
// "X0,Y0,X1,Y1" in pixels with 0 <= X0 < X1 and 0 <= Y0 < Y1.
CLI::Validator region_form();
// A size as parse_byte_size() reads it.
CLI::Validator byte_size_form();
// A path whose file name ends in `extension` (".png").
CLI::Validator file_ending(const std::string& extension);

// The values of texts their validators passed (std::logic_error for any other).
RenderUnit band_of(const std::string& text);
SampleRange sample_range_of(const std::string& text);
SweepOptions::Units unit_range_of(const std::string& text);
PixelRegion region_of(const std::string& text);

}  // namespace mapray::cli
