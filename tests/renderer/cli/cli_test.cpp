// The `mapray` command as a user runs it: exit codes, outputs, help.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/test_util.h"

namespace mapray {
namespace {

using test::read_file;

constexpr char kScene[] = R"(
format = 1
[render]
resolution = [24, 16]
spp = 1
[camera]
position = [0, 2, 4]
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 3, 0]
intensity = 10
[objects.floor]
type = "plane"
material = "grey"
size = [4, 4]
)";

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* command : {"render", "compare", "sweep", "bench", "report homework"})
    EXPECT_EQ(test::run_mapray(std::string(command) + " --help > /dev/null"), 0) << command;
  EXPECT_EQ(test::run_mapray("--help > /dev/null"), 0);
  EXPECT_EQ(test::run_mapray("frobnicate 2> /dev/null"), 2);
  EXPECT_EQ(test::run_mapray("render 2> /dev/null"), 2);  // missing SCENE
}

TEST(Cli, RenderWritesTheImageAndASummary) {
  auto dir = test::temp_dir("cli");
  auto scene = test::write_file(dir / "s.toml", kScene);
  for (const char* name : {"out.png", "out.exr"}) {
    auto out = dir / name;
    ASSERT_EQ(test::run_mapray("render " + scene.string() + " -o " + out.string() +
                               " --threads 1 --set lights.key.intensity=20 > " +
                               (dir / "stdout.txt").string()),
              0);
    EXPECT_TRUE(std::filesystem::exists(out)) << name;
    std::string summary = read_file(dir / "stdout.txt");
    EXPECT_NE(summary.find("rays/s"), std::string::npos) << summary;
    EXPECT_NE(summary.find("memory"), std::string::npos) << summary;
  }
  // --quiet prints nothing.
  ASSERT_EQ(
      test::run_mapray("render " + scene.string() + " -o " + (dir / "q.png").string() +
                       " --quiet > " + (dir / "quiet.txt").string() + " 2>&1"),
      0);
  EXPECT_EQ(read_file(dir / "quiet.txt"), "");
}

// A technique's warning (shadow volumes over the open floor) reaches stderr, once, even with
// --quiet (the library reports it; only the command line prints).
TEST(Cli, TechniqueWarningsArePrintedOnce) {
  auto dir = test::temp_dir("cli-warnings");
  auto scene = test::write_file(dir / "s.toml", kScene);
  ASSERT_EQ(
      test::run_mapray("compare " + scene.string() + " -o " + (dir / "out").string() +
                       " --quiet --set 'lights.key.shadow.method=\"volume\"' 2> " +
                       (dir / "stderr.txt").string()),
      0);
  const std::string err = read_file(dir / "stderr.txt");
  const std::string warning = "warning: light 'key': shadow volume: mesh 'floor' is open";
  const size_t first = err.find(warning);
  ASSERT_NE(first, std::string::npos) << err;
  EXPECT_EQ(err.find(warning, first + 1), std::string::npos) << err;
}

TEST(Cli, UsageErrorsExitTwoAndWriteNothing) {
  auto dir = test::temp_dir("cli-usage");
  auto scene = test::write_file(dir / "s.toml", kScene);
  auto err = (dir / "err.txt").string();
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " -o " +
                             (dir / "x.jpg").string() + " 2> " + err),
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.jpg"));
  EXPECT_NE(read_file(err).find(".exr or .png"), std::string::npos) << read_file(err);

  // A --set value is validated like the file and its error names the --set argument.
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " -o " +
                             (dir / "y.png").string() + " --set render.spp=0 2> " + err),
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "y.png"));
  EXPECT_NE(read_file(err).find("--set render.spp"), std::string::npos) << read_file(err);

  EXPECT_EQ(test::run_mapray("render " + scene.string() + " -o " +
                             (dir / "z.png").string() + " --set novalue 2> " + err),
            2);
  EXPECT_EQ(test::run_mapray("render " + (dir / "missing.toml").string() + " -o " +
                             (dir / "m.png").string() + " 2> " + err),
            2);
  EXPECT_NE(read_file(err).find("missing.toml"), std::string::npos) << read_file(err);
}

// A light-mapped floor under a spot that turns between frames.
constexpr char kLightMappedScene[] = R"(
format = 1
[render]
resolution = [24, 16]
spp = 1
[camera]
position = [0, 2, 4]
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.spot]
type = "spot"
position = [0, 3, 0]
look_at = [0, 0, 0]
intensity = 20
[objects.floor]
type = "plane"
material = "grey"
size = [4, 4]
lightmap = { luxel_size = 0.1 }
)";

TEST(Cli, FramesRebakeWhatTheLightReachesAndMatchTheFullRebake) {
  auto dir = test::temp_dir("cli-frames");
  auto scene = test::write_file(dir / "s.toml", kLightMappedScene);
  auto frames = test::write_file(dir / "f.txt",
                                 "# the spot turns\n\nlights.spot.look_at = [1, 0, 0]\n"
                                 "lights.spot.look_at = [1, 0, 1]; render.spp = 1\n");
  for (const char* rebake : {"partial", "full"}) {
    const auto out = dir / rebake;
    ASSERT_EQ(
        test::run_mapray("render " + scene.string() + " --frames " + frames.string() +
                         " --rebake " + rebake + " -o " + out.string() + " --frame-reference -q"),
        0);
    for (const char* name : {"frame_0000.exr", "frame_0001.exr", "frame_0002.exr"})
      EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
    const std::string json = read_file(out / "frames.json");
    EXPECT_NE(json.find("\"baked_luxels\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"rmse\""), std::string::npos) << json;
  }
  for (const char* name : {"frame_0001.exr", "frame_0002.exr"})
    EXPECT_EQ(read_file(dir / "partial" / name), read_file(dir / "full" / name)) << name;

  // A frame without '=' is an error at its line and column, and no frame is written.
  auto bad = test::write_file(dir / "bad.txt", "lights.spot.look_at = [1, 0, 0]\n  nonsense\n");
  auto err = (dir / "err.txt").string();
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " --frames " + bad.string() +
                             " -o " + (dir / "bad").string() + " 2> " + err),
            2);
  EXPECT_NE(read_file(err).find(bad.string() + ":2:1: error"), std::string::npos) << read_file(err);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  // A bad value in a frame names the frames file's line.
  auto bad_value = test::write_file(dir / "bad_value.txt", "\nrender.spp = 0\n");
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " --frames " +
                             bad_value.string() + " -o " + (dir / "bad").string() + " 2> " + err),
            2);
  EXPECT_NE(read_file(err).find(bad_value.string() + ":2"), std::string::npos) << read_file(err);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " --rebake full -o " +
                             (dir / "x.png").string() + " 2> " + err),
            2);
}

TEST(Cli, UnwritableOutputIsARuntimeFailure) {
  auto dir = test::temp_dir("cli-io");
  auto scene = test::write_file(dir / "s.toml", kScene);
  // The output's folder would have to be made inside a regular file.
  test::write_file(dir / "file", "");
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " -o " +
                             (dir / "file/out.png").string() + " 2> /dev/null"),
            1);
  // A missing folder is created.
  EXPECT_EQ(test::run_mapray("render " + scene.string() + " -o " +
                             (dir / "new/folder/out.png").string() + " --quiet"),
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "new/folder/out.png"));
}

TEST(Cli, BenchWritesTheRatio) {
  auto dir = test::temp_dir("cli-bench");
  auto scene = test::write_file(dir / "s.toml", kScene);
  ASSERT_EQ(test::run_mapray("bench " + scene.string() + " -o " + (dir / "b").string() +
                             " --repeats 1 --quiet --stages"),
            0);
  std::string json = read_file(dir / "b" / "bench.json");
  for (const char* key : {"cycles_per_pixel", "embree_packet_closest_hit_cycles_per_pixel",
                          "embree_rays_per_s", "embree_packet_rays_per_s", "render_rays_per_s",
                          "render_to_embree_ratio", "render_to_packet_ratio", "embree_bvh",
                          "bare_rtc_commit_warm", "batches", "threads", "structures"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST(Cli, BenchDefaultsToTheSourceTreesSceneFromAnyFolder) {
  auto dir = test::temp_dir("cli-bench-default");
  ASSERT_EQ(test::run_command("cd " + dir.string() + " && " + test::kMaprayExe +
                              " bench -o b --repeats 1 --quiet --set render.resolution=[16,16]"),
            0);
  const std::string scene = (test::source_dir() / "scenes/bench/cornell.toml").string();
  const std::string json = read_file(dir / "b" / "bench.json");
  EXPECT_NE(json.find("\"scene\": \"" + scene + "\""), std::string::npos) << json;
}

}  // namespace
}  // namespace mapray
