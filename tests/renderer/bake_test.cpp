// `mapray bake`: every baked texture written as a .vdb that reads back as the grid the render
// built, with its metadata; every captured environment map as an .exr that reads back as the
// map; a scene that bakes nothing is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "renderer/commands/bake.h"
#include "renderer/core/errors.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

constexpr char kBakedBall[] = R"(format = 1
[render]
resolution = [16, 16]
[camera]
position = [0, 0, 3]
[textures.stone]
type = "marble"
bake = { voxel_size = 0.05 }
[materials.m]
type = "diffuse"
albedo = "stone"
[objects.ball]
type = "sphere"
material = "m"
)";

TEST(Bake, WritesEachBakedTextureAsAVdbFile) {
  const auto dir = test::temp_dir("bake");
  const auto scene = test::write_file(dir / "ball.toml", kBakedBall);
  const BakeResult result = run_bake(scene.string(), {}, (dir / "out").string(), test::quiet());
  ASSERT_EQ(result.files.size(), 1u);
  EXPECT_EQ(result.files[0], (dir / "out" / "stone.vdb").string());
  const VdbGrid read = VdbGrid::read(result.files[0], "stone");
  EXPECT_EQ(read.metadata("mapray.texture"), "stone");
  EXPECT_EQ(read.metadata("mapray.voxel_size"), "0.05");
  EXPECT_EQ(read.metadata("mapray.scene"), scene.string());

  const auto built = build_scene(load_scene(scene.string()), 1);
  const VdbGrid& grid = *built->grid_textures.at("stone")->grid();
  EXPECT_EQ(read.active_voxel_count(), grid.active_voxel_count());
  for (float t = 0.0f; t < 6.0f; t += 0.1f) {
    const glm::vec3 p(std::cos(t), std::sin(2.0f * t) * 0.5f, std::sin(t));
    ASSERT_EQ(read.sample(p, VdbGrid::Sampling::kTrilinear),
              grid.sample(p, VdbGrid::Sampling::kTrilinear));
  }
}

// A captured map of every layout, written and read back as `file`: the same level-0 texels
// on every face (float EXR), so a file made once stands for the capture.
TEST(Bake, WritesEachCapturedEnvironmentMapAsAFileThatReadsBack) {
  const auto dir = test::temp_dir("bake-envmap");
  const std::string room = (test::source_dir() / "scenes/envmap/mirror-room.toml").string();
  for (const std::string layout : {"cube", "latlong", "sphere"}) {
    const std::vector<Override> small = {{"render.resolution", "[8, 6]"},
                                         {"envmaps.room.layout", "\"" + layout + "\""},
                                         {"envmaps.room.resolution", "8"},
                                         {"envmaps.room.samples", "1"}};
    const BakeResult result = run_bake(room, small, (dir / layout).string(), test::quiet());
    ASSERT_EQ(result.files.size(), 1u);
    EXPECT_EQ(result.files[0], (dir / layout / "room.exr").string());
    const std::vector<Override> loaded = {{"render.resolution", "[8, 6]"},
                                          {"envmaps.room.layout", "\"" + layout + "\""},
                                          {"envmaps.room.file", "\"" + result.files[0] + "\""}};
    const auto captured = build_scene(load_scene(room, small), 1);
    const auto read = build_scene(load_scene(room, loaded), 1);
    const EnvironmentMap& a = *captured->envmaps.at("room");
    const EnvironmentMap& b = *read->envmaps.at("room");
    ASSERT_EQ(b.resolution(), a.resolution()) << layout;
    const glm::ivec2 size = face_size(a.layout(), a.resolution());
    for (int f = 0; f < face_count(a.layout()); ++f)
      for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) ASSERT_EQ(b.tap(0, f, x, y), a.tap(0, f, x, y)) << layout;
  }
}

TEST(Bake, RefusesASceneThatBakesNothing) {
  const auto dir = test::temp_dir("bake-nothing");
  std::string plain = kBakedBall;
  plain.replace(plain.find("bake = { voxel_size = 0.05 }\n"), 29, "");
  const auto scene = test::write_file(dir / "plain.toml", plain);
  EXPECT_THROW(run_bake(scene.string(), {}, (dir / "out").string(), test::quiet()), UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace mapray
