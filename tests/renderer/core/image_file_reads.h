// What the codec tests share: a file read through one image-file interface (a codec or the
// OpenImageIO module), and the check that two interfaces read it alike, bit for bit.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/core/image_file_module.h"

namespace mapray::image_file::test_reads {

struct Read {
  std::string failure;
  Spec spec;
  std::vector<float> pixels;
};

inline Read read_with(const Functions& io, const std::filesystem::path& path) {
  Read r;
  r.failure = io.read_spec(path.string(), r.spec);
  if (!r.failure.empty()) return r;
  r.pixels.assign(size_t(r.spec.width) * r.spec.height * r.spec.channels, -1.0f);
  r.failure = io.read_pixels(path.string(), r.spec, r.pixels.data());
  return r;
}

// Both reads succeeded with the same spec and the same floats (NaNs included, by their bits).
inline void expect_same_read(const Read& ours, const Read& theirs, const std::string& tag) {
  ASSERT_EQ(ours.failure, "") << tag;
  ASSERT_EQ(theirs.failure, "") << tag;
  EXPECT_EQ(ours.spec.width, theirs.spec.width) << tag;
  EXPECT_EQ(ours.spec.height, theirs.spec.height) << tag;
  EXPECT_EQ(ours.spec.channels, theirs.spec.channels) << tag;
  EXPECT_EQ(ours.spec.channel_names, theirs.spec.channel_names) << tag;
  EXPECT_EQ(ours.spec.float_samples, theirs.spec.float_samples) << tag;
  EXPECT_EQ(ours.spec.deep, theirs.spec.deep) << tag;
  EXPECT_EQ(ours.spec.depth, theirs.spec.depth) << tag;
  ASSERT_EQ(ours.pixels.size(), theirs.pixels.size()) << tag;
  EXPECT_EQ(std::memcmp(ours.pixels.data(), theirs.pixels.data(), ours.pixels.size() * 4), 0)
      << tag;
}

}  // namespace mapray::image_file::test_reads
