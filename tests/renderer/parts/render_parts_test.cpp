// `mapray render --tile / --samples` and `mapray merge`: parts merge to the one-process image
// bit for bit, and parts that do not belong together are refused.
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <sstream>

#include "renderer/core/image.h"
#include "renderer/parts/part_exr.h"
#include "renderer/parts/part_file.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

using test::read_file;

namespace fs = std::filesystem;

// 40x36 is three bands of 16-row tiles, the last 4 rows; 40 spp are chunks of 16, 16 and 8.
const std::string kSmall = " --set render.resolution=[40,36] --spp 40 --threads 2 -q";

std::string scene(const std::string& name) {
  return (test::source_dir() / "scenes" / name).string();
}

int render(const std::string& scene_path, const std::string& extra, const fs::path& out) {
  return test::run_mapray("render " + scene_path + kSmall + " " + extra + " -o " +
                          out.string() + " 2> " + out.string() + ".err");
}

int merge(const std::vector<fs::path>& parts, const fs::path& out) {
  std::string arguments = "merge";
  for (const fs::path& part : parts) arguments.append(" ").append(part.string());
  arguments += " -q -o " + out.string() + " 2> " + out.string() + ".err";
  return test::run_mapray(arguments);
}

// Merging `parts` into `out` is refused (exit 2) with a message that holds `expected`, and
// writes nothing; `what` names the case in failures.
void expect_refused(const std::vector<fs::path>& parts, const fs::path& out,
                    const std::string& expected, const std::string& what) {
  EXPECT_EQ(merge(parts, out), 2) << what;
  const std::string message = read_file(out.string() + ".err");
  EXPECT_NE(message.find(expected), std::string::npos) << what << ": " << message;
  EXPECT_FALSE(fs::exists(out)) << what;
}

void expect_same_pixels(const fs::path& a, const fs::path& b) {
  const Image x = read_image(a.string()), y = read_image(b.string());
  ASSERT_EQ(x.channel_names(), y.channel_names()) << b;
  ASSERT_EQ(x.width(), y.width());
  ASSERT_EQ(x.height(), y.height());
  size_t differing = 0;
  for (size_t i = 0; i < x.data().size(); ++i)
    differing += std::memcmp(&x.data()[i], &y.data()[i], sizeof(float)) != 0;
  EXPECT_EQ(differing, 0u) << b << " differs from " << a;
}

class RenderParts : public ::testing::TestWithParam<const char*> {};

TEST_P(RenderParts, TilesAndSampleRangesMergeToTheOneProcessImage) {
  const fs::path dir = test::temp_dir("render-parts");
  const std::string s = scene(GetParam());
  ASSERT_EQ(render(s, "", dir / "whole.exr"), 0) << read_file(dir / "whole.exr.err");

  std::vector<fs::path> tiles;
  for (int i = 0; i < 3; ++i) {
    tiles.push_back(dir / ("tile" + std::to_string(i) + ".exr"));
    ASSERT_EQ(render(s, "--tile " + std::to_string(i) + "/3", tiles.back()), 0);
  }
  ASSERT_EQ(merge(tiles, dir / "tiles.exr"), 0) << read_file(dir / "tiles.exr.err");
  expect_same_pixels(dir / "whole.exr", dir / "tiles.exr");

  // Uneven ranges, the last cut at the spp, merged in any order.
  const fs::path late = dir / "s16-40.exr", early = dir / "s0-16.exr";
  ASSERT_EQ(render(s, "--samples 16:40", late), 0) << read_file(late.string() + ".err");
  ASSERT_EQ(render(s, "--samples 0:16", early), 0);
  ASSERT_EQ(merge({late, early}, dir / "samples.exr"), 0) << read_file(dir / "samples.exr.err");
  expect_same_pixels(dir / "whole.exr", dir / "samples.exr");

  // Both at once: band 1 in two sample ranges, the other bands whole.
  const fs::path b1a = dir / "t1-s0-32.exr", b1b = dir / "t1-s32-40.exr";
  ASSERT_EQ(render(s, "--tile 1/3 --samples 0:32", b1a), 0);
  ASSERT_EQ(render(s, "--tile 1/3 --samples 32:40", b1b), 0);
  ASSERT_EQ(merge({tiles[0], b1a, b1b, tiles[2]}, dir / "mixed.exr"), 0)
      << read_file(dir / "mixed.exr.err");
  expect_same_pixels(dir / "whole.exr", dir / "mixed.exr");
}

// A textured floor with a spot and its shadow map; mirrors, an area light and an environment
// map (the mirror_in_mirror channel).
INSTANTIATE_TEST_SUITE_P(Scenes, RenderParts,
                         ::testing::Values("showcase.toml", "envmap/mirror-balls.toml"));

TEST(RenderParts, APartSaysWhatItIs) {
  const fs::path dir = test::temp_dir("render-part-header");
  ASSERT_EQ(render(scene("showcase.toml"), "--tile 2/3 --samples 16:40", dir / "p.exr"), 0);
  const PartHeader header = read_part_header((dir / "p.exr").string());
  EXPECT_EQ(header.kind, "render");
  EXPECT_EQ(header.unit, "tile 2/3 samples 16:40");
  EXPECT_EQ(header.rows.y0, 32);
  EXPECT_EQ(header.rows.y1, 36);
  EXPECT_EQ(header.spp, 40);
  EXPECT_EQ(header.nodes,
            (std::vector<SampleNode>{{0, 1}, {1, 1}}));  // chunk 1, chunks 2-3 cut at 2
  EXPECT_EQ(header.version, "mapray 0.1");
  EXPECT_EQ(header.job.size(), 16u);
}

TEST(RenderParts, MergeRefusesPartsThatDoNotBelongTogether) {
  const fs::path dir = test::temp_dir("render-parts-refused");
  const std::string s = scene("showcase.toml");
  const fs::path t0 = dir / "t0.exr", t1 = dir / "t1.exr", t2 = dir / "t2.exr";
  ASSERT_EQ(render(s, "--tile 0/3", t0), 0);
  ASSERT_EQ(render(s, "--tile 1/3", t1), 0);
  ASSERT_EQ(render(s, "--tile 2/3 --set lights.spot.intensity=3", t2), 0);
  const fs::path out = dir / "out.exr";

  EXPECT_EQ(merge({t0, t1, t2}, out), 2);
  EXPECT_NE(read_file(out.string() + ".err").find("different jobs"), std::string::npos)
      << read_file(out.string() + ".err");
  EXPECT_FALSE(fs::exists(out));

  EXPECT_EQ(merge({t0, t1}, out), 2);  // tile 2/3 missing
  EXPECT_NE(read_file(out.string() + ".err").find("tile 2/3"), std::string::npos)
      << read_file(out.string() + ".err");
  EXPECT_FALSE(fs::exists(out));

  EXPECT_EQ(merge({t0, t0, t1}, out), 2);  // a unit twice
  EXPECT_FALSE(fs::exists(out));

  const fs::path s0 = dir / "s0.exr", s1 = dir / "s1.exr";
  ASSERT_EQ(render(s, "--samples 0:32", s0), 0);
  ASSERT_EQ(render(s, "--samples 16:40", s1), 0);
  EXPECT_EQ(merge({s0, s1}, out), 2);  // overlapping ranges
  EXPECT_EQ(merge({s0}, out), 2);      // samples 32:40 missing
  EXPECT_NE(read_file(out.string() + ".err").find("samples 32:40"), std::string::npos)
      << read_file(out.string() + ".err");
  EXPECT_FALSE(fs::exists(out));

  ASSERT_EQ(render(s, "", dir / "plain.exr"), 0);
  EXPECT_EQ(merge({dir / "plain.exr"}, out), 2);  // not a part
  EXPECT_NE(read_file(out.string() + ".err").find("not a mapray part"), std::string::npos);
}

// A copy of `part` whose description has `key` set to `value` (JSON).
fs::path edited(const fs::path& part, const std::string& key, const nlohmann::json& value,
                const fs::path& out) {
  nlohmann::json header = nlohmann::json::parse(read_part_attribute(part.string(), kPartAttribute));
  header[key] = value;
  copy_part_with_description(part.string(), out.string(), kPartAttribute, header.dump());
  return out;
}

// A copy of the file's first `bytes` bytes: what a full disk or a lost node leaves.
fs::path truncated(const fs::path& part, size_t bytes, const fs::path& out) {
  std::string text = read_file(part);
  text.resize(std::min(bytes, text.size()));
  std::ofstream(out, std::ios::binary) << text;
  return out;
}

TEST(RenderParts, MergeRefusesDamagedParts) {
  const fs::path dir = test::temp_dir("render-parts-damaged");
  const std::string s = scene("envmap/mirror-balls.toml");
  const fs::path t0 = dir / "t0.exr", t1 = dir / "t1.exr", t2 = dir / "t2.exr";
  const fs::path s0 = dir / "s0.exr", s1 = dir / "s1.exr";
  ASSERT_EQ(render(s, "--tile 0/3", t0), 0);
  ASSERT_EQ(render(s, "--tile 1/3", t1), 0);
  ASSERT_EQ(render(s, "--tile 2/3", t2), 0);
  ASSERT_EQ(render(s, "--samples 0:16", s0), 0);
  ASSERT_EQ(render(s, "--samples 16:40", s1), 0);
  const fs::path out = dir / "out.exr";
  const std::vector<std::pair<std::string, nlohmann::json>> damages = {
      {"rows", {100000, 100004}},
      {"rows", {-16, 0}},
      {"width", 100000},
      {"spp", 0},
      {"light_samples", {1, 1, 1, 1, 1, 1, 1, 1}},
      {"mirror_channel", false},
      {"tile", 5}};
  for (const auto& [key, value] : damages) {
    const fs::path bad = edited(t1, key, value, dir / "bad.exr");
    expect_refused({t0, bad, t2}, out, "bad.exr", key + " " + value.dump());
  }
  // Sums whose nodes are not their range's: a chunk left out, or another range's nodes.
  for (const nlohmann::json& nodes :
       {nlohmann::json{{0, 1}, {0, 3}}, nlohmann::json{{1, 0}, {1, 1}}}) {
    const fs::path bad = edited(s1, "nodes", nodes, dir / "bad.exr");
    EXPECT_EQ(merge({s0, bad}, out), 2) << nodes;
    EXPECT_FALSE(fs::exists(out));
  }
  // Files that are not whole parts: cut short, or not an EXR at all.
  write_image(Image(8, 8, {"R", "G", "B"}), (dir / "png.exr.png").string());
  fs::rename(dir / "png.exr.png", dir / "png.exr");
  const size_t size = fs::file_size(t1);
  const std::vector<std::pair<std::string, fs::path>> bad_bands = {
      {"header cut", truncated(t1, 200, dir / "cut-header.exr")},
      {"pixels cut", truncated(t1, size - size / 3, dir / "cut-pixels.exr")},
      {"a PNG", dir / "png.exr"}};
  for (const auto& [what, bad] : bad_bands)
    expect_refused({t0, bad, t2}, out, bad.filename().string(), what);
  // A sample range's sums are words: a film's floats in their place are refused.
  const nlohmann::json header =
      nlohmann::json::parse(read_part_attribute(s1.string(), kPartAttribute));
  WordImage sums = read_part_words(s1.string());
  Image floats(sums.width, sums.height, sums.channel_names);
  write_part_floats(floats, (dir / "floats.exr").string(), kPartAttribute, header.dump());
  expect_refused({s0, dir / "floats.exr"}, out, "floats.exr", "floats for sums");
}

// Numbers that an int cannot hold are refused, not wrapped or cut: 2^32 more than the true
// width or first row read as the true one, and a fraction as its whole part.
TEST(RenderParts, MergeRefusesNumbersThatDoNotFit) {
  const fs::path dir = test::temp_dir("render-parts-numbers");
  const std::string s = scene("envmap/mirror-balls.toml");
  const fs::path t0 = dir / "t0.exr", t1 = dir / "t1.exr";
  ASSERT_EQ(render(s, "--tile 0/2", t0), 0);
  ASSERT_EQ(render(s, "--tile 1/2", t1), 0);
  const nlohmann::json header =
      nlohmann::json::parse(read_part_attribute(t1.string(), kPartAttribute));
  const int64_t wrap = int64_t(1) << 32;
  const std::vector<std::pair<std::string, nlohmann::json>> lies = {
      {"width", header["width"].get<int64_t>() + wrap},
      {"rows", {header["rows"][0].get<int64_t>() + wrap, header["rows"][1]}},
      {"tile", 1.5},
      {"spp", 1e308},
      {"light_samples", {1e300}}};
  const fs::path out = dir / "out.exr";
  for (const auto& [key, value] : lies) {
    const fs::path bad = edited(t1, key, value, dir / "bad.exr");
    expect_refused({t0, bad}, out, "bad.exr", key + " " + value.dump());
  }
}

TEST(RenderParts, OneTileIsAPartAndTemporariesAreNotParts) {
  const fs::path dir = test::temp_dir("render-parts-one");
  const std::string s = scene("showcase.toml");
  ASSERT_EQ(render(s, "", dir / "whole.exr"), 0);
  const fs::path parts = dir / "parts";
  fs::create_directories(parts);
  ASSERT_EQ(render(s, "--tile 0/1", parts / "tile-0.exr"), 0);
  EXPECT_EQ(read_part_header((parts / "tile-0.exr").string()).unit, "whole");
  // What a writer killed mid-write leaves beside its part.
  fs::copy_file(parts / "tile-0.exr", parts / "tile-0.4242-0.tmp.exr");
  ASSERT_EQ(merge({parts}, dir / "merged.exr"), 0) << read_file(dir / "merged.exr.err");
  expect_same_pixels(dir / "whole.exr", dir / "merged.exr");
}

// A write that fails part-way, as on a full disk (here the file-size limit, which fails a write
// the same way without a full file system): exit 1, the part named, and nothing left in its
// folder, wherever in the file the failure falls. The limits near the end matter most: OpenEXR
// writes a part's last bytes and its line offsets from destructors, which swallow errors.
TEST(RenderParts, AFailedWriteLeavesNoPart) {
  const fs::path dir = test::temp_dir("render-part-fails");
  const std::string command = test::kMaprayExe + " render " + scene("shadows/bias.toml") +
                              " --set render.resolution=[32,16] --spp 1 --threads 1 -q" +
                              " --tile 0/1 -o ";
  ASSERT_EQ(test::run_command(command + (dir / "whole.exr").string()), 0);
  const uintmax_t size = fs::file_size(dir / "whole.exr");
  std::vector<uintmax_t> limits = {0, 1024, size / 2};
  for (uintmax_t short_by = 1; short_by <= 8192 && short_by < size; short_by += 509)
    limits.push_back(size - short_by);
  for (const uintmax_t limit : limits) {
    const fs::path folder = dir / ("limit-" + std::to_string(limit));
    const fs::path part = folder / "part.exr", err = dir / ("limit-" + std::to_string(limit));
    fs::create_directories(folder);
    // SIGXFSZ ignored: the write past the limit fails with EFBIG instead of ending the process.
    const int status =
        test::run_command("trap '' XFSZ; exec prlimit --fsize=" + std::to_string(limit) + " " +
                          command + part.string() + " 2> " + err.string() + ".err");
    EXPECT_EQ(status, 1) << "limit " << limit << " of " << size << ": "
                         << read_file(err.string() + ".err");
    EXPECT_TRUE(fs::is_empty(folder)) << "limit " << limit << " of " << size;
    if (limit >= 1024) {  // room for the message itself
      EXPECT_NE(read_file(err.string() + ".err").find(part.string()), std::string::npos)
          << read_file(err.string() + ".err");
    }
  }
}

// A part whose pixel bits changed after it was written (one value, in a band or in a sample
// range's sums) is refused as damaged: the fuzzer's bit flips merged into NaN, infinite and
// negative pixels.
TEST(RenderParts, APartWhosePixelsChangedIsRefused) {
  const fs::path dir = test::temp_dir("render-parts-pixels");
  const std::string s = scene("showcase.toml");
  const fs::path t0 = dir / "t0.exr", t1 = dir / "t1.exr", s0 = dir / "s0.exr", s1 = dir / "s1.exr";
  ASSERT_EQ(render(s, "--tile 0/2", t0), 0);
  ASSERT_EQ(render(s, "--tile 1/2", t1), 0);
  ASSERT_EQ(render(s, "--samples 0:16", s0), 0);
  ASSERT_EQ(render(s, "--samples 16:40", s1), 0);
  const fs::path out = dir / "out.exr";
  ASSERT_EQ(merge({t0, t1}, out), 0);
  const std::string description = read_part_attribute(t1.string(), kPartAttribute);
  Image film = read_part_floats(t1.string());
  film.data()[film.data().size() / 2] = std::nanf("");
  const fs::path bad_band = dir / "bad-band.exr";
  write_part_floats(film, bad_band.string(), kPartAttribute, description);
  WordImage words = read_part_words(s1.string());
  words.words[words.words.size() / 3] ^= 1u;
  const fs::path bad_sums = dir / "bad-sums.exr";
  write_part_words(words, bad_sums.string(), kPartAttribute,
                   read_part_attribute(s1.string(), kPartAttribute));
  for (const auto& [parts, bad] : {std::pair{std::vector<fs::path>{t0, bad_band}, bad_band},
                                   std::pair{std::vector<fs::path>{s0, bad_sums}, bad_sums}}) {
    fs::remove(out);
    expect_refused(parts, out,
                   bad.string() + ": a damaged part: its pixels are not the ones it was "
                                  "written with",
                   bad.string());
  }
}

// A Slurm render's parts folder that lacks bands: the merge names them, writes nothing, and
// gives the command that runs only their tasks again (task K renders band K).
TEST(RenderParts, AMergeShortOfBandsGivesTheCommandThatRendersThem) {
  const fs::path dir = test::temp_dir("render-parts-resubmit");
  const std::string s = scene("showcase.toml");
  const fs::path out = dir / "frame.exr", parts = dir / "frame.parts";
  ASSERT_EQ(render(s, "--slurm --tiles 3 --dry-run", out), 0) << read_file(out.string() + ".err");
  ASSERT_TRUE(fs::is_regular_file(parts / "slurm" / "array.sh"));
  ASSERT_EQ(render(s, "--tile 1/3", parts / "tile-1.exr"), 0);
  fs::remove(parts / "tile-1.exr.err");
  EXPECT_EQ(merge({parts}, out), 2);
  const std::string message = read_file(out.string() + ".err");
  EXPECT_NE(message.find("2 units are missing (tile 0/3 (every sample), tile 2/3 (every "
                         "sample)); nothing was written; to render only them again: "
                         "sbatch --array=0,2 '" +
                         (parts / "slurm" / "array.sh").string() + "', then merge again"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderParts, BadUnitsAreUsageErrors) {
  const fs::path dir = test::temp_dir("render-parts-usage");
  const std::string s = scene("showcase.toml");
  for (const char* unit : {"--tile 3/3", "--tile 1/4", "--tile x", "--samples 0:10",
                           "--samples 8:16", "--samples 0:80", "--samples 5", "--tiles 2"}) {
    EXPECT_EQ(render(s, unit, dir / "p.exr"), 2) << unit;
    EXPECT_FALSE(fs::exists(dir / "p.exr")) << unit;
  }
  EXPECT_EQ(render(s, "--tile 0/3", dir / "p.png"), 2);
}

}  // namespace
}  // namespace mapray
