// The in-process EXR codec against OpenImageIO's module, which it stands in for: the same
// channels, compressions and date give the same bytes; files of every layout it takes read to
// the same channel order and floats; what it cannot write it refuses, and what it does not
// read it leaves to the module.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "renderer/core/exr_codec.h"
#include "renderer/core/image_file_module.h"
#include "tests/renderer/core/image_file_reads.h"
#include "tests/test_util.h"

namespace mapray::image_file {
namespace {

namespace fs = std::filesystem;
using test_reads::expect_same_read;
using test_reads::read_with;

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
      ASSERT_EQ(exr_codec().write(ours.string(), spec, pixels.data()), "") << tag;
      ASSERT_EQ(module().write(theirs.string(), spec, pixels.data()), "") << tag;
      const std::string a = test::read_file(ours), b = test::read_file(theirs);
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
  EXPECT_NE(exr_codec().write((dir / "a.exr").string(), three, pixels.data()), "");
  EXPECT_NE(exr_codec().write((dir / "b.exr").string(), unnamed, pixels.data()), "");
  EXPECT_NE(exr_codec().write((dir / "c.exr").string(), float_spec({"R", "R", "B"}, "zip"),
                      pixels.data()),
            "");
  EXPECT_NE(exr_codec().write((dir / "d.exr").string(), float_spec({"R", "G", "B"}, "b44"),
                      pixels.data()),
            "");
  WriteSpec bytes = float_spec({"R", "G", "B"}, "zip");
  bytes.uint8 = true;
  EXPECT_NE(exr_codec().write((dir / "e.exr").string(), bytes, pixels.data()), "");
  for (const char* name : {"a.exr", "b.exr", "c.exr", "d.exr", "e.exr"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  // A file that exists already is not overwritten (the caller writes to a fresh temporary).
  test::write_file(dir / "taken.exr", "x");
  EXPECT_NE(exr_codec().write((dir / "taken.exr").string(), float_spec({"R", "G", "B"}, "zip"),
                      pixels.data()),
            "");
  EXPECT_EQ(test::read_file(dir / "taken.exr"), "x");
}

void expect_read_as_module(const fs::path& path) {
  ASSERT_TRUE(exr_codec_reads(path.string())) << path;
  expect_same_read(read_with(exr_codec(), path), read_with(module(), path), path.string());
}

// An EXR as another tool might store it: these channels (half unless named in `floats`),
// over a data window that need not start at (0, 0), scanline or tiled.
struct Layout {
  explicit Layout(std::vector<std::string> names, std::set<std::string> float_names = {},
                  Imath::Box2i data = Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(30, 20)))
      : channels(std::move(names)), floats(std::move(float_names)), window(data) {}
  std::vector<std::string> channels;
  std::set<std::string> floats;
  Imath::Box2i window;
  std::optional<Imf::TileDescription> tiles;
  Imf::PixelType other_type = Imf::HALF;
  int x_sampling = 1;
};

void write_layout(const fs::path& path, const Layout& layout) {
  Imf::Header header(layout.window, layout.window);
  const int width = layout.window.max.x - layout.window.min.x + 1;
  const int height = layout.window.max.y - layout.window.min.y + 1;
  std::vector<std::vector<float>> floats(layout.channels.size());
  std::vector<std::vector<half>> halves(layout.channels.size());
  std::vector<std::vector<unsigned>> words(layout.channels.size());
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < layout.channels.size(); ++c) {
    const std::string& name = layout.channels[c];
    const bool is_float = layout.floats.count(name) != 0;
    const Imf::PixelType type = is_float ? Imf::FLOAT : layout.other_type;
    const int sampling = c == 0 ? layout.x_sampling : 1;
    header.channels().insert(name, Imf::Channel(type, sampling, 1));
    const size_t n = size_t(width) * height;
    floats[c].resize(n);
    for (size_t i = 0; i < n; ++i)
      floats[c][i] = float((i * 7 + c * 13) % 101) * 0.37f - 9.0f + float(c) * 1e-3f;
    if (type == Imf::FLOAT) {
      frame.insert(name, Imf::Slice::Make(type, floats[c].data(), layout.window, sizeof(float),
                                          sizeof(float) * width, sampling, 1));
    } else if (type == Imf::HALF) {
      halves[c].assign(floats[c].begin(), floats[c].end());
      frame.insert(name, Imf::Slice::Make(type, halves[c].data(), layout.window, sizeof(half),
                                          sizeof(half) * width, sampling, 1));
    } else {
      words[c].assign(n, 7u);
      frame.insert(name, Imf::Slice::Make(type, words[c].data(), layout.window,
                                          sizeof(unsigned), sizeof(unsigned) * width));
    }
  }
  if (layout.tiles) {
    header.setTileDescription(*layout.tiles);
    Imf::TiledOutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    for (int level = 0; level < file.numLevels(); ++level)
      file.writeTiles(0, file.numXTiles(level) - 1, 0, file.numYTiles(level) - 1, level);
    return;
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

TEST(ExrCodec, ReadsWhatItWritesAsOpenImageIoDoes) {
  const fs::path dir = test::temp_dir("exr-codec-read-own");
  const std::vector<std::string> names = {"R",     "G",     "B",     "coverage", "depth", "N.x",
                                          "N.y",   "N.z",   "lod",   "vis.key",  "A",     "Z",
                                          "reach.key", "mirror_in_mirror"};
  const WriteSpec spec = float_spec(names, "zip");
  const std::vector<float> pixels = film_values(spec);
  const fs::path path = dir / "film.exr";
  ASSERT_EQ(exr_codec().write(path.string(), spec, pixels.data()), "");
  expect_read_as_module(path);
}

TEST(ExrCodec, ReadsEveryLayoutItTakesAsOpenImageIoDoes) {
  const fs::path dir = test::temp_dir("exr-codec-read-layouts");
  Layout rgba{{"A", "B", "G", "R"}};
  Layout layered{{"R", "G", "B", "Y", "Z", "Zback", "diffuse.R", "diffuse.G", "diffuse.B",
                  "N.X", "N.Y", "N.Z", "P.x", "P.y", "P.z", "uv.u", "uv.v", "real", "imag",
                  "BA", "ab", "zeta"},
                 {"Z", "P.x", "P.y", "P.z"}};
  Layout offset{{"R", "G", "B"}, {"G"}, Imath::Box2i(Imath::V2i(-4, 3), Imath::V2i(40, 19))};
  Layout tiled{{"R", "G", "B", "A"}, {}, Imath::Box2i(Imath::V2i(2, 1), Imath::V2i(70, 50))};
  tiled.tiles = Imf::TileDescription(16, 8, Imf::ONE_LEVEL);
  Layout grey{{"Y"}};
  const std::pair<const char*, Layout*> layouts[] = {
      {"rgba", &rgba}, {"layered", &layered}, {"offset", &offset}, {"tiled", &tiled},
      {"grey", &grey}};
  for (const auto& [name, layout] : layouts) {
    const fs::path path = dir / (std::string(name) + ".exr");
    write_layout(path, *layout);
    expect_read_as_module(path);
  }
}

TEST(ExrCodec, ReadsTheRepositorysMapsAsOpenImageIoDoes) {
  for (const char* name : {"room_cube_64.exr", "room_latlong_128.exr", "room_sphere_128.exr",
                           "teapot_room_cube_64.exr"})
    expect_read_as_module(test::source_dir() / "scenes/assets" / name);
}

TEST(ExrCodec, LeavesOtherFilesToTheModule) {
  const fs::path dir = test::temp_dir("exr-codec-others");
  Layout mipmapped{{"R", "G", "B"}};
  mipmapped.tiles = Imf::TileDescription(16, 16, Imf::MIPMAP_LEVELS);
  Layout words{{"R", "G", "B"}};
  words.other_type = Imf::UINT;
  Layout subsampled{{"RY", "Y"}, {}, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(31, 15))};
  subsampled.x_sampling = 2;
  const std::pair<const char*, Layout*> layouts[] = {
      {"mipmapped", &mipmapped}, {"words", &words}, {"subsampled", &subsampled}};
  for (const auto& [name, layout] : layouts) {
    const fs::path path = dir / (std::string(name) + ".exr");
    write_layout(path, *layout);
    EXPECT_FALSE(exr_codec_reads(path.string())) << name;
  }
  const std::string good = test::read_file(test::source_dir() / "scenes/assets/room_cube_64.exr");
  const fs::path cut = test::write_file(dir / "cut.exr", good.substr(0, 200));
  EXPECT_FALSE(exr_codec_reads(cut.string()));
  EXPECT_FALSE(exr_codec_reads(test::write_file(dir / "text.exr", "not an image").string()));
  EXPECT_FALSE(exr_codec_reads((dir / "missing.exr").string()));
  EXPECT_FALSE(exr_codec_reads((test::source_dir() / "scenes/assets/bricks_512.png").string()));
}

}  // namespace
}  // namespace mapray::image_file
