// A part's pixels on disk: an uncompressed scanline EXR with one string attribute, its
// description, written and read with OpenEXR alone. A task process then never opens the
// image-file module (image_file_module.h): OpenImageIO's 250-odd libraries take 0.3 s to
// load, OpenEXR's ten 2 ms, and a sweep's unit can take less than a second in all.
// Any EXR reader opens a part; mapray opens only files it could have written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/image.h"

namespace mapray {

// 32-bit unsigned words per pixel and channel (a sample range's sums, stored exactly).
struct WordImage {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  std::vector<uint32_t> words;  // row by row, channel_names.size() per pixel
};

// Write to a temporary beside `path`, synced to the disk, and rename it into place (a killed
// writer leaves no file that looks complete), the description stored as the string attribute
// `attribute`. Throw IoError naming the path when any write, the sync, the close or the rename
// fails (a full disk): the temporary is then removed, and no part is left.
void write_part_floats(const Image& film, const std::string& path, const std::string& attribute,
                       const std::string& description);
void write_part_words(const WordImage& image, const std::string& path, const std::string& attribute,
                      const std::string& description);

// The string attribute `attribute` of the EXR at `path`, or "" when it has none. Throws
// UsageError naming the path for a file that is not a flat scanline EXR.
std::string read_part_attribute(const std::string& path, const std::string& attribute);

// The pixels, channels in the file's (sorted) order. Throw UsageError naming the path for a
// file that cannot be read, is too large, or stores another sample type (floats, words).
Image read_part_floats(const std::string& path);
WordImage read_part_words(const std::string& path);

// The part at `path` written to `out` with another description and the same pixels, bit for
// bit, floats or words as they are (tests and the fuzzer forge descriptions with it).
void copy_part_with_description(const std::string& path, const std::string& out,
                                const std::string& attribute, const std::string& description);

}  // namespace mapray
