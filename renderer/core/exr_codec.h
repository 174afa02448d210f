// EXR written by OpenEXR in this process, as the image-file module (image_file_module.h) would
// write it: a render or a compare whose inputs are PNG then never opens the module, whose
// OpenImageIO and its ~250 libraries take about 0.3 s to load. OpenEXR is loaded already (part
// files are written with it). The files are OpenImageIO's to the byte (exr_codec_test).
// Reading EXR stays the module's: its channel order and pixel conversions are OpenImageIO's.
#pragma once

#include <string>

#include "renderer/core/image_file_module.h"

namespace mapray::image_file {

// Writes a flat scanline EXR of float samples with the spec's channel names, compression
// ("none", "rle", "zips", "zip", "piz") and date (capDate); "" or what failed. Alpha and depth
// channels are named, nothing more: OpenImageIO stores no attribute for them.
std::string write_exr(const std::string& path, const WriteSpec& spec, const void* pixels);

}  // namespace mapray::image_file
