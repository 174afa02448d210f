// The memory a render will hold, estimated before it is built, and the budget it must fit.
#include <gtest/gtest.h>

#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/pipeline/memory_budget.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/shapes/mesh_shape.h"
#include "tests/test_util.h"
#include "textures/solid/vdb_grid.h"

namespace mapray {
namespace {

constexpr char kMappedFloorScene[] = R"(format = 1
[render]
resolution = [1000, 500]
[materials.grey]
type = "diffuse"
albedo = [0.5, 0.5, 0.5]
[lights.key]
type = "point"
position = [0, 3, 0]
shadow = { method = "map", resolution = 1024 }
[lights.sun]
type = "directional"
[objects.floor]
type = "plane"
material = "grey"
subdivisions = 100
)";

uint64_t item_bytes(const MemoryEstimate& estimate, const std::string& what) {
  for (const MemoryItem& item : estimate.items) {
    if (item.what.rfind(what, 0) == 0) return item.bytes;
  }
  return 0;
}

TEST(MemoryBudget, EstimatesTheFilmMapsAndMeshes) {
  const SceneDesc scene = load_scene_from_string(kMappedFloorScene, "s.toml");
  const MemoryEstimate estimate = estimate_render_memory(scene);
  // 9 channels + 2 per light, floats.
  EXPECT_EQ(item_bytes(estimate, "film 1000x500 x 13 channels"), 1000u * 500u * 13u * 4u);
  // A point light's map is a cube of six depth faces; exact rays store nothing.
  EXPECT_EQ(item_bytes(estimate, "shadow map of light 'key'"), 6u * 1024u * 1024u * 4u);
  EXPECT_EQ(item_bytes(estimate, "shadow map of light 'sun'"), 0u);
  EXPECT_EQ(item_bytes(estimate, "object 'floor'"), 2u * 100u * 100u * kEstimatedBytesPerTriangle);
  EXPECT_EQ(estimate.items.front().what.rfind("film", 0), 0u);  // largest first (26 MB)
  EXPECT_EQ(estimate_render_memory(scene, 3).total_bytes(),
            estimate.total_bytes() + 2 * item_bytes(estimate, "film"));
}

TEST(MemoryBudget, RefusesAboveTheBudgetAtTheRenderTable) {
  const SceneDesc scene = load_scene_from_string(kMappedFloorScene, "s.toml");
  const uint64_t total = estimate_render_memory(scene).total_bytes();
  EXPECT_NO_THROW(check_memory_budget(scene, total));
  EXPECT_NO_THROW(check_memory_budget(scene, 0));  // no budget
  const SceneError e = test::thrown_scene_error([&] { check_memory_budget(scene, total - 1); });
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_NE(e.message().find("more than the memory budget of"), std::string::npos);
}

// A .vdb texture an object uses counts the bytes its grid will hold, from the file's metadata;
// a grid the file lacks is an error at the `grid` key.
TEST(MemoryBudget, CountsVdbGrids) {
  const std::string asset = (test::source_dir() / "scenes/assets/smoke_ball.vdb").string();
  auto scene = [&](const std::string& grid) {
    return std::string(kMappedFloorScene) + "[textures.smoke]\ntype = \"vdb\"\nfile = \"" + asset +
           "\"\ngrid = \"" + grid +
           "\"\n[materials.cloud]\ntype = \"diffuse\"\nalbedo = \"smoke\"\n"
           "[objects.ball]\ntype = \"sphere\"\nmaterial = \"cloud\"\n";
  };
  const MemoryEstimate estimate =
      estimate_render_memory(load_scene_from_string(scene("density"), "s.toml"));
  EXPECT_EQ(item_bytes(estimate, "texture 'smoke'"),
            VdbGrid::read(asset, "density").memory_bytes());
  const SceneError e = test::thrown_scene_error(
      [&] { estimate_render_memory(load_scene_from_string(scene("smoke"), "s.toml")); });
  EXPECT_EQ(e.loc().line, 20);  // grid = "smoke"
  EXPECT_NE(e.message().find("has no grid named 'smoke'"), std::string::npos);
}

// A captured environment map counts its faces' pyramids and the capture's film; a map no
// mirror reads counts nothing.
TEST(MemoryBudget, CountsEnvironmentMapsTheMirrorsRead) {
  const std::string room = (test::source_dir() / "scenes/envmap/mirror-room.toml").string();
  const uint64_t faces = 6ull * 256 * 256 * 12;  // resolution 256, RGB floats
  EXPECT_GT(item_bytes(estimate_render_memory(load_scene(room)), "envmap 'room'"), faces);
  const SceneDesc traced =
      load_scene(room, {{"materials.chrome.reflection", "{ method = \"ray\", map = \"room\" }"}});
  EXPECT_EQ(item_bytes(estimate_render_memory(traced), "envmap 'room'"), 0u);
  // A capture builds the scene again while the frame's build holds its textures and objects.
  const std::string again = "the frame's textures and objects, held during a capture";
  const MemoryEstimate captured = estimate_render_memory(load_scene(room));
  EXPECT_GE(item_bytes(captured, again),
            item_bytes(captured, "texture 'bricks'") + item_bytes(captured, "texture 'marble'"));
  EXPECT_GT(item_bytes(captured, "texture 'bricks'"), 0u);
  const SceneDesc loaded =
      load_scene((test::source_dir() / "scenes/envmap/mirror-room-loaded.toml").string());
  EXPECT_EQ(item_bytes(estimate_render_memory(loaded), again), 0u);
  EXPECT_GT(item_bytes(estimate_render_memory(loaded), "envmap 'cube'"), 0u);
}

TEST(MemoryBudget, ParsesSizes) {
  EXPECT_EQ(parse_byte_size("512"), 512u);
  EXPECT_EQ(parse_byte_size("2K"), 2048u);
  EXPECT_EQ(parse_byte_size("1.5GiB"), 1536ull << 20);
  EXPECT_EQ(parse_byte_size("8g"), 8ull << 30);
  EXPECT_EQ(parse_byte_size("3MB"), 3ull << 20);
  for (const char* bad : {"", "0", "-1G", "1Q", "G", "1GG", "nan", "inf", "1e30T"})
    EXPECT_THROW(parse_byte_size(bad), UsageError) << bad;
  EXPECT_GT(default_memory_budget(), 0u);
}

TEST(MemoryBudget, FormatsBytes) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(format_bytes(11ull << 30), "11.0 GiB");
  EXPECT_EQ(format_bytes(1536, 2), "1.50 KiB");
}

}  // namespace
}  // namespace mapray
