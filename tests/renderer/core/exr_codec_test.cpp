// The in-process EXR writer against OpenImageIO's module, which it stands in for: the same
// channels, compressions and date give the same bytes; what it cannot write it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "renderer/core/exr_codec.h"
#include "renderer/core/image_file_module.h"
#include "tests/test_util.h"

namespace mapray::image_file {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

WriteSpec float_spec(std::vector<std::string> names, const std::string& compression) {
  WriteSpec spec;
  spec.width = 53;
  spec.height = 41;  // not a whole number of a zip block's 16 rows
  spec.channels = int(names.size());
  spec.channel_names = std::move(names);
  spec.compression = compression;
  return spec;
}

// Values of every kind a film holds: smooth, noisy, negative, huge, infinite and NaN.
std::vector<float> film_values(const WriteSpec& spec) {
  std::vector<float> pixels(size_t(spec.width) * spec.height * spec.channels);
  for (size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = float(i % 97) * 0.013f - float((i * 2654435761u) % 1000) * 1e-4f;
  pixels[5] = -3.5f;
  pixels[17] = 3e38f;
  pixels[40] = std::numeric_limits<float>::infinity();
  pixels[41] = std::numeric_limits<float>::quiet_NaN();
  return pixels;
}

TEST(ExrCodec, WritesTheBytesOpenImageIoWrites) {
  const fs::path dir = test::temp_dir("exr-codec-write");
  const std::vector<std::vector<std::string>> channel_sets = {
      {"R", "G", "B"},
      {"R", "G", "B", "A", "Z"},
      {"R", "G", "B", "coverage", "depth", "N.x", "N.y", "N.z", "vis.key", "reach.key"},
      {"Y"}};
  int n = 0;
  for (const std::vector<std::string>& names : channel_sets) {
    for (const char* compression : {"zip", "zips", "none", "rle", "piz"}) {
      WriteSpec spec = float_spec(names, compression);
      const auto index = [&](const char* name) {
        const auto found = std::find(names.begin(), names.end(), name);
        return found == names.end() ? -1 : int(found - names.begin());
      };
      spec.alpha_channel = index("A");
      spec.z_channel = index("Z");
      spec.date_time = n % 2 ? "1970:01:01 00:00:00" : "";
      const std::vector<float> pixels = film_values(spec);
      const std::string tag = std::to_string(names.size()) + compression + spec.date_time;
      const fs::path ours = dir / ("ours" + std::to_string(n) + ".exr");
      const fs::path theirs = dir / ("theirs" + std::to_string(n) + ".exr");
      ++n;
      ASSERT_EQ(write_exr(ours.string(), spec, pixels.data()), "") << tag;
      ASSERT_EQ(module().write(theirs.string(), spec, pixels.data()), "") << tag;
      const std::string a = read_bytes(ours), b = read_bytes(theirs);
      if (spec.date_time.empty()) {
        // Without a date OpenImageIO stamps the time of writing: compare the sizes only.
        EXPECT_EQ(a.size() + std::string("capDate").size() + 1 + 7 + 4 + 19, b.size()) << tag;
        continue;
      }
      EXPECT_TRUE(a == b) << tag << ": " << a.size() << " bytes against " << b.size();
    }
  }
}

TEST(ExrCodec, RefusesWhatItCannotWrite) {
  const fs::path dir = test::temp_dir("exr-codec-refuse");
  const std::vector<float> pixels(53 * 41 * 3);
  const WriteSpec unnamed = float_spec({}, "zip");
  WriteSpec three = float_spec({"R", "G", "B"}, "zip");
  three.channel_names.clear();
  EXPECT_NE(write_exr((dir / "a.exr").string(), three, pixels.data()), "");
  EXPECT_NE(write_exr((dir / "b.exr").string(), unnamed, pixels.data()), "");
  EXPECT_NE(write_exr((dir / "c.exr").string(), float_spec({"R", "R", "B"}, "zip"),
                      pixels.data()),
            "");
  EXPECT_NE(write_exr((dir / "d.exr").string(), float_spec({"R", "G", "B"}, "b44"),
                      pixels.data()),
            "");
  WriteSpec bytes = float_spec({"R", "G", "B"}, "zip");
  bytes.uint8 = true;
  EXPECT_NE(write_exr((dir / "e.exr").string(), bytes, pixels.data()), "");
  for (const char* name : {"a.exr", "b.exr", "c.exr", "d.exr", "e.exr"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  // A file that exists already is not overwritten (the caller writes to a fresh temporary).
  test::write_file(dir / "taken.exr", "x");
  EXPECT_NE(write_exr((dir / "taken.exr").string(), float_spec({"R", "G", "B"}, "zip"),
                      pixels.data()),
            "");
  EXPECT_EQ(read_bytes(dir / "taken.exr"), "x");
}

}  // namespace
}  // namespace mapray::image_file
