// The image-file module: OpenImageIO, with the 250-odd shared libraries it pulls in, is linked
// only into libmapray_image_io.so (renderer/image_io/), which mapray opens beside its own
// executable on the first read of an image that is neither PNG (png_codec.h) nor a plain EXR
// (exr_codec.h); every image mapray writes is one of those. A run whose images are all such
// never pays the dynamic loader for those libraries.
//
// The interface is plain data and function pointers; the module knows nothing of mapray's
// errors, temporary files or warnings (image.cpp keeps those), so no state is duplicated.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mapray::image_file {

struct Spec {
  int width = 0, height = 0, channels = 0, depth = 1;
  bool deep = false;
  bool float_samples = false;  // EXR, HDR, float TIFF: linear by convention
  std::vector<std::string> channel_names;
};

struct WriteSpec {
  int width = 0, height = 0, channels = 0;
  bool uint8 = false;                      // else 32-bit float samples
  std::vector<std::string> channel_names;  // empty: the format's defaults
  int alpha_channel = -1, z_channel = -1;
  std::string compression, date_time, color_space;  // empty: not set
};

// Each returns "" on success, else what failed with the library's message.
struct Functions {
  int abi_version;
  size_t spec_bytes, write_spec_bytes;  // sizeof(Spec), sizeof(WriteSpec) as the module saw them
  std::string (*write)(const std::string& path, const WriteSpec& spec, const void* pixels);
  // Unassociated alpha is kept as stored (PNG and TIFF readers would premultiply it).
  std::string (*read_spec)(const std::string& path, Spec& spec);
  // Every channel as floats into pixels (spec's width x height x channels).
  std::string (*read_pixels)(const std::string& path, const Spec& spec, float* pixels);
};

inline constexpr int kAbiVersion = 1;
inline constexpr const char* kEntryPoint = "mapray_image_file_functions";

// The module's functions, loaded on first use; throws RuntimeFailure when it cannot be loaded.
const Functions& module();

}  // namespace mapray::image_file
