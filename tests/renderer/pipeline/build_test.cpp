// The build models no more than the scene needs: what no object uses is never loaded.
#include <gtest/gtest.h>

#include "renderer/pipeline/render.h"
#include "renderer/pipeline/scene_loader.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

TEST(LazyBuild, UnusedTexturesAndMaterialsAreNeverLoaded) {
  auto dir = test::temp_dir("lazy");
  // Exists (so the loader accepts it) but is no image: loading it would fail the render.
  test::write_file(dir / "broken.png", "this is not a png");
  test::write_file(dir / "used.png", "");  // replaced below by a real texture
  std::filesystem::copy_file(test::source_dir() / "scenes/assets/marble_256.png", dir / "used.png",
                             std::filesystem::copy_options::overwrite_existing);
  auto scene_path = test::write_file(dir / "lazy.toml", R"(
format = 1
[render]
resolution = [16, 16]
spp = 1
[camera]
position = [0, 3, 3]
[textures.broken]
type = "image"
file = "broken.png"
[textures.used]
type = "image"
file = "used.png"
filter = "bilinear"
[materials.spare]
type = "diffuse"
albedo = "broken"
[materials.marble]
type = "diffuse"
albedo = "used"
[objects.floor]
type = "plane"
material = "marble"
size = [4, 4]
)");
  SceneDesc scene = load_scene(scene_path.string());
  RenderOptions options;
  options.progress = false;
  RenderResult result = render_scene(scene, options);
  EXPECT_EQ(result.structures.count("texture.broken"), 0u);
  ASSERT_EQ(result.structures.count("texture.used"), 1u);
  EXPECT_EQ(result.structures.at("texture.used").memory_bytes, 256u * 256u * 3u * sizeof(float));
  EXPECT_GT(result.structures.at("bvh").memory_bytes, 0u);

  // A mip-mapped filter adds its pyramid: about a third more (4/3 of level 0 in all).
  RenderResult mipped = render_scene(
      load_scene(scene_path.string(), {{"textures.used.filter", "trilinear"}}), options);
  EXPECT_NEAR(double(mipped.structures.at("texture.used").memory_bytes),
              4.0 / 3.0 * 256 * 256 * 3 * sizeof(float), 0.01 * 256 * 256 * 3 * sizeof(float));

  // The same broken texture, once used, is a scene error naming the file.
  scene = load_scene(scene_path.string(), {{"objects.floor.material", "\"spare\""}});
  const SceneError e = test::thrown_scene_error(
      [&] { render_scene(scene, options); }, "a used unreadable texture must fail");
  EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
  EXPECT_GT(e.loc().line, 0);
}

// A glTF object whose material the scene replaces decodes none of the file's images.
TEST(LazyBuild, OverriddenGltfMaterialsLoadNoTexture) {
  const std::string cube = (test::source_dir() / "scenes/assets/textured_cube.glb").string();
  std::string scene_text = R"(
format = 1
[render]
resolution = [16, 16]
spp = 1
[camera]
position = [0, 3, 6]
look_at = [0, 1, 0]
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[objects.cube]
type = "mesh"
file = "FILE"
)";
  scene_text.replace(scene_text.find("FILE"), 4, cube);
  RenderOptions options;
  options.progress = false;
  RenderResult own = render_scene(load_scene_from_string(scene_text, "own.toml"), options);
  ASSERT_EQ(own.structures.count("texture.cube"), 1u);
  EXPECT_GT(own.structures.at("texture.cube").memory_bytes, 0u);

  RenderResult replaced = render_scene(
      load_scene_from_string(scene_text, "replaced.toml", {{"objects.cube.material", "grey"}}),
      options);
  EXPECT_EQ(replaced.structures.count("texture.cube"), 0u);
  EXPECT_GT(replaced.structures.at("mesh.cube").memory_bytes, 0u);
}

}  // namespace
}  // namespace mapray
