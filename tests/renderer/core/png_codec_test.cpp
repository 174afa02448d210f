// The in-process PNG codec against OpenImageIO's module, which it stands in for: every layout
// libpng can store reads to the same channels and the same floats, bit for bit, and a written
// grey or RGB file is the same bytes. Corrupt and truncated files fail in both with a message.
#include <gtest/gtest.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/core/image_file_module.h"
#include "renderer/core/png_codec.h"
#include "tests/renderer/core/image_file_reads.h"
#include "tests/test_util.h"

namespace mapray::image_file {
namespace {

namespace fs = std::filesystem;
using test_reads::expect_same_read;
using test_reads::Read;
using test_reads::read_with;

// A PNG file of any layout, written with libpng directly: what a user's tool might store.
struct Layout {
  const char* name;
  int colour_type, bit_depth;
  bool interlaced = false, transparent = false, gamma = false;
};

bool write_layout_rows(png_structp png, png_infop info, std::FILE* file, const Layout& layout,
                       int width, int height, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, layout.bit_depth, layout.colour_type,
               layout.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(1 << std::min(layout.bit_depth, 8));
  for (size_t i = 0; i < palette.size(); ++i)
    palette[i] = {png_byte(i * 37), png_byte(255 - i * 11), png_byte(i * 5 + 3)};
  if (layout.colour_type == PNG_COLOR_TYPE_PALETTE)
    png_set_PLTE(png, info, palette.data(), int(palette.size()));
  png_byte alphas[4] = {0, 90, 180, 255};
  png_color_16 key{};
  key.gray = key.red = 1;
  if (layout.transparent) png_set_tRNS(png, info, alphas, 4, &key);
  if (layout.gamma) png_set_gAMA(png, info, 1.0);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  return true;
}

void write_layout(const fs::path& path, const Layout& layout, int width, int height) {
  const int channels = layout.colour_type == PNG_COLOR_TYPE_RGB_ALPHA ? 4
                       : layout.colour_type == PNG_COLOR_TYPE_RGB     ? 3
                       : layout.colour_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                         : 1;
  const size_t row_bytes = (size_t(width) * channels * layout.bit_depth + 7) / 8;
  std::vector<png_byte> bytes(row_bytes * height);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = png_byte((i * 73 + i / 7) & 0xff);
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = bytes.data() + y * row_bytes;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool written = write_layout_rows(png, info, file, layout, width, height, rows);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  ASSERT_TRUE(written) << layout.name;
}

TEST(PngCodec, ReadsEveryLayoutAsOpenImageIoDoes) {
  const fs::path dir = test::temp_dir("png-codec-layouts");
  const Layout layouts[] = {
      {"grey1", PNG_COLOR_TYPE_GRAY, 1},
      {"grey2", PNG_COLOR_TYPE_GRAY, 2},
      {"grey4", PNG_COLOR_TYPE_GRAY, 4},
      {"grey8", PNG_COLOR_TYPE_GRAY, 8},
      {"grey16", PNG_COLOR_TYPE_GRAY, 16},
      {"grey8-key", PNG_COLOR_TYPE_GRAY, 8, false, true},
      {"grey-alpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8},
      {"grey-alpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16},
      {"rgb8", PNG_COLOR_TYPE_RGB, 8},
      {"rgb8-linear-gamma", PNG_COLOR_TYPE_RGB, 8, false, false, true},
      {"rgb8-interlaced", PNG_COLOR_TYPE_RGB, 8, true},
      {"rgb16", PNG_COLOR_TYPE_RGB, 16},
      {"rgb16-key", PNG_COLOR_TYPE_RGB, 16, false, true},
      {"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8},
      {"rgba16-interlaced", PNG_COLOR_TYPE_RGB_ALPHA, 16, true},
      {"palette2", PNG_COLOR_TYPE_PALETTE, 2},
      {"palette8", PNG_COLOR_TYPE_PALETTE, 8},
      {"palette8-alpha", PNG_COLOR_TYPE_PALETTE, 8, false, true},
  };
  for (const Layout& layout : layouts) {
    const fs::path path = dir / (std::string(layout.name) + ".png");
    write_layout(path, layout, 37, 29);
    ASSERT_TRUE(has_png_signature(path.string())) << layout.name;
    expect_same_read(read_with(png_codec(), path), read_with(module(), path), layout.name);
  }
}

TEST(PngCodec, ReadsTheRepositorysTexturesAsOpenImageIoDoes) {
  for (const char* name : {"bricks_512.png", "sky_latlong_512.png", "spot_falloff_256.png"}) {
    const fs::path path = test::source_dir() / "scenes/assets" / name;
    expect_same_read(read_with(png_codec(), path), read_with(module(), path), name);
  }
}

TEST(PngCodec, WritesTheBytesOpenImageIoWrites) {
  const fs::path dir = test::temp_dir("png-codec-write");
  for (const int channels : {1, 3}) {
    for (const char* colour_space : {"sRGB", ""}) {
      WriteSpec spec;
      spec.width = 131;
      spec.height = 67;
      spec.channels = channels;
      spec.uint8 = true;
      spec.color_space = colour_space;
      std::vector<unsigned char> pixels(size_t(spec.width) * spec.height * channels);
      for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = (i * 31 + (i >> 9) * 7) & 0xff;
      const std::string tag = std::to_string(channels) + colour_space;
      const fs::path ours = dir / ("ours" + tag + ".png"), theirs = dir / ("theirs" + tag + ".png");
      ASSERT_EQ(png_codec().write(ours.string(), spec, pixels.data()), "") << tag;
      ASSERT_EQ(module().write(theirs.string(), spec, pixels.data()), "") << tag;
      const std::string a = test::read_file(ours), b = test::read_file(theirs);
      EXPECT_TRUE(a == b) << tag << ": " << a.size() << " bytes against " << b.size();
    }
  }
}

TEST(PngCodec, CorruptAndTruncatedFilesFailWithAMessage) {
  const fs::path dir = test::temp_dir("png-codec-bad");
  const std::string good = test::read_file(test::source_dir() / "scenes/assets/bricks_512.png");
  std::string flipped = good;
  flipped[20] = char(flipped[20] ^ 0xff);  // inside IHDR: its CRC no longer matches
  const std::string cut = good.substr(0, good.size() / 2);
  for (const auto& [name, bytes] : {std::pair{"flipped", flipped}, std::pair{"cut", cut}}) {
    const fs::path path = test::write_file(dir / (std::string(name) + ".png"), bytes);
    const Read ours = read_with(png_codec(), path);
    EXPECT_NE(ours.failure, "") << name;
    EXPECT_NE(read_with(module(), path).failure, "") << name;
  }
  // Not a PNG at all: the signature says so, and the module is the one to read it.
  const fs::path text = test::write_file(dir / "text.png", "not an image");
  EXPECT_FALSE(has_png_signature(text.string()));
  EXPECT_FALSE(has_png_signature((dir / "missing.png").string()));
  EXPECT_NE(read_with(png_codec(), text).failure, "");
}

TEST(PngCodec, RefusesWhatItDoesNotWrite) {
  const fs::path dir = test::temp_dir("png-codec-refuse");
  WriteSpec spec;
  spec.width = spec.height = 2;
  spec.channels = 3;
  const float pixels[12] = {};
  EXPECT_NE(png_codec().write((dir / "float.png").string(), spec, pixels), "");
  spec.uint8 = true;
  for (const int channels : {2, 4, 5}) {  // alpha is the module's (it divides the colour by it)
    spec.channels = channels;
    EXPECT_NE(png_codec().write((dir / "alpha.png").string(), spec, pixels), "") << channels;
  }
  EXPECT_FALSE(fs::exists(dir / "float.png"));
}

}  // namespace
}  // namespace mapray::image_file
