// EXR read and written by OpenEXR in this process, as the image-file module
// (image_file_module.h) would: a run whose images are PNG and plain EXR then never opens the
// module, whose OpenImageIO and its ~250 libraries take about 0.3 s to load. OpenEXR is loaded
// already (part files are written with it).
//
// Written: flat scanline files of float samples, OpenImageIO's to the byte. Read: the files
// exr_codec_reads() accepts, with OpenImageIO's channel order and the same floats (half
// samples widen exactly); any other EXR (deep, multi-part, mip-mapped, subsampled or integer
// channels) is the module's. exr_codec_test holds both against the module.
#pragma once

#include <string>

#include "renderer/core/image_file_module.h"

namespace mapray::image_file {

// write: the spec's channel names, compression ("none", "rle", "zips", "zip", "piz") and date
// (capDate); float samples only. Alpha and depth channels are named, nothing more (OpenImageIO
// stores no attribute for them). read_spec and read_pixels: the files exr_codec_reads takes.
const Functions& exr_codec();

// Whether the file is an EXR that exr_codec reads as the module would: a single part, flat,
// scanline or single-level tiled, every channel half or float at full resolution. False for
// anything else, a damaged file included (the module then says what is wrong with it).
bool exr_codec_reads(const std::string& path);

}  // namespace mapray::image_file
