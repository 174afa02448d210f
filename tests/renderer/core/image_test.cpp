// Image I/O: EXR keeps names and float values, PNG is clamped and sRGB-encoded, failures throw
// IoError and leave no file behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <OpenImageIO/imageio.h>

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

size_t file_count(const fs::path& dir) {
  return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(ImageIo, ExrRoundTripKeepsChannelNamesAndValues) {
  const fs::path dir = test::temp_dir("image-exr");
  const std::vector<std::string> names = {"R",   "G",   "B",   "coverage", "depth",
                                          "N.x", "N.y", "N.z", "vis.key"};
  Image image(5, 3, names);
  for (size_t i = 0; i < image.data().size(); ++i) {
    // Values a half-float file would round: the EXR must store full floats.
    image.data()[i] = 0.1f * float(i) - 3.0f + 1e-6f * float(i % 7);
  }
  image.at(4, 2, image.channel_index("depth")) = 12345.678f;
  const std::string path = (dir / "aov.exr").string();
  write_image(image, path);

  const Image back = read_image(path);
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 3);
  // OpenEXR stores channels sorted by name and OIIO reorders them on reading: compare by name.
  EXPECT_EQ(sorted(back.channel_names()), sorted(names));
  for (const std::string& name : names) {
    const int in = image.channel_index(name);
    const int out = back.channel_index(name);
    ASSERT_GE(out, 0) << name;
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 5; ++x) EXPECT_EQ(back.at(x, y, out), image.at(x, y, in)) << name;
    }
  }
  EXPECT_EQ(file_count(dir), 1u);  // the temporary was renamed, not left beside it
}

TEST(ImageIo, ExrWritesOfOneImageAreByteIdentical) {
  const fs::path dir = test::temp_dir("image-exr-date");
  Image image(4, 2, {"R", "G", "B", "depth"});
  for (size_t i = 0; i < image.data().size(); ++i) image.data()[i] = 0.25f * float(i);
  const std::string a = (dir / "a.exr").string(), b = (dir / "b.exr").string();
  write_image(image, a);
  write_image(image, b);
  EXPECT_EQ(read_bytes(a), read_bytes(b));
  // The date is the fixed one, not the time of writing (which two quick writes could share).
  auto in = OIIO::ImageInput::open(a);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("DateTime"), kExrDateTime);
}

TEST(ImageIo, PngIsClampedAndSrgbEncoded) {
  const fs::path dir = test::temp_dir("image-png");
  Image image(4, 1, {"R", "G", "B", "depth"});
  const float linear[4] = {0.0f, 0.5f, 1.0f, 0.002f};
  for (int x = 0; x < 4; ++x) {
    image.at(x, 0, 0) = linear[x];
    image.at(x, 0, 1) = -1.0f;  // clamps to 0
    image.at(x, 0, 2) = 7.0f;   // clamps to 255
    image.at(x, 0, 3) = 42.0f;  // AOV: not written
  }
  const std::string path = (dir / "out.png").string();
  write_image(image, path);
  const Image back = read_image(path);
  ASSERT_EQ(back.channels(), 3);
  // read_image returns the stored 8-bit codes as code / 255, not linearised.
  const int expected_red[4] = {0, 188, 255, 7};  // 0.5 -> 0.7354; 0.002 -> 12.92 * 0.002
  for (int x = 0; x < 4; ++x) {
    EXPECT_EQ(std::lround(back.at(x, 0, 0) * 255.0f), expected_red[x]) << x;
    EXPECT_EQ(std::lround(back.at(x, 0, 1) * 255.0f), 0);
    EXPECT_EQ(std::lround(back.at(x, 0, 2) * 255.0f), 255);
  }
}

TEST(ImageIo, SingleChannelPngIsWrittenAsGrey) {
  const fs::path dir = test::temp_dir("image-grey");
  Image image(1, 1, {"Y"});
  image.at(0, 0, 0) = 1.0f;
  const std::string path = (dir / "grey.png").string();
  write_image(image, path);
  const Image back = read_image(path);
  for (int c = 0; c < back.channels(); ++c) EXPECT_FLOAT_EQ(back.at(0, 0, c), 1.0f);
}

TEST(ImageIo, Rgb8PngKeepsBytes) {
  const fs::path dir = test::temp_dir("image-rgb8");
  const std::string path = (dir / "heat.png").string();
  write_png_rgb8(path, 2, 1, {1, 2, 3, 250, 251, 252});
  const Image back = read_image(path);
  ASSERT_EQ(back.width(), 2);
  EXPECT_EQ(std::lround(back.at(0, 0, 2) * 255.0f), 3);
  EXPECT_EQ(std::lround(back.at(1, 0, 0) * 255.0f), 250);
  EXPECT_THROW(write_png_rgb8((dir / "short.png").string(), 2, 2, {1, 2, 3}), IoError);
  EXPECT_FALSE(fs::exists(dir / "short.png"));
}

TEST(ImageIo, UnsupportedExtensionThrowsAndNamesTheChoices) {
  const fs::path dir = test::temp_dir("image-ext");
  Image image(2, 2, {"R", "G", "B"});
  const std::string path = (dir / "out.jpg").string();
  try {
    write_image(image, path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(".exr"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".png"), std::string::npos);
  }
  EXPECT_EQ(file_count(dir), 0u);
  EXPECT_TRUE(is_supported_output("a/b.EXR"));
  EXPECT_TRUE(is_supported_output("b.png"));
  EXPECT_FALSE(is_supported_output("b.tiff"));
  EXPECT_FALSE(is_supported_output("noext"));
}

TEST(ImageIo, FailedWriteLeavesNoFile) {
  const fs::path dir = test::temp_dir("image-fail");
  Image image(2, 2, {"R", "G", "B"});
  // The target is a folder: the temporary is written, the rename fails, the temporary must go.
  fs::create_directory(dir / "taken.exr");
  EXPECT_THROW(write_image(image, (dir / "taken.exr").string()), IoError);
  EXPECT_EQ(file_count(dir), 1u);
  EXPECT_TRUE(fs::is_directory(dir / "taken.exr"));
  // A missing folder fails at open.
  EXPECT_THROW(write_image(image, (dir / "missing" / "x.png").string()), IoError);
  EXPECT_EQ(file_count(dir), 1u);
  // An empty image is refused before anything is created.
  EXPECT_THROW(write_image(Image(0, 0, {"R", "G", "B"}), (dir / "empty.png").string()), IoError);
  EXPECT_EQ(file_count(dir), 1u);
}

TEST(ImageIo, ReadErrorsNameThePath) {
  const fs::path dir = test::temp_dir("image-read");
  const std::string missing = (dir / "missing.png").string();
  try {
    read_image(missing);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), missing);
  }
  const std::string garbage = test::write_file(dir / "garbage.png", "not a png").string();
  EXPECT_THROW(read_image(garbage), IoError);
}

TEST(ImageChannels, IndexAndSelect) {
  Image image(2, 1, {"R", "G", "B", "depth"});
  for (size_t i = 0; i < image.data().size(); ++i) image.data()[i] = float(i);
  EXPECT_EQ(image.channel_index("depth"), 3);
  EXPECT_EQ(image.channel_index("Z"), -1);
  const Image picked = image.select({"depth", "R"});
  ASSERT_EQ(picked.channels(), 2);
  EXPECT_EQ(picked.channel_names()[0], "depth");
  EXPECT_EQ(picked.at(1, 0, 0), image.at(1, 0, 3));
  EXPECT_EQ(picked.at(1, 0, 1), image.at(1, 0, 0));
  EXPECT_THROW(image.select({"nope"}), std::invalid_argument);
}

TEST(SrgbTransfer, KnownValuesAndInverse) {
  EXPECT_FLOAT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.214041f, 1e-6f);
  EXPECT_NEAR(srgb_to_linear(0.04045f), 0.04045f / 12.92f, 1e-7f);  // linear segment
  EXPECT_NEAR(linear_to_srgb(0.214041f), 0.5f, 1e-6f);
  for (float v = 0.0f; v <= 1.0f; v += 1.0f / 64.0f) {
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 2e-6f) << v;
  }
}

}  // namespace
}  // namespace mapray
