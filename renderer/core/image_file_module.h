// The image-file module: OpenImageIO, with the 250-odd shared libraries it pulls in, is linked
// only into libmapray_image_io.so (renderer/image_io/), which mapray opens beside its own
// executable on the first image read or write. `mapray --help`, and any run that touches no
// image file, never pays the dynamic loader for them.
//
// The interface is plain data and function pointers; the module knows nothing of mapray's
// errors, temporary files or warnings (image.cpp keeps those), so no state is duplicated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mapray::image_file {

struct Spec {
  int width = 0, height = 0, channels = 0, depth = 1;
  bool deep = false;
  bool float_samples = false;  // EXR, HDR, float TIFF: linear by convention
  std::vector<std::string> channel_names;
  // The file's string attributes whose names start with kAttributePrefix.
  std::vector<std::pair<std::string, std::string>> attributes;
};

// Attributes mapray writes and reads back (a part's description) start with this.
inline constexpr const char* kAttributePrefix = "mapray";

struct WriteSpec {
  int width = 0, height = 0, channels = 0;
  bool uint8 = false;                      // else 32-bit float samples
  bool uint32 = false;                     // 32-bit unsigned samples (EXR)
  std::vector<std::string> channel_names;  // empty: the format's defaults
  int alpha_channel = -1, z_channel = -1;
  std::string compression, date_time, color_space;              // empty: not set
  std::vector<std::pair<std::string, std::string>> attributes;  // string attributes to write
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
  // Every channel as 32-bit unsigned integers, as stored (a uint32 file).
  std::string (*read_uint32_pixels)(const std::string& path, const Spec& spec, uint32_t* pixels);
};

inline constexpr int kAbiVersion = 2;
inline constexpr const char* kEntryPoint = "mapray_image_file_functions";

// The module's functions, loaded on first use; throws RuntimeFailure when it cannot be loaded.
const Functions& module();

}  // namespace mapray::image_file
