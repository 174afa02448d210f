// The mistakes a new user makes first, each answered with what to write instead: a file where
// an environment map or a texture is named, 8-bit colours, and a scene run from another folder
// than its assets'.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "renderer/core/errors.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

constexpr char kBall[] = R"(
[materials.m]
type = "diffuse"
[objects.ball]
type = "sphere"
material = "m"
)";

// The error loading `text` gives, with where it points.
SceneError error_of(const std::string& text, const std::string& path = "s.toml") {
  return test::thrown_scene_error([&] { load_scene_from_string(text, path); }, "the scene");
}

TEST(FirstMistakes, AFileAsTheEnvironmentMapShowsTheTwoTables) {
  const SceneError e = error_of("format = 1\n[environment]\nmap = \"maps/sky.png\"\n" +
                                std::string(kBall));
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 7);
  EXPECT_EQ(e.message(),
            "'map' names an entry of [envmaps], not a file: read the file in a table of its own "
            "and name that, as in [envmaps.sky] file = \"maps/sky.png\" with [environment] map = "
            "\"sky\"");
}

TEST(FirstMistakes, AFileAsATextureShowsTheTextureTable) {
  const SceneError e = error_of(
      "format = 1\n[materials.m]\ntype = \"diffuse\"\nalbedo = \"Wood Grain.JPG\"\n"
      "[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.message(),
            "'albedo' names an entry of [textures], not a file: read the file in a table of its "
            "own and name that, as in [textures.Wood_Grain] type = \"image\", file = \"Wood "
            "Grain.JPG\" with [materials.m] albedo = \"Wood_Grain\"");
  // A grid is a "vdb" texture, with the grid it reads.
  const SceneError grid = error_of(
      "format = 1\n[textures.h]\ntype = \"constant\"\n[materials.m]\ntype = \"diffuse\"\n"
      "[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n"
      "displacement = { texture = \"smoke.vdb\" }\n");
  EXPECT_NE(grid.message().find("[textures.smoke] type = \"vdb\", file = \"smoke.vdb\", grid = "),
            std::string::npos)
      << grid.message();
  // A name that is not a file's keeps the did-you-mean.
  const SceneError name = error_of(
      "format = 1\n[textures.wood]\ntype = \"constant\"\n[materials.m]\ntype = \"diffuse\"\n"
      "albedo = \"wod\"\n[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n");
  EXPECT_EQ(name.message(), "no texture named 'wod' in [textures]; did you mean 'wood'?");
}

TEST(FirstMistakes, EightBitColoursAreRefusedWithTheirLinearValues) {
  const SceneError e = error_of(
      "format = 1\n[materials.m]\ntype = \"diffuse\"\nalbedo = [255, 128, 0]\n"
      "[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 10);
  EXPECT_EQ(e.message(),
            "'albedo' [255, 128, 0] looks like 8-bit values; colours here are linear, in [0, 1]: "
            "decoded from sRGB that is [1, 0.216, 0] (divided by 255 without decoding: "
            "[1, 0.502, 0])");
  // A value just past 1 is still the range's own error.
  const SceneError near = error_of(
      "format = 1\n[materials.m]\ntype = \"diffuse\"\nalbedo = [1.5, -1, 0]\n"
      "[objects.ball]\ntype = \"sphere\"\nmaterial = \"m\"\n");
  EXPECT_NE(near.message().find("must be in [0, 1]"), std::string::npos) << near.message();
}

TEST(FirstMistakes, AnAssetBesideTheCurrentFolderIsPointedOut) {
  const fs::path dir = test::temp_dir("first-mistakes");
  test::write_file(dir / "wood.png", "not read");
  const std::string scene = (dir / "scenes" / "s.toml").string();
  test::write_file(scene, "");
  const fs::path was = fs::current_path();
  fs::current_path(dir);
  const SceneError e = error_of(
      "format = 1\n[textures.wood]\ntype = \"image\"\nfile = \"wood.png\"\n" + std::string(kBall),
      scene);
  fs::current_path(was);
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.message(), "texture file not found: " + (dir / "scenes" / "wood.png").string() +
                             " (a relative path is read from the scene's folder; wood.png is in "
                             "the current folder: write \"../wood.png\" or its absolute path)");
}

}  // namespace
}  // namespace mapray
