// PNG read and written by libpng in this process, with the image-file module's interface
// (image_file_module.h): a scene whose images are all PNG never opens the module, whose
// OpenImageIO and its ~250 libraries take about 0.3 s to load, more than most of those scenes
// take to render.
//
// The results are the module's to the bit: the same transforms (palette and low bit depths
// expanded, tRNS made alpha, no gamma applied, alpha kept unassociated), the same channel
// names, the same integer-to-float scale, and files written with the same chunks and zlib
// settings (png_codec_test checks each against OpenImageIO).
#pragma once

#include <string>

#include "renderer/core/image_file_module.h"

namespace mapray::image_file {

// Writes 8-bit grey or RGB only (what mapray writes as PNG); any other spec is the module's.
const Functions& png_codec();

// Whether the file starts with the PNG signature (false when it cannot be opened).
bool has_png_signature(const std::string& path);

}  // namespace mapray::image_file
