// The size a PNG or JPEG header claims, read before anything is decoded.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "renderer/core/encoded_image_size.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

TEST(EncodedImageSize, ReadsACommittedPng) {
  std::ifstream in(test::source_dir() / "scenes/assets/bricks_512.png", std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
  const auto size = encoded_image_size(bytes.data(), bytes.size());
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width, 512);
  EXPECT_EQ(size->height, 512);
}

TEST(EncodedImageSize, ReadsAJpegFrameHeaderPastOtherSegments) {
  // SOI, an APP0 segment of 16 bytes, then SOF0: precision 8, height 300, width 70000 & 0xffff.
  std::vector<unsigned char> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10};
  jpeg.resize(jpeg.size() + 14, 0);
  const std::vector<unsigned char> frame = {0xff, 0xc0, 0x00, 0x11, 8, 0x01, 0x2c, 0xff, 0xf0};
  jpeg.insert(jpeg.end(), frame.begin(), frame.end());
  const auto size = encoded_image_size(jpeg.data(), jpeg.size());
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->height, 300);
  EXPECT_EQ(size->width, 0xfff0);
}

TEST(EncodedImageSize, OtherBytesHaveNoClaim) {
  const unsigned char text[] = "not an image at all";
  EXPECT_FALSE(encoded_image_size(text, sizeof(text)).has_value());
  const unsigned char truncated_png[] = {0x89, 'P', 'N', 'G'};
  EXPECT_FALSE(encoded_image_size(truncated_png, sizeof(truncated_png)).has_value());
  const unsigned char truncated_jpeg[] = {0xff, 0xd8, 0xff, 0xc0, 0x00};
  EXPECT_FALSE(encoded_image_size(truncated_jpeg, sizeof(truncated_jpeg)).has_value());
}

}  // namespace
}  // namespace mapray
